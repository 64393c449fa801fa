// Every key of the table through the JSON reader and writer: a valid value other than the
// default, set by its key path, reads back as that value, is written, and survives
// scene_to_json → parse_scene; a wrong type is an error naming the key.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <focal/core/error.h>
#include <focal/io/scene_file.h>
#include <focal/scene/scene_keys.h>

namespace focal {
namespace {

using nlohmann::json;

/// A valid value of `key` that differs from its default (JSON), or null when the key has
/// no second value worth testing here.
json other_value(const SceneKey& key, const KeyValue& fallback) {
  switch (key.type) {
  case KeyType::boolean: return !(std::holds_alternative<bool>(fallback) && std::get<bool>(fallback));
  case KeyType::integer:
    return key.range.bounded_above() ? std::int64_t(key.range.max) : std::int64_t(key.range.min) + 3;
  case KeyType::seed: return 42;
  case KeyType::number:
  case KeyType::number32:
    if (key.range.bounded_below() && key.range.bounded_above()) return 0.25 * key.range.min + 0.75 * key.range.max;
    return (key.range.bounded_below() ? key.range.min : 0.0) + 0.625;
  case KeyType::choice: {
    const auto* current = std::get_if<std::string>(&fallback);
    return current && *current == key.choices.back() ? key.choices.front() : key.choices.back();
  }
  case KeyType::text: return "reference";
  case KeyType::file: return "/data/head.nrrd";
  case KeyType::vec3: return json::array({1.5, 2.0, 3.0});
  case KeyType::rgba: return json::array({0.25, 0.5, 0.75, 0.5});
  case KeyType::structured: break;
  }
  return nullptr;
}

TEST(SceneKeyRoundTrip, EveryKeyReadsWritesAndReadsBack) {
  int checked = 0, expected = 0;
  for (const SceneKey& key : SceneKeys::builtin().rows()) {
    expected += key.type != KeyType::structured;
    SCOPED_TRACE(key.path);
    Scene base;
    base.volume.path = "/data/chest.nhdr";
    const json value = other_value(key, key.get(base));
    if (value.is_null()) continue;
    Scene scene = base;
    set_scene_key(scene, key.path, value, "test");
    const json written = scene_to_json(scene);
    const json& section = written.at(std::string(key.section()));
    ASSERT_TRUE(section.contains(std::string(key.name()))) << written.dump();
    EXPECT_EQ(section.at(std::string(key.name())), value);
    EXPECT_NE(key.get(scene), key.get(base)) << "the value changed the scene";
    EXPECT_EQ(key.get(parse_scene(written, "test")), key.get(scene)) << "a round trip keeps it";
    ++checked;
  }
  EXPECT_EQ(checked, expected) << "every key but the structured ones";
}

TEST(SceneKeyRoundTrip, AWrongTypeNamesTheKey) {
  for (const SceneKey& key : SceneKeys::builtin().rows()) {
    if (key.type == KeyType::structured) continue;
    SCOPED_TRACE(key.path);
    const json wrong = key.type == KeyType::text || key.type == KeyType::file ? json(3) : json::object();
    json doc = {{std::string(key.section()), {{std::string(key.name()), wrong}}}};
    if (key.path == "volume.frame") doc["volume"]["path"] = "/data/chest.nhdr";
    try {
      parse_scene(doc, "t.json");
      ADD_FAILURE() << "accepted " << doc.dump();
    } catch (const InputError& e) {
      EXPECT_EQ(e.location(), key.path) << e.what();
    }
  }
}

} // namespace
} // namespace focal

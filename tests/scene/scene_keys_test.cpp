// The table of scene keys (src/focal/scene/scene_keys.h) over all its rows: every row is
// complete and consistent (defaults inside their ranges, slider spans inside the ranges,
// exclusive groups with two sides), and validate() rejects every bounded key just outside
// its range and every number that is not finite, naming the key.
#include <cmath>
#include <limits>
#include <set>

#include <gtest/gtest.h>

#include <focal/core/error.h>
#include <focal/scene/scene.h>
#include <focal/scene/scene_keys.h>

namespace focal {
namespace {

const SceneKeys& table() { return SceneKeys::builtin(); }

TEST(SceneKeys, SectionsAreTheDocumentedOnesInOrder) {
  EXPECT_EQ(table().sections(),
            (std::vector<std::string>{"volume", "transfer_function", "shading", "camera", "dof", "render"}));
}

TEST(SceneKeys, EveryRowIsComplete) {
  for (const SceneKey& k : table().rows()) {
    SCOPED_TRACE(k.path);
    EXPECT_FALSE(k.help.empty());
    EXPECT_FALSE(k.name().empty());
    EXPECT_TRUE(k.get) << "every row tells whether it is set";
    if (k.type == KeyType::choice) EXPECT_GE(k.choices.size(), 2u);
    if (k.type == KeyType::structured) EXPECT_FALSE(k.type_text.empty()) << "the documented type";
    if (k.type != KeyType::structured) EXPECT_TRUE(k.set);
    if (!k.flag.empty()) EXPECT_NE(k.flag.find("--"), std::string::npos) << "a long flag name";
  }
}

TEST(SceneKeys, DefaultsLieWithinTheirRanges) {
  const Scene defaults;
  for (const SceneKey& k : table().rows()) {
    if (k.type == KeyType::structured) continue;
    SCOPED_TRACE(k.path);
    EXPECT_EQ(check_key_value(k, k.get(defaults)), "");
  }
}

TEST(SceneKeys, SliderSpansLieWithinTheRanges) {
  int sliders = 0;
  for (const SceneKey& k : table().rows()) {
    const SliderSpan span = k.slider_span();
    if (span.empty()) continue;
    SCOPED_TRACE(k.path);
    ++sliders;
    EXPECT_TRUE(k.numeric());
    EXPECT_TRUE(k.range.contains(span.lo) && k.range.contains(span.hi))
        << "[" << span.lo << ", " << span.hi << "] outside " << k.range.describe();
  }
  EXPECT_GE(sliders, 15);
}

TEST(SceneKeys, ExclusiveGroupsHaveTwoSides) {
  std::set<std::string> groups;
  for (const SceneKey& k : table().rows())
    if (!k.exclusive_group.empty()) {
      SCOPED_TRACE(k.path);
      EXPECT_TRUE(k.exclusive_side == 1 || k.exclusive_side == 2);
      EXPECT_FALSE(table().excluded_by(k).empty());
      groups.insert(k.exclusive_group);
    }
  EXPECT_EQ(groups.size(), 5u) << "volume, camera, transfer_function.preset, dof.aperture, dof.plane";
  const auto excluded = table().excluded_by(*table().find("dof.f_number"));
  ASSERT_EQ(excluded.size(), 1u);
  EXPECT_EQ(excluded.front()->path, "dof.R");
}

/// Expects validate() to reject `scene`, naming `path`.
void expect_rejected(const Scene& scene, const std::string& path, double value) {
  try {
    table().validate(scene, "render");
    ADD_FAILURE() << path << " = " << value << " was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.location(), path) << e.what();
    EXPECT_EQ(e.source(), "render");
  }
}

TEST(SceneKeys, ValidateRejectsEveryNumberOutsideItsRange) {
  int checked = 0;
  for (const SceneKey& k : table().rows()) {
    if (!k.numeric()) continue;
    SCOPED_TRACE(k.path);
    std::vector<double> outside;
    if (k.range.bounded_below()) outside.push_back(k.range.min_open ? k.range.min : k.range.min - 1.0);
    if (k.range.bounded_above()) outside.push_back(k.range.max_open ? k.range.max : k.range.max + 1.0);
    if (k.type != KeyType::integer)
      outside.insert(outside.end(),
                     {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()});
    for (double v : outside) {
      Scene s;
      s.volume.path = "head.nrrd"; // volume.frame is a frame of a file
      k.set(s, k.type == KeyType::integer ? KeyValue{static_cast<std::int64_t>(v)} : KeyValue{v});
      expect_rejected(s, k.path, v);
      ++checked;
    }
  }
  EXPECT_GE(checked, 60);
}

TEST(SceneKeys, ValidateAcceptsTheDefaultsAndRejectsANonFiniteVector) {
  Scene s;
  EXPECT_NO_THROW(table().validate(s, "render"));
  s.camera.eye.y = std::numeric_limits<double>::infinity();
  expect_rejected(s, "camera.eye", s.camera.eye.y);
}

TEST(SceneKeys, ValuesPrintAsSceneFileText) {
  const SceneKey& ambient = *table().find("shading.ambient");
  EXPECT_EQ(key_value_text(ambient, KeyValue{double{0.3f}}), "0.3") << "a float's shortest decimal";
  EXPECT_EQ(key_value_text(*table().find("dof.mode"), KeyValue{std::string("paper")}), "\"paper\"");
  EXPECT_EQ(key_value_text(*table().find("dof.focus"), KeyValue{}), "unset");
  EXPECT_EQ(check_key_value(*table().find("dof.grid"), KeyValue{std::int64_t{17}}), "must be in [1, 16], got 17");
  EXPECT_EQ(check_key_value(*table().find("dof.mode"), KeyValue{std::string("fast")}),
            "expected one of paper, calibrated, got \"fast\"");
}

} // namespace
} // namespace focal

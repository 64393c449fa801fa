// transfer_function.opacity_scale in scene files: read, range-checked, written back.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <focal/core/error.h>
#include <focal/io/scene_file.h>

namespace focal {

TEST(SceneOpacityScale, ReadsAndRoundTrips) {
  const Scene s = parse_scene(nlohmann::json::parse(R"({"transfer_function": {"opacity_scale": 0.25}})"), "s.json");
  EXPECT_EQ(s.transfer_function.opacity_scale, 0.25);
  EXPECT_EQ(parse_scene(scene_to_json(s), "again").transfer_function.opacity_scale, 0.25);
  EXPECT_EQ(parse_scene(nlohmann::json::object(), "empty").transfer_function.opacity_scale, 1.0);
  EXPECT_FALSE(scene_to_json(Scene{})["transfer_function"].contains("opacity_scale")) << "the default is not written";
}

TEST(SceneOpacityScale, NegativeIsAnErrorNamingTheKey) {
  try {
    parse_scene(nlohmann::json::parse(R"({"transfer_function": {"opacity_scale": -1}})"), "s.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.location(), "transfer_function.opacity_scale");
  }
}

} // namespace focal

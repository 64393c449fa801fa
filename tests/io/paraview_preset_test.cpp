#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <focal/core/error.h>
#include <focal/io/scene_file.h>

#include "support/test_data.h"

namespace focal {
namespace {

// Two presets in ParaView's export format; "Bone" has opacity points at other positions
// than its colour points.
constexpr const char* k_presets = R"([
  {"Name": "Grey", "ColorSpace": "RGB", "RGBPoints": [0, 0, 0, 0, 100, 1, 1, 1]},
  {"Name": "Bone", "ColorSpace": "Lab", "NanColor": [1, 0, 0],
   "RGBPoints": [0, 0, 0, 0, 200, 1, 0.5, 0],
   "Points": [0, 0, 0.5, 0, 50, 0.2, 0.5, 0, 200, 1, 0.5, 0]}
])";

std::filesystem::path write_preset(const std::string& text, const std::string& name = "presets.json") {
  const auto path = test::temp_dir("paraview_preset") / name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

InputError import_error(const std::string& text, const std::string& name = {}) {
  const auto path = write_preset(text);
  try {
    import_paraview_preset(path.string(), name);
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path.string());
    return e;
  }
  ADD_FAILURE() << "no error for " << text;
  return InputError("", "", "");
}

TEST(ParaviewPreset, ImportsTheFirstPresetWithARampWithoutOpacityPoints) {
  const TransferFunction tf = import_paraview_preset(write_preset(k_presets).string());
  EXPECT_EQ(tf.kind, TfKind::one_d);
  ASSERT_EQ(tf.tf1d.points.size(), 2u);
  EXPECT_EQ(tf.tf1d.points[0].value, 0.0);
  EXPECT_EQ(tf.tf1d.points[0].rgba, glm::vec4(0, 0, 0, 0));
  EXPECT_EQ(tf.tf1d.points[1].value, 100.0);
  EXPECT_EQ(tf.tf1d.points[1].rgba, glm::vec4(1, 1, 1, 1));
}

TEST(ParaviewPreset, MergesColourAndOpacityAtTheUnionOfPositions) {
  const TransferFunction tf = import_paraview_preset(write_preset(k_presets).string(), "Bone");
  ASSERT_EQ(tf.tf1d.points.size(), 3u);
  EXPECT_EQ(tf.tf1d.points[1].value, 50.0);
  // colour interpolated a quarter of the way from black to (1, 0.5, 0); opacity exact
  EXPECT_FLOAT_EQ(tf.tf1d.points[1].rgba.r, 0.25f);
  EXPECT_FLOAT_EQ(tf.tf1d.points[1].rgba.g, 0.125f);
  EXPECT_FLOAT_EQ(tf.tf1d.points[1].rgba.a, 0.2f);
  EXPECT_EQ(tf.tf1d.points[2].rgba, glm::vec4(1, 0.5f, 0, 1));
}

TEST(ParaviewPreset, AcceptsASinglePresetObject) {
  const auto tf = import_paraview_preset(write_preset(R"({"Name": "X", "RGBPoints": [5, 1, 0, 0]})").string());
  ASSERT_EQ(tf.tf1d.points.size(), 1u);
  EXPECT_EQ(tf.tf1d.points[0].rgba, glm::vec4(1, 0, 0, 0));
}

TEST(ParaviewPreset, RejectsAnUnknownNameListingTheAvailableOnes) {
  const InputError e = import_error(k_presets, "Jet");
  EXPECT_EQ(e.message(), "no preset named \"Jet\" (available: Grey, Bone)");
}

TEST(ParaviewPreset, RejectsBadPointListsNamingThePath) {
  EXPECT_EQ(import_error(R"([{"Name": "A"}])").location(), "[0].RGBPoints");
  const InputError odd = import_error(R"([{"RGBPoints": [0, 1, 1]}])");
  EXPECT_EQ(odd.location(), "[0].RGBPoints");
  EXPECT_NE(odd.message().find("4-tuples"), std::string::npos) << odd.what();
  EXPECT_EQ(import_error(R"([{"RGBPoints": [0, 1, 2, 1]}])").location(), "[0].RGBPoints[2]");
  EXPECT_EQ(import_error(R"([{"RGBPoints": [0, 1, 1, 1], "Points": [0, 1.5, 0.5, 0]}])").location(), "[0].Points[1]");
}

TEST(ParaviewPreset, RejectsMalformedJsonWithALine) {
  EXPECT_EQ(import_error("[\n{\"RGBPoints\": [0 1]}]").location(), "2:18");
}

TEST(ParaviewPreset, SceneImportsAPresetRelativeToTheSceneAndRescalesIt) {
  const auto preset = write_preset(k_presets);
  const auto scene_path = preset.parent_path() / "scene.json";
  std::ofstream(scene_path) << R"({"transfer_function": {"paraview_preset": "presets.json", "preset_name": "Bone",
                                   "preset_range": [100, 300], "reference_length": 2}})";
  const Scene s = load_scene_file(scene_path.string());
  const auto& points = s.transfer_function.tf1d.points;
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0].value, 100.0);
  EXPECT_EQ(points[1].value, 150.0);
  EXPECT_EQ(points[2].value, 300.0);
  EXPECT_EQ(s.transfer_function.reference_length, 2.0);
  // saved as plain points: the scene no longer depends on the preset file
  const Scene back = parse_scene(scene_to_json(s), "round trip");
  EXPECT_EQ(back.transfer_function.tf1d.points.size(), 3u);
}

TEST(ParaviewPreset, SceneReportsAMissingPresetFile) {
  const nlohmann::json j = nlohmann::json::parse(R"({"transfer_function": {"paraview_preset": "absent.json"}})");
  try {
    parse_scene(j, "scene.json", "/nonexistent");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/absent.json");
    EXPECT_NE(e.message().find("cannot open ParaView preset"), std::string::npos) << e.what();
  }
}

} // namespace
} // namespace focal

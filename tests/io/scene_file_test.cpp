#include <focal/io/scene_file.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <focal/core/error.h>
#include <focal/frame/demo_scene.h>

#include "support/test_data.h"

namespace focal {
namespace {

using nlohmann::json;

Scene parse(const std::string& text) { return parse_scene(json::parse(text), "test.json"); }

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// The InputError that parsing `text` throws (fails the test if none).
InputError parse_error(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << text;
  return InputError("", "", "");
}

TEST(SceneFile, ParsesEverySection) {
  const Scene s = parse(R"({
    "volume": {"path": "/data/chest.nhdr", "frame": 2},
    "transfer_function": {"type": "1d", "reference_length": 0.5,
      "points": [{"value": 10, "color": [1, 0.5, 0], "alpha": 0.25}, {"value": 0, "color": [0, 0, 0], "alpha": 0}]},
    "shading": {"model": "emission_absorption", "ambient": 0.1, "diffuse": 0.8, "specular": 0.2,
                "shininess": 10, "gradients": "precomputed"},
    "camera": {"eye": [0, -500, 0], "target": [1, 2, 3], "up": [0, 0, 1], "fov_y": 40},
    "dof": {"enabled": true, "mode": "calibrated", "focus": [4, 5, 6], "R": 0.08, "grid": 3},
    "render": {"width": 640, "height": 480, "slice_distance": 0.7, "background": [0.1, 0.2, 0.3, 0.5],
               "renderer": "reference", "lens_samples": 256, "lens_noise": 0.002, "seed": 18446744073709551615,
               "tonemap": "aces", "exposure": 1.5}})");
  EXPECT_EQ(s.volume.path, "/data/chest.nhdr");
  EXPECT_EQ(s.volume.frame, 2);
  EXPECT_FALSE(s.volume.demo);
  const auto& tf = s.transfer_function;
  EXPECT_EQ(tf.kind, TfKind::one_d);
  EXPECT_EQ(tf.reference_length, 0.5);
  ASSERT_EQ(tf.tf1d.points.size(), 2u);
  EXPECT_EQ(tf.tf1d.points[0].value, 0.0); // sorted by value
  EXPECT_EQ(tf.tf1d.points[1].rgba, glm::vec4(1.0f, 0.5f, 0.0f, 0.25f));
  EXPECT_EQ(s.shading.model, ShadingModel::emission_absorption);
  EXPECT_FLOAT_EQ(s.shading.ambient, 0.1f);
  EXPECT_FLOAT_EQ(s.shading.diffuse, 0.8f);
  EXPECT_FLOAT_EQ(s.shading.specular, 0.2f);
  EXPECT_FLOAT_EQ(s.shading.shininess, 10.0f);
  EXPECT_EQ(s.shading.gradients, GradientMode::precomputed);
  EXPECT_EQ(s.camera.eye, glm::dvec3(0, -500, 0));
  EXPECT_EQ(s.camera.target, glm::dvec3(1, 2, 3));
  EXPECT_EQ(s.camera.up, glm::dvec3(0, 0, 1));
  EXPECT_EQ(s.camera.fov_y, 40.0);
  EXPECT_FALSE(s.camera_fit);
  EXPECT_TRUE(s.dof.enabled);
  EXPECT_EQ(s.dof.mode, DofMode::calibrated);
  EXPECT_EQ(s.dof.focus, glm::dvec3(4, 5, 6));
  EXPECT_EQ(s.dof.rate, 0.08);
  EXPECT_EQ(s.dof.grid, 3);
  EXPECT_EQ(s.render.width, 640);
  EXPECT_EQ(s.render.height, 480);
  EXPECT_EQ(s.render.slice_distance, 0.7);
  EXPECT_EQ(s.render.background, glm::vec4(0.1f, 0.2f, 0.3f, 0.5f));
  EXPECT_EQ(s.render.renderer, "reference");
  EXPECT_EQ(s.render.lens_samples, 256);
  EXPECT_EQ(s.render.lens_noise, 0.002);
  EXPECT_EQ(s.render.seed, 18446744073709551615ull);
  EXPECT_EQ(s.render.tonemap, Tonemap::aces);
  EXPECT_FLOAT_EQ(s.render.exposure, 1.5f);
}

TEST(SceneFile, ParsesA2DTransferFunctionAndANamedView) {
  const Scene s = parse(R"({"volume": {"demo": true}, "camera": {"view": "left", "fov_y": 25},
    "transfer_function": {"type": "2d", "primitives": [
      {"shape": "gaussian", "center": [0.5, 0.1], "half_size": [0.1, 0.05], "color": [1, 0, 0], "alpha": 0.5}]}})");
  EXPECT_TRUE(s.volume.demo);
  EXPECT_EQ(s.camera_fit, NamedView::left);
  EXPECT_EQ(s.camera.fov_y, 25.0);
  ASSERT_EQ(s.transfer_function.kind, TfKind::two_d);
  ASSERT_EQ(s.transfer_function.tf2d.primitives.size(), 1u);
  const auto& p = s.transfer_function.tf2d.primitives[0];
  EXPECT_EQ(p.shape, Tf2DShape::gaussian);
  EXPECT_EQ(p.center, glm::dvec2(0.5, 0.1));
  EXPECT_EQ(p.half_size, glm::dvec2(0.1, 0.05));
  EXPECT_EQ(p.rgba, glm::vec4(1, 0, 0, 0.5f));
}

TEST(SceneFile, AbsentKeysAndNullTakeTheDefaults) {
  Scene defaults;
  defaults.camera_fit = NamedView::anterior; // no camera position given: fitted (docs/scene-format.md)
  for (const char* text : {"{}", R"({"dof": {}, "render": {"width": null}, "camera": {"eye": null}})"}) {
    const Scene s = parse(text);
    EXPECT_EQ(scene_to_json(s), scene_to_json(defaults)) << text;
  }
}

TEST(SceneFile, ACameraWithoutAPositionIsFittedFromTheFront) {
  const Scene lens_only = parse(R"({"camera": {"fov_y": 40, "shift_x": 0.1}})");
  EXPECT_EQ(lens_only.camera_fit, NamedView::anterior);
  EXPECT_EQ(lens_only.camera.fov_y, 40.0);
  EXPECT_EQ(lens_only.camera.shift_x, 0.1);
  for (const char* text : {R"({"camera": {"eye": [0, 0, 5]}})", R"({"camera": {"target": [1, 2, 3]}})",
                           R"({"camera": {"up": [1, 0, 0]}})"}) {
    const Scene s = parse(text);
    EXPECT_FALSE(s.camera_fit) << text << ": a position given is an explicit camera";
  }
  // the explicit camera round-trips as explicit, the fitted one as fitted
  EXPECT_FALSE(parse(scene_to_json(parse(R"({"camera": {"eye": [0, 0, 1]}})")).dump()).camera_fit);
  EXPECT_EQ(parse(scene_to_json(lens_only).dump()).camera_fit, NamedView::anterior);
}

TEST(SceneFile, RejectsNegativeRateNamingThePath) {
  const InputError e = parse_error(R"({"dof": {"R": -1}})");
  EXPECT_EQ(e.source(), "test.json");
  EXPECT_EQ(e.location(), "dof.R");
  EXPECT_EQ(e.message(), "must be >= 0, got -1");
  EXPECT_STREQ(e.what(), "test.json:dof.R: must be >= 0, got -1");
}

TEST(SceneFile, RejectsUnknownKeyListingTheExpectedKeys) {
  const InputError e = parse_error(R"({"dof": {"iris": 1}})");
  EXPECT_EQ(e.location(), "dof.iris");
  EXPECT_EQ(e.message(),
            "unknown key (expected one of enabled, mode, focus, R, f_number, focal_length, world_unit_mm, grid, "
            "tilt_x, tilt_y, focal_plane, axial_ca, lateral_ca, aperture)");
}

TEST(SceneFile, RejectsQuotedIntegerShowingTheValue) {
  const InputError e = parse_error(R"({"render": {"width": "512"}})");
  EXPECT_EQ(e.location(), "render.width");
  EXPECT_EQ(e.message(), "expected an integer, got \"512\"");
}

TEST(SceneFile, ListsEnumLabelsFromTheLabelTable) {
  const InputError e = parse_error(R"({"dof": {"mode": "fast"}})");
  EXPECT_EQ(e.message(), "expected one of paper, calibrated, got \"fast\"");
}

/// One bad scene: its JSON, the path the error must name and a part of the message.
struct BadScene {
  const char* name;
  const char* json;
  const char* location;
  const char* message;
};

void PrintTo(const BadScene& c, std::ostream* os) { *os << c.name; }

class SceneFileValidation : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneFileValidation, RejectsNamingTheJsonPath) {
  const BadScene& c = GetParam();
  const InputError e = parse_error(c.json);
  EXPECT_EQ(e.source(), "test.json");
  EXPECT_EQ(e.location(), c.location);
  EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
}

const BadScene k_bad_scenes[] = {
    {"RootNotAnObject", "[]", "", "expected an object, got an array"},
    {"UnknownSection", R"({"lights": {}})", "lights", "expected one of volume, transfer_function, shading"},
    {"EmptyVolume", R"({"volume": {}})", "volume", "expected \"path\" or \"demo\": true"},
    {"DemoAndPath", R"({"volume": {"demo": true, "path": "a.nrrd"}})", "volume.path",
     "not allowed together with volume.demo"},
    {"NegativeFrame", R"({"volume": {"path": "a.nrrd", "frame": -1}})", "volume.frame", "must be >= 0, got -1"},
    {"FractionalFrame", R"({"volume": {"path": "a.nrrd", "frame": 1.5}})", "volume.frame", "expected an integer"},
    {"TfType", R"({"transfer_function": {"type": "3d"}})", "transfer_function.type",
     "expected one of 1d, 2d, got \"3d\""},
    {"PointAlpha", R"({"transfer_function": {"points": [{"value": 0}, {"value": 1, "alpha": 2}]}})",
     "transfer_function.points[1].alpha", "must be in [0, 1], got 2"},
    {"PointColorSize", R"({"transfer_function": {"points": [{"value": 0, "color": [1, 1]}]}})",
     "transfer_function.points[0].color", "expected an array of 3 numbers, got [1,1]"},
    {"PointColorRange", R"({"transfer_function": {"points": [{"value": 0, "color": [1, -0.5, 0]}]}})",
     "transfer_function.points[0].color[1]", "must be in [0, 1], got -0.5"},
    {"PointWithoutValue", R"({"transfer_function": {"points": [{"alpha": 1}]}})", "transfer_function.points[0].value",
     "missing required key"},
    {"PointsNotAList", R"({"transfer_function": {"points": {"value": 0}}})", "transfer_function.points",
     "expected an array, got an object"},
    {"PrimitiveShape",
     R"({"transfer_function": {"type": "2d", "primitives": [{"shape": "disk", "center": [0, 0], "half_size": [1, 1]}]}})",
     "transfer_function.primitives[0].shape", "expected one of box, triangle, gaussian"},
    {"PrimitiveHalfSize",
     R"({"transfer_function": {"type": "2d", "primitives": [{"center": [0, 0], "half_size": [1, 0]}]}})",
     "transfer_function.primitives[0].half_size[1]", "must be > 0, got 0"},
    {"PrimitivesWithout2d", R"({"transfer_function": {"primitives": [{"center": [0, 0], "half_size": [1, 1]}]}})",
     "transfer_function.primitives", "needs type \"2d\""},
    {"ReferenceLength", R"({"transfer_function": {"reference_length": 0}})", "transfer_function.reference_length",
     "must be > 0, got 0"},
    {"PresetNameWithoutPreset", R"({"transfer_function": {"preset_name": "Jet"}})", "transfer_function.preset_name",
     "needs paraview_preset"},
    {"PresetAndPoints", R"({"transfer_function": {"paraview_preset": "a.json", "points": []}})",
     "transfer_function.points", "not allowed together with transfer_function.paraview_preset"},
    {"ShadingModel", R"({"shading": {"model": "pbr"}})", "shading.model", "expected one of emission_absorption, phong"},
    {"NegativeAmbient", R"({"shading": {"ambient": -0.1}})", "shading.ambient", "must be >= 0, got -0.1"},
    {"Gradients", R"({"shading": {"gradients": "cached"}})", "shading.gradients", "on_the_fly, precomputed"},
    {"FovTooLarge", R"({"camera": {"fov_y": 180}})", "camera.fov_y", "must be in (0, 180), got 180"},
    {"FovZero", R"({"camera": {"fov_y": 0}})", "camera.fov_y", "must be in (0, 180), got 0"},
    {"EyeIsTarget", R"({"camera": {"eye": [1, 2, 3], "target": [1, 2, 3]}})", "camera.target",
     "must differ from camera.eye"},
    {"UpAlongView", R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 0, 2]}})", "camera.up",
     "must not be parallel to the view direction"},
    {"ZeroUp", R"({"camera": {"up": [0, 0, 0]}})", "camera.up", "must not be parallel"},
    {"EyeNotAVector", R"({"camera": {"eye": "front"}})", "camera.eye", "expected an array of 3 numbers, got \"front\""},
    {"ViewAndEye", R"({"camera": {"view": "left", "eye": [0, 0, 1]}})", "camera.eye",
     "not allowed together with camera.view"},
    {"ViewLabel", R"({"camera": {"view": "front"}})", "camera.view",
     "expected one of anterior, posterior, left, right, superior, inferior, got \"front\""},
    {"EnabledNotBool", R"({"dof": {"enabled": 1}})", "dof.enabled", "expected true or false, got 1"},
    {"FocusSize", R"({"dof": {"focus": [1, 2]}})", "dof.focus", "expected an array of 3 numbers"},
    {"GridZero", R"({"dof": {"grid": 0}})", "dof.grid", "must be in [1, 16], got 0"},
    {"GridTooLarge", R"({"dof": {"grid": 17}})", "dof.grid", "must be in [1, 16], got 17"},
    {"RateNotANumber", R"({"dof": {"R": "0.5"}})", "dof.R", "expected a number, got \"0.5\""},
    {"WidthZero", R"({"render": {"width": 0}})", "render.width", "must be in [1, 16384], got 0"},
    {"HeightTooLarge", R"({"render": {"height": 16385}})", "render.height", "must be in [1, 16384], got 16385"},
    {"HugeWidth", R"({"render": {"width": 18446744073709551615}})", "render.width", "must be in [1, 16384]"},
    {"NegativeSliceDistance", R"({"render": {"slice_distance": -0.5}})", "render.slice_distance",
     "must be >= 0, got -0.5"},
    {"BackgroundRange", R"({"render": {"background": [0, 2, 0]}})", "render.background[1]", "must be in [0, 1], got 2"},
    {"BackgroundSize", R"({"render": {"background": [0, 0, 0, 1, 1]}})", "render.background",
     "expected an array of 3 or 4 numbers"},
    {"Backend", R"({"render": {"backend": "vulkan"}})", "render.backend", "expected one of cpu, gl"},
    {"FNumberWithRate", R"({"dof": {"R": 0.1, "f_number": 2.8}})", "dof.R", "not allowed together with dof.f_number"},
    {"FNumberZero", R"({"dof": {"f_number": 0}})", "dof.f_number", "must be > 0, got 0"},
    {"FocalLengthNegative", R"({"dof": {"focal_length": -50}})", "dof.focal_length", "must be > 0, got -50"},
    {"Tilt90", R"({"dof": {"tilt_x": 90}})", "dof.tilt_x", "must be in (-90, 90), got 90"},
    {"ApertureShape", R"({"dof": {"aperture": "hexagon"}})", "dof.aperture", "expected one of disk, gaussian"},
    {"TiltNotANumber", R"({"dof": {"tilt_y": "10"}})", "dof.tilt_y", "expected a number"},
    {"FocalPlaneTwoPoints", R"({"dof": {"focal_plane": [[0, 0, 0], [1, 0, 0]]}})", "dof.focal_plane",
     "expected three points"},
    {"FocalPlanePointSize", R"({"dof": {"focal_plane": [[0, 0, 0], [1, 0], [0, 1, 0]]}})", "dof.focal_plane[1]",
     "expected an array of 3 numbers"},
    {"FocalPlaneWithFocus", R"({"dof": {"focus": [0, 0, 0], "focal_plane": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}})",
     "dof.focus", "not allowed together with dof.focal_plane"},
    {"FocalPlaneWithTilt", R"({"dof": {"tilt_x": 5, "focal_plane": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}})", "dof.tilt_x",
     "not allowed together with dof.focal_plane"},
    {"AxialCa", R"({"dof": {"axial_ca": 0.6}})", "dof.axial_ca", "must be in [-0.5, 0.5], got 0.6"},
    {"LateralCa", R"({"dof": {"lateral_ca": -0.2}})", "dof.lateral_ca", "must be in [-0.1, 0.1], got -0.2"},
    {"Shift", R"({"camera": {"shift_x": 1.5}})", "camera.shift_x", "must be in [-1, 1], got 1.5"},
    {"RendererNotAString", R"({"render": {"renderer": 3}})", "render.renderer", "expected a string"},
    {"ReferenceOnGl", R"({"render": {"backend": "gl", "renderer": "reference"}})", "render.backend",
     "the reference renderer runs on the CPU only"},
    {"BackendConflicts", R"({"render": {"backend": "cpu", "renderer": "gl"}})", "render.backend",
     "conflicts with render.renderer \"gl\""},
    {"LensSamples", R"({"render": {"lens_samples": 0}})", "render.lens_samples", "must be >= 1, got 0"},
    {"LensNoise", R"({"render": {"lens_noise": -0.01}})", "render.lens_noise", "must be >= 0, got -0.01"},
    {"NegativeSeed", R"({"render": {"seed": -1}})", "render.seed", "must be >= 0, got -1"},
    {"Tonemap", R"({"render": {"tonemap": "filmic"}})", "render.tonemap", "expected one of none, reinhard, aces"},
    {"Exposure", R"({"render": {"exposure": 0}})", "render.exposure", "must be > 0, got 0"},
};

INSTANTIATE_TEST_SUITE_P(SceneFile, SceneFileValidation, ::testing::ValuesIn(k_bad_scenes),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(SceneFile, ALensGivenByItsFNumberRoundTrips) {
  const Scene s = parse(R"({"dof": {"enabled": true, "f_number": 2.8, "focal_length": 85, "world_unit_mm": 10}})");
  EXPECT_EQ(s.dof.f_number, 2.8);
  EXPECT_EQ(s.dof.focal_length, 85.0);
  EXPECT_EQ(s.dof.world_unit_mm, 10.0);
  const json j = scene_to_json(s);
  EXPECT_FALSE(j["dof"].contains("R")) << "R follows from the f-number";
  EXPECT_EQ(scene_to_json(parse_scene(j, "again")), j);
  Scene overridden = s;
  apply_override(overridden, "dof.R=0.02"); // the other form replaces it
  EXPECT_FALSE(overridden.dof.f_number.has_value());
  EXPECT_EQ(overridden.dof.rate, 0.02);
}

// Scene files from before the renderer was one name: "backend" with "renderer": "slice" or
// "reference". The reader's migration is the one place that spelling still reads.
TEST(SceneFile, ReadsTheOlderBackendAndRendererPair) {
  const auto renderer = [](const char* render) {
    return parse_scene(json::parse(std::string(R"({"render": )") + render + "}"), "test").render.renderer;
  };
  EXPECT_EQ(renderer(R"({"backend": "gl", "renderer": "slice"})"), "gl");
  EXPECT_EQ(renderer(R"({"backend": "cpu", "renderer": "slice"})"), "cpu");
  EXPECT_EQ(renderer(R"({"backend": "gl"})"), "gl");
  EXPECT_EQ(renderer(R"({"renderer": "slice"})"), "cpu");
  EXPECT_EQ(renderer(R"({"backend": "cpu", "renderer": "reference"})"), "reference");
  EXPECT_EQ(renderer(R"({"renderer": "gl"})"), "gl");
  EXPECT_EQ(renderer(R"({})"), "cpu");
  // a name outside the registry (backends/make_renderer.cpp) is kept: make_renderer and the
  // command line reject it (tests/cpu/renderer_api_test.cpp, tests/cli/error_test.cpp)
  EXPECT_EQ(renderer(R"({"renderer": "path"})"), "path");
}

TEST(SceneFile, TheOlderSpellingWritesBackAsTheNewOne) {
  const Scene s = parse_scene(json::parse(R"({"render": {"backend": "gl", "renderer": "slice"}})"), "old.json");
  const json j = scene_to_json(s);
  EXPECT_EQ(j["render"]["renderer"], "gl");
  EXPECT_FALSE(j["render"].contains("backend"));
}

TEST(SceneFile, ReportsMalformedJsonWithLineAndColumn) {
  const auto dir = test::temp_dir("scene_file");
  const auto path = (dir / "broken.json").string();
  write_file(path, "{\n  \"dof\": {\n    \"R\": 0.5,\n  }\n}\n");
  try {
    load_scene_file(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_EQ(e.location(), "4:3");
    EXPECT_NE(e.message().find("invalid JSON"), std::string::npos) << e.what();
    EXPECT_EQ(e.message().find("json.exception"), std::string::npos) << e.what();
  }
}

TEST(SceneFile, ReportsAMissingFile) {
  const auto path = (test::temp_dir("scene_file") / "absent.json").string();
  try {
    load_scene_file(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_NE(e.message().find("cannot open scene file"), std::string::npos) << e.what();
  }
}

TEST(SceneFile, ResolvesRelativeVolumePathsAgainstTheFileFolder) {
  const auto dir = test::temp_dir("scene_file");
  std::filesystem::create_directories(dir / "scenes");
  write_file(dir / "scenes" / "a.json", R"({"volume": {"path": "../data/ct.nhdr"}} // comments are allowed)");
  write_file(dir / "scenes" / "b.json", R"({"volume": {"path": "/abs/ct.nhdr"}})");
  EXPECT_EQ(load_scene_file((dir / "scenes" / "a.json").string()).volume.path, (dir / "data" / "ct.nhdr").string());
  EXPECT_EQ(load_scene_file((dir / "scenes" / "b.json").string()).volume.path, "/abs/ct.nhdr");
}

/// A scene using every feature, with values that are not exactly representable in binary.
Scene rich_scene() {
  Scene s = make_demo_scene();
  s.volume = {"/data/x.nii.gz", 3, false};
  s.transfer_function.kind = TfKind::two_d;
  s.transfer_function.reference_length = 0.1;
  s.transfer_function.tf2d.primitives = {{Tf2DShape::triangle, {0.3, 0.01}, {0.1, 0.7}, {0.1f, 0.2f, 0.3f, 0.7f}}};
  s.camera_fit.reset();
  s.camera = {{0.1, -300.3, 7.0}, {1.0 / 3.0, 2.0, 3.0}, {0.0, 0.0, 1.0}, 33.3};
  s.dof.focus.reset();
  s.render.seed = 12345678901234567ull;
  s.render.exposure = 0.7f;
  s.render.background = {0.3f, 0.1f, 0.9f, 0.25f};
  s.camera.shift_x = 0.125, s.camera.shift_y = -1.0 / 3.0;
  s.dof.tilt_x = 33.3, s.dof.tilt_y = -0.1;
  s.dof.axial_ca = 0.07, s.dof.lateral_ca = -0.003;
  s.dof.aperture = Aperture::gaussian;
  return s;
}

Scene three_point_scene() {
  Scene s = make_demo_scene();
  s.dof.focus.reset();
  s.dof.focal_plane = std::array<glm::dvec3, 3>{glm::dvec3{0.1, 0.2, 0.3}, {10.0, -2.0, 1.0 / 7.0}, {0.0, 5.0, 9.0}};
  return s;
}

TEST(SceneFile, RoundTripsExactly) {
  for (const Scene& s : {make_demo_scene(), rich_scene(), three_point_scene(), Scene{}}) {
    const json j = scene_to_json(s);
    const Scene back = parse_scene(j, "round trip");
    EXPECT_EQ(scene_to_json(back), j);
    EXPECT_EQ(back.render.background, s.render.background);
    EXPECT_EQ(back.camera.eye, s.camera.eye);
    EXPECT_EQ(back.camera.shift_x, s.camera.shift_x);
    EXPECT_EQ(back.camera.shift_y, s.camera.shift_y);
    EXPECT_EQ(back.dof.tilt_x, s.dof.tilt_x);
    EXPECT_EQ(back.dof.tilt_y, s.dof.tilt_y);
    EXPECT_EQ(back.dof.focal_plane, s.dof.focal_plane);
    EXPECT_EQ(back.dof.axial_ca, s.dof.axial_ca);
    EXPECT_EQ(back.dof.lateral_ca, s.dof.lateral_ca);
    EXPECT_EQ(back.dof.aperture, s.dof.aperture);
    EXPECT_EQ(back.transfer_function.tf1d.points.size(), s.transfer_function.tf1d.points.size());
    for (std::size_t i = 0; i < s.transfer_function.tf1d.points.size(); ++i) {
      EXPECT_EQ(back.transfer_function.tf1d.points[i].value, s.transfer_function.tf1d.points[i].value);
      EXPECT_EQ(back.transfer_function.tf1d.points[i].rgba, s.transfer_function.tf1d.points[i].rgba);
    }
  }
}

TEST(SceneFile, WritesFloatsAsTheirShortestDecimal) {
  const json j = scene_to_json(make_demo_scene());
  EXPECT_EQ(j["render"]["background"].dump(), "[0.05,0.05,0.07,1.0]");
}

TEST(SceneFile, SavesAtomicallyAndLoadsBack) {
  const auto dir = test::temp_dir("scene_file");
  const auto path = (dir / "saved.json").string();
  write_file(path, "old contents");
  const Scene s = rich_scene();
  save_scene_file(s, path);
  EXPECT_EQ(scene_to_json(load_scene_file(path)), scene_to_json(s));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1); // no temporary left behind
  EXPECT_THROW(save_scene_file(s, (dir / "no" / "such" / "dir.json").string()), InputError);
}

TEST(SceneFile, ExampleScenesParse) {
  const auto scenes = std::filesystem::path(FOCAL_SOURCE_DIR) / "scenes";
  for (const char* name : {"demo.json", "chest-ct.json", "mri-head.json"}) {
    SCOPED_TRACE(name);
    const Scene s = load_scene_file((scenes / name).string());
    if (s.volume.demo) continue;
    // The sample volumes live in data/, beside scenes/.
    const auto expected = test::sample_data_file(std::filesystem::path(s.volume.path).filename().string());
    ASSERT_FALSE(expected.empty()) << s.volume.path;
    EXPECT_TRUE(std::filesystem::equivalent(s.volume.path, expected)) << s.volume.path;
  }
}

TEST(SceneFile, DemoSceneFileMatchesTheBuiltInDemo) {
  const auto path = std::filesystem::path(FOCAL_SOURCE_DIR) / "scenes" / "demo.json";
  EXPECT_EQ(scene_to_json(load_scene_file(path.string())), scene_to_json(make_demo_scene()));
}

} // namespace
} // namespace focal

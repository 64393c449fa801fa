// Command-line overrides of scene keys: apply_override("dof.R=0.6").
#include <focal/io/scene_file.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <focal/core/error.h>
#include <focal/frame/demo_scene.h>

namespace focal {
namespace {

InputError override_error(Scene scene, const std::string& assignment) {
  try {
    apply_override(scene, assignment);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << assignment;
  return InputError("", "", "");
}

TEST(SceneOverride, SetsANumber) {
  Scene s = make_demo_scene();
  apply_override(s, "dof.R=0.6");
  EXPECT_EQ(s.dof.rate, 0.6);
}

TEST(SceneOverride, TakesABareWordAsAString) {
  Scene s;
  apply_override(s, "dof.mode=calibrated");
  apply_override(s, "render.tonemap=\"aces\"");
  EXPECT_EQ(s.dof.mode, DofMode::calibrated);
  EXPECT_EQ(s.render.tonemap, Tonemap::aces);
}

TEST(SceneOverride, AddsKeysAbsentFromTheScene) {
  Scene s; // no focus, no volume, no reference length
  apply_override(s, "dof.focus=[1,2,3]");
  apply_override(s, "volume.path=ct.nhdr");
  apply_override(s, "transfer_function.reference_length=0.25");
  EXPECT_EQ(s.dof.focus, glm::dvec3(1, 2, 3));
  EXPECT_EQ(s.volume.path, "ct.nhdr"); // relative to the working directory: not resolved
  EXPECT_EQ(s.transfer_function.reference_length, 0.25);
}

TEST(SceneOverride, SetsNestedArraysAndIndexedElements) {
  Scene s;
  apply_override(s, R"(transfer_function.points=[{"value": 5, "color": [1, 0, 0], "alpha": 1}, {"value": 1}])");
  ASSERT_EQ(s.transfer_function.tf1d.points.size(), 2u);
  EXPECT_EQ(s.transfer_function.tf1d.points[0].value, 1.0);
  apply_override(s, "transfer_function.points[1].alpha=0.5");
  apply_override(s, "camera.eye[2]=7");
  EXPECT_EQ(s.transfer_function.tf1d.points[1].rgba, glm::vec4(1, 0, 0, 0.5f));
  EXPECT_EQ(s.camera.eye, glm::dvec3(0, 0, 7));
}

TEST(SceneOverride, ReplacesExclusiveKeys) {
  Scene s = make_demo_scene(); // camera fitted from the front
  apply_override(s, "camera.eye=[0,0,500]");
  EXPECT_FALSE(s.camera_fit);
  EXPECT_EQ(s.camera.eye, glm::dvec3(0, 0, 500));
  apply_override(s, "camera.view=left");
  EXPECT_EQ(s.camera_fit, NamedView::left);
  apply_override(s, "volume.path=/data/ct.nhdr");
  EXPECT_FALSE(s.volume.demo);
  apply_override(s, "volume.demo=true");
  EXPECT_TRUE(s.volume.demo);
  EXPECT_TRUE(s.volume.path.empty());
}

TEST(SceneOverride, NullRestoresTheDefault) {
  Scene s = make_demo_scene();
  apply_override(s, "dof.focus=null");
  EXPECT_FALSE(s.dof.focus);
}

TEST(SceneOverride, ReplacesAWholeSection) {
  Scene s = make_demo_scene();
  apply_override(s, R"(dof={"enabled": false})");
  EXPECT_FALSE(s.dof.enabled);
  EXPECT_EQ(s.dof.rate, 0.0);
}

TEST(SceneOverride, RejectsNegativeRateNamingTheKeyAndCommandLine) {
  const InputError e = override_error(make_demo_scene(), "dof.R=-1");
  EXPECT_EQ(e.source(), "command line");
  EXPECT_EQ(e.location(), "dof.R");
  EXPECT_EQ(e.message(), "must be >= 0, got -1");
}

TEST(SceneOverride, RejectsAnUnknownKey) {
  const InputError e = override_error(Scene{}, "dof.iris=0.5");
  EXPECT_EQ(e.location(), "dof.iris");
  EXPECT_EQ(e.message(),
            "unknown key (expected one of enabled, mode, focus, R, f_number, focal_length, world_unit_mm, grid, "
            "tilt_x, tilt_y, focal_plane, axial_ca, lateral_ca, aperture)");
}

TEST(SceneOverride, RejectsAQuotedInteger) {
  const InputError e = override_error(Scene{}, R"(render.width="512")");
  EXPECT_EQ(e.location(), "render.width");
  EXPECT_EQ(e.message(), "expected an integer, got \"512\"");
}

TEST(SceneOverride, RejectsMalformedAssignments) {
  for (const char* bad : {"dof.R", "=1", "dof..R=1", "dof.=1", "camera.eye[x]=1", "camera.eye[]=1"}) {
    const InputError e = override_error(Scene{}, bad);
    EXPECT_EQ(e.source(), "command line") << bad;
  }
}

TEST(SceneOverride, RejectsPathsThroughNonObjectsAndBadIndices) {
  EXPECT_EQ(override_error(Scene{}, "render.width.x=1").location(), "render.width");
  const InputError e = override_error(Scene{}, "camera.eye[3]=1");
  EXPECT_EQ(e.location(), "camera.eye");
  EXPECT_NE(e.message().find("index 3 out of range (3 elements)"), std::string::npos) << e.what();
}

TEST(SceneOverride, LeavesTheSceneUnchangedOnError) {
  Scene s = make_demo_scene();
  EXPECT_THROW(apply_override(s, "dof.grid=99"), InputError);
  EXPECT_EQ(scene_to_json(s), scene_to_json(make_demo_scene()));
}

TEST(SetSceneKey, SetsAJsonValueAndNamesItsSourceInErrors) {
  Scene s = make_demo_scene();
  set_scene_key(s, "camera.view", "left", "python");
  EXPECT_EQ(s.camera_fit, NamedView::left);
  set_scene_key(s, "dof.R", 0.25, "python");
  EXPECT_EQ(s.dof.rate, 0.25);
  try {
    set_scene_key(s, "dof.R", -1, "python");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "python:dof.R: must be >= 0, got -1");
  }
  try {
    set_scene_key(s, "dof..R", 1, "python");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "python");
  }
  EXPECT_EQ(s.dof.rate, 0.25) << "a failed change leaves the scene as it was";
}

} // namespace
} // namespace focal

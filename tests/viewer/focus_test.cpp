// Click to focus in the viewer: the clicked pixel's pick_focus point
// becomes the focus, and the focus keeps its world point when the camera moves (paper §4).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <focal/frame/metrics.h>
#include <focal/frame/pick_focus.h>
#include <focal/io/image_io.h>
#include <focal/io/scene_file.h>
#include <focal/volume/procedural.h>

#include "support/test_data.h"
#include "viewer_runner.h"

namespace focal {

namespace fs = std::filesystem;
using test::run_viewer_script;
using test::shell_quote;

namespace {
const std::string k_demo = "--demo --size 96 --window 480x320";
} // namespace

TEST(ViewerFocus, ClickMovesTheFocusToPickFocusOfThatPixel) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_focus");
  // pixel 66,57 is on the sphere near the camera (z ≈ 342; the demo starts focused on the
  // torus at z ≈ 391), 62,40 on the plate behind (z ≈ 440)
  const auto script = test::write_script(dir, "save-scene " + (dir / "before.json").string() + "\n" +
                                                  "click 66 57\n"
                                                  "wait-idle\n"
                                                  "save-scene " +
                                                  (dir / "after.json").string() + "\n");
  const auto run = run_viewer_script(k_demo, script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Scene before = load_scene_file((dir / "before.json").string());
  const Scene after = load_scene_file((dir / "after.json").string());
  const Volume volume = make_demo_volume();
  const auto expected = pick_focus(before, volume, 66, 57);
  ASSERT_TRUE(expected.has_value());
  ASSERT_TRUE(after.dof.focus.has_value());
  EXPECT_LT(glm::length(*after.dof.focus - *expected), 1e-9);
  // and it really moved: the demo starts focused on the torus
  EXPECT_GT(glm::length(*after.dof.focus - *before.dof.focus), 5.0);
}

TEST(ViewerFocus, ExpectFocusDepthChecksTheViewDepth) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_focus");
  const Scene probe = [&] {
    const auto s = test::write_script(dir, "save-scene " + (dir / "s.json").string() + "\n", "probe.txt");
    EXPECT_EQ(run_viewer_script(k_demo, s).exit_code, 0);
    return load_scene_file((dir / "s.json").string());
  }();
  const Volume volume = make_demo_volume();
  const auto hit = pick_focus(probe, volume, 62, 40);
  ASSERT_TRUE(hit.has_value());
  const double z = View::make(probe.camera, probe.render.width, probe.render.height).depth(*hit);
  const auto ok = test::write_script(dir, "click 62 40\nexpect-focus-depth " + std::to_string(z) + " 0.01\n");
  const auto run = run_viewer_script(k_demo, ok);
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const auto bad = test::write_script(dir, "click 62 40\nexpect-focus-depth " + std::to_string(z + 20) + " 0.01\n");
  const auto failed = run_viewer_script(k_demo, bad);
  EXPECT_EQ(failed.exit_code, 2);
  EXPECT_NE(failed.output.find("steps.txt:2"), std::string::npos) << failed.output;
}

TEST(ViewerFocus, FocusKeepsItsWorldPointWhenTheCameraOrbits) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_focus");
  const auto script = test::write_script(dir, "click 66 57\nwait-idle\nsave-scene " + (dir / "a.json").string() +
                                                  "\norbit 40 15\npan 5 -3\nzoom 1.3\nwait-idle\nsave-scene " +
                                                  (dir / "b.json").string() + "\n");
  const auto run = run_viewer_script(k_demo, script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Scene a = load_scene_file((dir / "a.json").string()), b = load_scene_file((dir / "b.json").string());
  EXPECT_EQ(*a.dof.focus, *b.dof.focus);
  EXPECT_GT(glm::length(a.camera.eye - b.camera.eye), 1.0) << "the camera moved";
}

TEST(ViewerFocus, FocusChangeChangesTheImage) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_focus");
  const auto script = test::write_script(dir, "screenshot " + (dir / "torus.png").string() +
                                                  "\nclick 66 57\nscreenshot " + (dir / "sphere.png").string() + "\n");
  const auto run = run_viewer_script(k_demo, script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Image a = read_image((dir / "torus.png").string()), b = read_image((dir / "sphere.png").string());
  ASSERT_EQ(a.width, 96);
  ASSERT_EQ(a.height, 96);
  EXPECT_LT(psnr_db(a, b), 40.0) << "refocusing must visibly change the blur";
}

} // namespace focal

namespace focal {

// docs/viewer.md "Panels" (Lens): three clicks after pick-plane make the plane of focus through their
// pick_focus points; a click with a tilted plane moves the plane through the clicked point.
TEST(ViewerFocus, ThreeClicksTiltThePlaneOntoTheirPoints) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_plane");
  const auto script = test::write_script(dir, "save-scene " + (dir / "before.json").string() +
                                                  "\npick-plane\nclick 40 66\nclick 62 40\nclick 50 30\nwait-idle\n"
                                                  "save-scene " +
                                                  (dir / "after.json").string() + "\n");
  const auto run = test::run_viewer_script("--demo --size 96 --window 480x320", script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Scene before = load_scene_file((dir / "before.json").string());
  const Scene after = load_scene_file((dir / "after.json").string());
  const Volume volume = make_demo_volume();
  ASSERT_TRUE(after.dof.focal_plane.has_value());
  const std::array<std::pair<int, int>, 3> pixels{{{40, 66}, {62, 40}, {50, 30}}};
  for (int i = 0; i < 3; ++i) {
    const auto hit = pick_focus(before, volume, pixels[i].first, pixels[i].second);
    ASSERT_TRUE(hit.has_value());
    EXPECT_LT(glm::length((*after.dof.focal_plane)[i] - *hit), 1e-9) << i;
  }
}

TEST(ViewerFocus, ClickWithATiltedPlaneKeepsTheTilt) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_tilt");
  const auto script = test::write_script(dir, "set dof.tilt_x 20\nclick 66 57\nwait-idle\nsave-scene " +
                                                  (dir / "after.json").string() + "\n");
  const auto run = test::run_viewer_script("--demo --size 96 --window 480x320", script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Scene after = load_scene_file((dir / "after.json").string());
  EXPECT_EQ(after.dof.tilt_x, 20.0);
  ASSERT_TRUE(after.dof.focus.has_value());
  Scene probe = after;
  const auto hit = pick_focus(probe, make_demo_volume(), 66, 57);
  ASSERT_TRUE(hit.has_value());
  EXPECT_LT(glm::length(*after.dof.focus - *hit), 1e-6) << "the plane passes through the clicked point";
}

} // namespace focal

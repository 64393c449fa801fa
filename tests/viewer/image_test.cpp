// What the viewer shows: the camera changes the image, the scene it saves
// renders the same image in `focal render`, GL on the window's context matches the CPU, and
// screenshot-window captures the whole window.
#include <limits>

#include <gtest/gtest.h>

#include <focal/frame/metrics.h>
#include <focal/io/image_io.h>

#include "support/test_data.h"
#include "viewer_runner.h"

namespace focal {

using test::focal_cli;
using test::run_viewer_script;
using test::shell_quote;

namespace {
const std::string k_demo = "--demo --size 96 --window 480x320";
std::string path(const std::filesystem::path& p) { return p.string(); }
} // namespace

TEST(ViewerImage, OrbitChangesTheImageAndOrbitingBackRestoresIt) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_image");
  const auto script =
      test::write_script(dir, "screenshot " + path(dir / "a.png") + "\norbit 35 0\nscreenshot " + path(dir / "b.png") +
                                  "\norbit -35 0\nscreenshot " + path(dir / "c.png") + "\n");
  const auto run = run_viewer_script(k_demo, script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Image a = read_image(path(dir / "a.png"));
  EXPECT_LT(psnr_db(a, read_image(path(dir / "b.png"))), 30.0);
  EXPECT_GE(psnr_db(a, read_image(path(dir / "c.png"))), 50.0);
}

TEST(ViewerImage, SavedSceneRendersTheSameImageInFocalRender) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_image");
  const auto script =
      test::write_script(dir, "orbit 25 -10\nclick 50 50\nset dof.R 0.06\nset shading.specular 0.5\n"
                              "screenshot " +
                                  path(dir / "viewer.png") + "\nsave-scene " + path(dir / "scene.json") + "\n");
  const auto run = run_viewer_script(k_demo, script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto render = focal_cli("render " + shell_quote(dir / "scene.json") + " -q -o " + shell_quote(dir / "cli.png"));
  ASSERT_EQ(render.exit_code, 0) << render.output;
  const Image viewer = read_image(path(dir / "viewer.png")), cli = read_image(path(dir / "cli.png"));
  ASSERT_EQ(viewer.width, cli.width);
  ASSERT_EQ(viewer.height, cli.height);
  EXPECT_GE(psnr_db(viewer, cli), 40.0);
}

TEST(ViewerImage, ReducedImageScaleRendersSmallerImages) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_image");
  const auto script = test::write_script(dir, "screenshot " + path(dir / "half.png") + "\n");
  const auto run = run_viewer_script(k_demo + " --image-scale 0.5", script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(read_image(path(dir / "half.png")).width, 48);
}

TEST(ViewerImage, GlBackendOnTheWindowContextMatchesTheCpu) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_image");
  const auto script = test::write_script(dir, "renderer gl\nscreenshot " + path(dir / "gl.png") +
                                                  "\nrenderer cpu\nscreenshot " + path(dir / "cpu.png") + "\n");
  const auto run = run_viewer_script(k_demo, script);
  if (run.exit_code != 0 && run.output.find("viewer:renderer") != std::string::npos)
    GTEST_SKIP() << "no GL 3.3 core on this X server: " << run.output;
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_GE(psnr_db(read_image(path(dir / "gl.png")), read_image(path(dir / "cpu.png"))), 40.0); // docs/design.md §7
}

TEST(ViewerImage, ScreenshotWindowCapturesTheWholeWindow) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_image");
  const auto script = test::write_script(dir, "screenshot-window " + path(dir / "window.png") + "\n");
  const auto run = run_viewer_script(k_demo, script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Image window = read_image(path(dir / "window.png"));
  EXPECT_EQ(window.width, 480);
  EXPECT_EQ(window.height, 320);
}

} // namespace focal

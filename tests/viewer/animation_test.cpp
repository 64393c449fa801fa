// The viewer's Animation panel through script steps: keyframes of the current state, scrubbing
// on the orbit between them, and export through `focal animate`.
#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/geometric.hpp>

#include <focal/io/image_io.h>
#include <focal/io/scene_file.h>

#include "support/test_data.h"
#include "viewer_runner.h"

namespace focal {

using test::run_viewer_script;

namespace {
const std::string k_demo = "--demo --size 48 --window 400x300";
} // namespace

TEST(ViewerAnimation, KeyframesSaveAsAnAnimationAndScrubbingStaysOnTheOrbit) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_animation");
  const auto script = test::write_script(dir, "wait-idle\n"
                                              "add-keyframe 0\n"
                                              "orbit 60 0\n"
                                              "set dof.R 0.08\n"
                                              "add-keyframe 2\n"
                                              "save-animation " +
                                                  (dir / "anim.json").string() +
                                                  "\n"
                                                  "save-scene " +
                                                  (dir / "end.json").string() +
                                                  "\n"
                                                  "scrub 1\n"
                                                  "wait-idle\n"
                                                  "save-scene " +
                                                  (dir / "mid.json").string() + "\n");
  const auto run = run_viewer_script(k_demo, script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream in(dir / "anim.json");
  const nlohmann::json anim = nlohmann::json::parse(in);
  EXPECT_EQ(anim.at("duration").get<double>(), 2.0);
  ASSERT_EQ(anim.at("tracks").at(0).at("key"), "camera.eye");
  EXPECT_EQ(anim.at("tracks").at(0).at("keys").size(), 2u);
  const Scene end = load_scene_file((dir / "end.json").string());
  const Scene mid = load_scene_file((dir / "mid.json").string());
  const double r = glm::length(end.camera.eye - end.camera.target);
  EXPECT_NEAR(glm::length(mid.camera.eye - mid.camera.target), r, 1e-6 * r) << "the orbit keeps the distance";
  EXPECT_GT(glm::length(mid.camera.eye - end.camera.eye), 1.0) << "half way, not at the end";
  EXPECT_NEAR(mid.dof.rate, 0.5 * (0.04 + 0.08), 1e-9) << "R eased half way (smooth: 1/2 at the middle)";
}

TEST(ViewerAnimation, ExportRunsFocalAnimateInTheBackground) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_animation");
  const auto script = test::write_script(dir, "wait-idle\n"
                                              "set dof.R 0.02\n"
                                              "add-keyframe 0\n"
                                              "orbit 30 10\n"
                                              "add-keyframe 0.5\n"
                                              "export-animation " +
                                                  (dir / "anim.json").string() + " " + (dir / "f/%02d.png").string() +
                                                  "\n"
                                                  "wait-export\n");
  const auto run = run_viewer_script(k_demo, script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // 0.5 s at 24 fps: 13 frames of the viewer's 48×48 image
  for (int f = 0; f < 13; ++f) EXPECT_TRUE(std::filesystem::exists(dir / fmt::format("f/{:02d}.png", f))) << f;
  EXPECT_FALSE(std::filesystem::exists(dir / "f/13.png"));
  EXPECT_EQ(read_image((dir / "f/12.png").string()).width, 48);
}

} // namespace focal

// `focal render` end to end: outputs, overrides, errors and exit codes.
#include <filesystem>
#include <limits>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <focal/frame/demo_scene.h>
#include <focal/frame/metrics.h>
#include <focal/io/image_io.h>
#include <focal/io/scene_file.h>

#include "support/cli_runner.h"
#include "support/test_data.h"

namespace focal {

namespace fs = std::filesystem;
using test::focal_cli;
using test::shell_quote;

TEST(RenderCli, DemoWritesAPngOfTheRequestedSize) {
  const auto out = test::temp_dir("render") / "demo.png";
  const auto run = focal_cli("render --demo --size 64x48 -o " + shell_quote(out));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("wrote"), std::string::npos);
  const Image image = read_image(out.string());
  EXPECT_EQ(image.width, 64);
  EXPECT_EQ(image.height, 48);
}

TEST(RenderCli, ExrOutputIsLinearFloat) {
  const auto dir = test::temp_dir("render");
  ASSERT_EQ(focal_cli("render --demo --size 32 -q -o " + shell_quote(dir / "a.exr")).exit_code, 0);
  ASSERT_EQ(focal_cli("render --demo --size 32 -q -o " + shell_quote(dir / "a.png")).exit_code, 0);
  // the same render through both files agrees to 8-bit quantisation
  EXPECT_GE(psnr_db(read_image((dir / "a.exr").string()), read_image((dir / "a.png").string())), 50.0);
}

TEST(RenderCli, ZeroRateFromTheCommandLineEqualsNoDof) {
  const auto dir = test::temp_dir("render");
  ASSERT_EQ(focal_cli("render --demo --size 48 -q --no-dof -o " + shell_quote(dir / "a.png")).exit_code, 0);
  ASSERT_EQ(
      focal_cli("render --demo --size 48 -q --dof --dof-mode paper -R 0 -o " + shell_quote(dir / "b.png")).exit_code,
      0);
  ASSERT_EQ(focal_cli("render --demo --size 48 -q --dof -R 0.08 -o " + shell_quote(dir / "c.png")).exit_code, 0);
  const Image a = read_image((dir / "a.png").string()), b = read_image((dir / "b.png").string());
  EXPECT_GE(psnr_db(a, b), 60.0);
  EXPECT_LT(psnr_db(a, read_image((dir / "c.png").string())), 40.0) << "R = 0.08 must visibly blur";
}

TEST(RenderCli, SaveSceneRoundTripsToTheSameImage) {
  const auto dir = test::temp_dir("render");
  ASSERT_EQ(focal_cli("render --demo --size 40 -q -R 0.05 --save-scene " + shell_quote(dir / "s.json") + " -o " +
                      shell_quote(dir / "a.png"))
                .exit_code,
            0);
  ASSERT_EQ(focal_cli("render " + shell_quote(dir / "s.json") + " -q -o " + shell_quote(dir / "b.png")).exit_code, 0);
  EXPECT_EQ(psnr_db(read_image((dir / "a.png").string()), read_image((dir / "b.png").string())),
            std::numeric_limits<double>::infinity());
}

TEST(RenderCli, FocusPixelRefocuses) {
  // The demo seen from the front at 64 x 64: the centre pixel's ray meets the volume deep
  // inside it, pixel 44,32's near its front, and the demo's own focus lies in between. The
  // flag must move the focus to the picked point, and the picture with it.
  const auto dir = test::temp_dir("render");
  const auto render = [&](const std::string& name, const std::string& options) {
    const auto run = focal_cli("render --demo --size 64 -q " + options + " --save-scene " +
                               shell_quote(dir / (name + ".json")) + " -o " + shell_quote(dir / (name + ".png")));
    EXPECT_EQ(run.exit_code, 0) << options << ": " << run.output;
    const Scene scene = load_scene_file((dir / (name + ".json")).string());
    EXPECT_TRUE(scene.dof.enabled);
    return std::pair{scene.dof.focus.value_or(glm::dvec3(-1.0)), read_image((dir / (name + ".png")).string())};
  };
  const auto [own_focus, own] = render("own", "");
  const auto [centre_focus, centre] = render("centre", "--focus-pixel 32,32");
  const auto [near_focus, near] = render("near", "--focus-pixel 44,32");
  EXPECT_EQ(own_focus, *make_demo_scene().dof.focus);
  // the picked points: far from the demo's focus and from each other (the demo volume is 160 wide)
  EXPECT_GT(glm::distance(centre_focus, own_focus), 20.0);
  EXPECT_GT(glm::distance(near_focus, centre_focus), 20.0);
  EXPECT_GT(glm::distance(near_focus, own_focus), 20.0);
  // and the pictures: refocusing blurs what was sharp and sharpens what was blurred (about
  // 31-33 dB apart here; two renders of one scene are identical)
  EXPECT_LT(psnr_db(own, centre), 40.0) << "--focus-pixel 32,32 left the picture as it was";
  EXPECT_LT(psnr_db(centre, near), 40.0) << "--focus-pixel 44,32 gave the picture of 32,32";
}

TEST(RenderCli, UnknownImageExtensionIsAnError) {
  const auto out = test::temp_dir("render") / "focal_never.bmp";
  const auto run = focal_cli("render --demo --size 16 -o " + shell_quote(out));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("focal_never.bmp"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RenderCli, HelpListsTheDepthOfFieldOptions) {
  const auto run = focal_cli("render --help");
  EXPECT_EQ(run.exit_code, 0);
  for (const char* option : {"--dof-mode", "--focus-pixel", "--renderer", "--lens-samples", "--tonemap", "--grid"})
    EXPECT_NE(run.output.find(option), std::string::npos) << option;
}

TEST(RenderCli, ReferenceRendererRuns) {
  const auto out = test::temp_dir("render") / "ref.png";
  const auto run = focal_cli("render --demo --size 24 --renderer reference --lens-samples 4 -o " + shell_quote(out));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::exists(out));
}

TEST(RenderCli, ExampleScenesRender) {
  ASSERT_FALSE(test::sample_data_file("lidc2-chest-ct.nhdr").empty()) << "data/ is missing from the source tree";
  for (const char* scene : {"chest-ct.json", "mri-head.json"}) {
    const auto out = test::temp_dir("render") / "scene.png";
    const auto run = focal_cli("render " + shell_quote(fs::path(FOCAL_SOURCE_DIR) / "scenes" / scene) +
                               " --size 48 -q -o " + shell_quote(out));
    EXPECT_EQ(run.exit_code, 0) << scene << ": " << run.output;
  }
}

} // namespace focal

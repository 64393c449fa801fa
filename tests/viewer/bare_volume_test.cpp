// `focal view VOLUME`: a bare volume opens as `focal render VOLUME` renders it (calibrated
// depth of field focused on the image centre), and the header names the renderer and the
// time of the image shown.
#include <gtest/gtest.h>

#include <focal/io/scene_file.h>

#include "support/cli_runner.h"
#include "support/test_data.h"
#include "viewer_runner.h"

namespace focal {

using test::run_viewer_script;
using test::shell_quote;

TEST(ViewerBareVolume, OpensWithTheDofOfFocalRenderAndNamesItsRenderer) {
  FOCAL_REQUIRE_XVFB();
  FOCAL_REQUIRE_DATA(path, "colin27-mri-head.nii.gz");
  const auto dir = test::temp_dir("viewer_bare");
  const auto script = test::write_script(dir, "expect-header cpu  96x96  \n"
                                              "expect-header  ms render\n"
                                              "save-scene " +
                                                  (dir / "view.json").string() + "\n");
  const auto run = run_viewer_script(shell_quote(path) + " --size 96 --window 480x320", script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto cli = test::focal_cli("render " + shell_quote(path) + " --size 96 -q --save-scene " +
                                   shell_quote(dir / "render.json") + " -o " + shell_quote(dir / "render.png"));
  ASSERT_EQ(cli.exit_code, 0) << cli.output;
  const Scene view = load_scene_file((dir / "view.json").string());
  const Scene render = load_scene_file((dir / "render.json").string());
  EXPECT_TRUE(view.dof.enabled);
  EXPECT_EQ(view.dof.mode, DofMode::calibrated);
  EXPECT_GT(view.dof.rate, 0.0);
  EXPECT_EQ(view.dof.rate, render.dof.rate);
  EXPECT_EQ(view.dof.focus, render.dof.focus);
}

TEST(ViewerBareVolume, ExpectHeaderNamesWhatTheHeaderReads) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_bare");
  const auto script = test::write_script(dir, "expect-header gl  96x96\n");
  const auto run = run_viewer_script("--demo --size 96 --window 480x320", script);
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("the header reads \"cpu  96x96  "), std::string::npos) << run.output;
}

} // namespace focal

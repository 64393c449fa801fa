// Script mode's errors: a bad step fails with its line before any window
// opens, a failing step exits non-zero naming its line, and no display means a clear message.
#include <gtest/gtest.h>

#include "support/test_data.h"
#include "viewer_runner.h"

namespace focal {

using test::focal_cli;
using test::run_viewer_script;
using test::shell_quote;

TEST(ViewerScript, MalformedStepFailsWithItsLineWithoutADisplay) {
  const auto dir = test::temp_dir("viewer_script");
  const auto script = test::write_script(dir, "# comment\nwait-frames 2\norbit 10\n");
  const auto run = focal_cli("view --demo --script " + shell_quote(script));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("steps.txt:3"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("orbit"), std::string::npos) << run.output;
}

TEST(ViewerScript, UnknownStepListsTheKnownOnes) {
  const auto dir = test::temp_dir("viewer_script");
  const auto script = test::write_script(dir, "orbit 1 2\nrotate 5\n");
  const auto run = focal_cli("view --demo --script " + shell_quote(script));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("steps.txt:2: unknown step \"rotate\""), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("screenshot"), std::string::npos) << run.output;
}

TEST(ViewerScript, TheOlderBackendStepNamesTheRendererStep) {
  const auto dir = test::temp_dir("viewer_script");
  const auto script = test::write_script(dir, "backend gl\n");
  const auto run = focal_cli("view --demo --script " + shell_quote(script));
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("steps.txt:1: the step \"backend cpu|gl\" is now \"renderer cpu|gl|reference\""),
            std::string::npos)
      << run.output;
}

TEST(ViewerScript, BadSetValueFailsAtRunTimeWithItsLineAndKey) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_script");
  const auto script = test::write_script(dir, "set dof.R 0.01\nwait-frames 1\nset dof.R -1\n");
  const auto run = run_viewer_script("--demo --size 32 --window 400x300", script);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("steps.txt:3"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("dof.R"), std::string::npos) << run.output;
}

TEST(ViewerScript, ClickOnEmptySpaceFails) {
  FOCAL_REQUIRE_XVFB();
  const auto dir = test::temp_dir("viewer_script");
  const auto script = test::write_script(dir, "click 1 1\n");
  const auto run = run_viewer_script("--demo --size 48 --window 400x300", script);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.output.find("nothing to focus on"), std::string::npos) << run.output;
}

TEST(ViewerScript, WithoutADisplaySaysHowToRunHeadless) {
  const auto dir = test::temp_dir("viewer_script");
  const auto script = test::write_script(dir, "wait-frames 1\n");
  // DISPLAY and WAYLAND_DISPLAY removed: GLFW cannot connect
  const std::string command = "env -u DISPLAY -u WAYLAND_DISPLAY '" + std::string(FOCAL_BINARY) +
                              "' view --demo --script " + shell_quote(script);
  const auto run = test::run_shell(command);
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.output.find("xvfb-run"), std::string::npos) << run.output;
}

} // namespace focal

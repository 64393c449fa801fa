#pragma once
// Runs `focal view --script` under Xvfb + Mesa (llvmpipe) for the viewer tests.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/cli_runner.h"

namespace focal::test {

/// Whether xvfb-run is installed (Debian package xvfb).
inline bool have_xvfb() { return std::system("command -v xvfb-run >/dev/null 2>&1") == 0; }

/// Writes `steps` to dir/name and returns its path.
inline std::filesystem::path write_script(const std::filesystem::path& dir, const std::string& steps,
                                          const std::string& name = "steps.txt") {
  const auto path = dir / name;
  std::ofstream(path) << steps;
  return path;
}

/// Runs a shell command line, stdout and stderr together.
inline CliRun run_shell(const std::string& command) {
  CliRun run;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) run.output += buffer;
  const int status = ::pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

/// `focal view <args> --script <script>` on a private X server (24-bit, so GLX has an RGB
/// visual; xvfb-run's default screen is 8-bit). The server number starts from the pid so
/// tests run in parallel do not race for :99. The X authority file lies beside the script
/// (-f): without it xvfb-run makes and removes a folder of its own, and now and then fails
/// that removal with exit 5 after the viewer has finished.
inline CliRun run_viewer_script(const std::string& args, const std::filesystem::path& script) {
  const std::filesystem::path auth = script.parent_path() / (script.filename().string() + ".Xauthority");
  const std::string xvfb = "xvfb-run -a -n " + std::to_string(100 + ::getpid() % 800) + " -f " + shell_quote(auth) +
                           " -s '-screen 0 1280x1024x24 -nolisten tcp' ";
  return run_shell(xvfb + "'" + FOCAL_BINARY + "' view " + args + " --script " + shell_quote(script));
}

} // namespace focal::test

/// Skips the test when Xvfb is missing.
#define FOCAL_REQUIRE_XVFB()                                                                                           \
  if (!::focal::test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb): skipping"

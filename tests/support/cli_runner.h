#pragma once
// Runs the focal binary for end-to-end tests of the command line.
#include <filesystem>
#include <string>

namespace focal::test {

struct CliRun {
  int exit_code = -1;
  std::string output; ///< stdout and stderr together
};

/// Runs `focal <args>` through the shell; args are passed verbatim.
CliRun focal_cli(const std::string& args);

/// Single-quoted for the shell (test paths hold no quotes).
std::string shell_quote(const std::filesystem::path& p);

} // namespace focal::test

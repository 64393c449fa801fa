#pragma once
// Paths to the sample volumes shipped in data/ (data/README.md); a missing one fails the test.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace focal::test {

/// data/ of the source tree.
std::filesystem::path sample_data_dir();
/// Full path of a file in data/, or empty if absent.
std::filesystem::path sample_data_file(const std::string& name);
/// A fresh, empty temporary directory for one test: <temp>/focal_test_<pid>_XXXXXX/<name>_<suite>_<test>,
/// unique to this process (mkdtemp) and removed with it when the process exits
/// (FOCAL_KEEP_TEST_FILES=1 keeps it). A second call with the same name empties it.
std::filesystem::path temp_dir(const std::string& name);
/// The names of the files in `dir`, sorted; none when it does not exist.
std::vector<std::string> files_in(const std::filesystem::path& dir);

} // namespace focal::test

/// Fails the current test when a file of data/ is missing (it ships with the repository).
#define FOCAL_REQUIRE_DATA(path_var, name)                                                                             \
  const auto path_var = ::focal::test::sample_data_file(name);                                                         \
  /* path_var names a variable: it takes no parentheses */ /* NOLINTNEXTLINE(bugprone-macro-parentheses) */            \
  if (path_var.empty()) FAIL() << "data/" << (name) << " is missing from the source tree (data/README.md)"

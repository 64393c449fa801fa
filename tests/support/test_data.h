#pragma once
// Paths to the real volumes in ../shared/data; tests skip with a message when absent.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace focal::test {

/// ../shared/data, from the project root.
std::filesystem::path shared_data_dir();
/// Full path of a file in ../shared/data, or empty if absent.
std::filesystem::path shared_data_file(const std::string& name);
/// A fresh, empty temporary directory for one test: <temp>/focal_test_<pid>_XXXXXX/<name>_<suite>_<test>,
/// unique to this process (mkdtemp) and removed with it when the process exits
/// (FOCAL_KEEP_TEST_FILES=1 keeps it). A second call with the same name empties it.
std::filesystem::path temp_dir(const std::string& name);

} // namespace focal::test

/// Skips the current test when a file of ../shared/data is missing.
#define FOCAL_REQUIRE_SHARED_DATA(path_var, name)                                                                      \
  const auto path_var = ::focal::test::shared_data_file(name);                                                         \
  /* path_var names a variable: it takes no parentheses */ /* NOLINTNEXTLINE(bugprone-macro-parentheses) */            \
  if (path_var.empty()) GTEST_SKIP() << "../shared/data/" << (name) << " is absent: skipping the real-data test"

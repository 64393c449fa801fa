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
/// A fresh, empty temporary directory for one test.
std::filesystem::path temp_dir(const std::string& name);

} // namespace focal::test

/// Skips the current test when a file of ../shared/data is missing.
#define FOCAL_REQUIRE_SHARED_DATA(path_var, name)                                                                      \
  const auto path_var = ::focal::test::shared_data_file(name);                                                         \
  if (path_var.empty()) GTEST_SKIP() << "../shared/data/" << (name) << " is absent: skipping the real-data test"

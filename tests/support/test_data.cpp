#include "support/test_data.h"

#include <unistd.h>

namespace focal::test {

std::filesystem::path shared_data_dir() { return std::filesystem::path(FOCAL_SHARED_DATA_DIR); }

std::filesystem::path shared_data_file(const std::string& name) {
  const auto p = shared_data_dir() / name;
  std::error_code ec;
  return std::filesystem::exists(p, ec) ? p : std::filesystem::path{};
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string tag = name;
  if (info) tag += std::string("_") + info->test_suite_name() + "_" + info->name();
  const auto dir = std::filesystem::temp_directory_path() / ("focal_test_" + std::to_string(::getpid())) / tag;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

} // namespace focal::test

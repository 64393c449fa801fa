#include "support/test_data.h"

#include <algorithm>

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace focal::test {

namespace {

// The process's own folder under the system temp folder, made by mkdtemp (so unique even
// next to a stale one of a recycled pid, and never shared between processes: `ctest -j` runs
// every test in a process of its own) and removed with everything in it when the process
// exits, unless FOCAL_KEEP_TEST_FILES is set (to look at what a failed test wrote).
class ProcessTempRoot {
public:
  ProcessTempRoot() {
    std::string pattern =
        (std::filesystem::temp_directory_path() / ("focal_test_" + std::to_string(::getpid()) + "_XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::runtime_error("mkdtemp(" + pattern + "): " + std::strerror(errno));
    }
    m_path = pattern;
  }
  ProcessTempRoot(const ProcessTempRoot&) = delete;
  ProcessTempRoot& operator=(const ProcessTempRoot&) = delete;
  ~ProcessTempRoot() {
    if (std::getenv("FOCAL_KEEP_TEST_FILES") != nullptr) return;
    std::error_code ec;
    std::filesystem::remove_all(m_path, ec);
  }
  const std::filesystem::path& path() const { return m_path; }

private:
  std::filesystem::path m_path;
};

const std::filesystem::path& process_temp_root() {
  static const ProcessTempRoot root;
  return root.path();
}

} // namespace

std::filesystem::path sample_data_dir() { return std::filesystem::path(FOCAL_DATA_DIR); }

std::filesystem::path sample_data_file(const std::string& name) {
  const auto p = sample_data_dir() / name;
  std::error_code ec;
  return std::filesystem::exists(p, ec) ? p : std::filesystem::path{};
}

std::vector<std::string> files_in(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  if (std::filesystem::exists(dir, ec))
    for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::filesystem::path temp_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string tag = name;
  if (info) tag += std::string("_") + info->test_suite_name() + "_" + info->name();
  auto dir = process_temp_root() / tag;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

} // namespace focal::test

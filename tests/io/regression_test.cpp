// Replays every committed reproducer of docs/robustness.md "Findings" (the files in
// tests/io/regressions/, written by its make.py and listed in its README.md) through the
// public reader entry the fuzz targets use, and checks that each is refused with the
// expected error: the exact type (InputError, or ResourceLimitError where a limit is the
// answer) and a part of its message. A crash, an abort, another exception or a success is a
// failure, and so is any single allocation over 256 MiB during the read (the fuzzers'
// -malloc_limit_mb): this executable's operator new refuses and records it while a case runs.
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <ostream>
#include <set>
#include <string>
#include <typeinfo>

#include <gtest/gtest.h>

#include <focal/core/error.h>
#include <focal/io/scene_file.h>
#include <focal/io/volume_reader.h>

namespace {

constexpr std::size_t k_allocation_limit = std::size_t{256} << 20;
std::atomic<bool> g_watch_allocations{false};
std::atomic<std::size_t> g_largest_allocation{0};

void* allocate(std::size_t bytes) {
  if (g_watch_allocations.load(std::memory_order_relaxed)) {
    std::size_t largest = g_largest_allocation.load(std::memory_order_relaxed);
    while (bytes > largest && !g_largest_allocation.compare_exchange_weak(largest, bytes)) {
    }
    if (bytes > k_allocation_limit) throw std::bad_alloc();
  }
  for (;;) {
    if (void* p = std::malloc(bytes == 0 ? 1 : bytes)) return p;
    const std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

} // namespace

// The replaceable global allocation functions (malloc/free underneath, so sanitizers still
// see every block); the aligned forms keep their defaults.
void* operator new(std::size_t bytes) { return allocate(bytes); }
void* operator new[](std::size_t bytes) { return allocate(bytes); }
void* operator new(std::size_t bytes, const std::nothrow_t&) noexcept {
  try {
    return allocate(bytes);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t bytes, const std::nothrow_t&) noexcept {
  try {
    return allocate(bytes);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace focal {
namespace {

const std::filesystem::path k_regressions = std::filesystem::path(FOCAL_SOURCE_DIR) / "tests/io/regressions";

enum class Entry {
  info_and_volume, ///< read_volume_info, then read_volume: both must refuse (as fuzz_* do)
  volume,          ///< read_volume only: a field focal passes on and ITK refuses
  scene,           ///< load_scene_file
};
enum class Kind { input, resource_limit };

struct Case {
  const char* file;    ///< in tests/io/regressions/
  const char* finding; ///< docs/robustness.md "Findings" number
  Entry entry;
  Kind kind;
  const char* message;          ///< in what() ("path:location: message"), {path} standing for the file's path
  const char* detail = nullptr; ///< also in what(): for ITK's refusals, a part of Teem's text
};

void PrintTo(const Case& c, std::ostream* out) { *out << c.file; }

// One row per file; README.md lists the same files with what each exercises. The messages
// are the readers' complete messages where focal refuses the input itself.
const Case k_cases[] = {
    {"scene_number_beyond_double.json", "1", Entry::scene, Kind::input,
     "{path}: invalid JSON: number overflow parsing '1e400'"},
    {"dicom_element_longer_than_file.dcm", "2", Entry::info_and_volume, Kind::input,
     "{path}:(0008,0060): data element claims 65520 bytes but {path} has only 2 left"},
    {"dicom_long_vr_element_longer_than_file.dcm", "2", Entry::info_and_volume, Kind::input,
     "{path}:(7FE0,0010): data element claims 776863744 bytes but {path} has only 16 left"},
    {"dicom_invalid_vr.dcm", "2", Entry::info_and_volume, Kind::input,
     "{path}:(0008,0060): invalid value representation in {path}"},
    {"dicom_elements_out_of_order.dcm", "3", Entry::info_and_volume, Kind::input,
     "{path}:(0008,0060): data elements out of order in {path}"},
    {"dicom_meta_group_only.dcm", "4", Entry::info_and_volume, Kind::input,
     "{path}: {path} holds no data set after its file meta information"},
    {"nifti_gz_data_36_bytes_short.nii.gz", "7", Entry::info_and_volume, Kind::input,
     "{path}:data: truncated compressed data: the header needs 416 bytes but the stream ends after 380"},
    {"nrrd_centerings_garbage.nrrd", "14", Entry::volume, Kind::input,
     "{path}: ITK could not read the file: ", "trouble parsing centerings info"},
    {"nrrd_kinds_garbage.nrrd", "15", Entry::volume, Kind::input,
     "{path}: ITK could not read the file: ", "trouble parsing kinds info"},
    {"nrrd_sizes_nan.nrrd", "R1", Entry::info_and_volume, Kind::input,
     "{path}:sizes: dimension 0 is nan (expected > 0)"},
    {"nrrd_sizes_1e300.nrrd", "R1", Entry::info_and_volume, Kind::input,
     "{path}:sizes: dimension 0 is 1e+300 (expected an integer < 2^31)"},
    {"nrrd_line_skip_beyond_2_40.nrrd", "R1", Entry::info_and_volume, Kind::input,
     "{path}:5: line skip: expected one integer in [0, 2^40]"},
    {"nrrd_byte_skip_beyond_2_40.nrrd", "R1", Entry::info_and_volume, Kind::input,
     "{path}:5: byte skip: expected one integer in [-1, 2^40]"},
    {"nrrd_byte_skip_beyond_2_63.nrrd", "R1", Entry::info_and_volume, Kind::input,
     "{path}:5: byte skip: expected one integer in [-1, 2^40]"},
    {"nifti_vox_offset_1e20.nii", "R2", Entry::info_and_volume, Kind::input,
     "{path}:vox_offset: 100000002004087734272.000000 (expected an offset >= 348)"},
    {"nifti_vox_offset_9.1e15.nii", "R2", Entry::info_and_volume, Kind::input,
     "{path}:vox_offset: 9099999539363840.000000 (expected an offset >= 348)"},
    {"metaimage_compressed_data_size_1e9.mha", "R3", Entry::info_and_volume, Kind::input,
     "{path}:CompressedDataSize: truncated data: the header needs 1000000000 bytes of voxels from byte 128 but "
     "metaimage_compressed_data_size_1e9.mha has 138 bytes"},
};

/// `text` with every {path} replaced by `path`.
std::string with_path(std::string text, const std::string& path) {
  for (std::size_t at = text.find("{path}"); at != std::string::npos; at = text.find("{path}", at + path.size()))
    text.replace(at, 6, path);
  return text;
}

/// Runs `read` with the allocation watch on; expects the error the case names.
template <class F> void expect_refusal(const Case& c, const std::string& path, const char* entry, F&& read) {
  SCOPED_TRACE(std::string(entry) + " on " + c.file + " (finding " + c.finding + ")");
  const std::string message = with_path(c.message, path);
  g_largest_allocation = 0;
  g_watch_allocations = true;
  try {
    read();
    g_watch_allocations = false;
    ADD_FAILURE() << "no error: expected one containing \"" << message << "\"";
  } catch (const InputError& e) {
    g_watch_allocations = false;
    const bool limit = dynamic_cast<const ResourceLimitError*>(&e) != nullptr;
    EXPECT_EQ(limit, c.kind == Kind::resource_limit)
        << (limit ? "ResourceLimitError" : "InputError") << " thrown: " << e.what();
    const std::string what = e.what();
    EXPECT_NE(what.find(message), std::string::npos) << "message: " << what << "\nexpected it to contain: " << message;
    if (c.detail) {
      EXPECT_NE(what.find(c.detail), std::string::npos)
          << "message: " << what << "\nexpected it to contain: " << c.detail;
    }
  } catch (const std::exception& e) {
    g_watch_allocations = false;
    ADD_FAILURE() << typeid(e).name() << " (not an InputError): " << e.what();
  } catch (...) {
    g_watch_allocations = false;
    ADD_FAILURE() << "an exception that is not a std::exception";
  }
  EXPECT_LE(g_largest_allocation.load(), k_allocation_limit) << "largest single allocation (bytes)";
}

class Regression : public ::testing::TestWithParam<Case> {};

TEST_P(Regression, Refuses) {
  const Case& c = GetParam();
  const std::string path = (k_regressions / c.file).string();
  ASSERT_TRUE(std::filesystem::is_regular_file(path)) << path << " is missing (tests/io/regressions/make.py)";
  ReadOptions options;
  options.max_memory = std::size_t{64} << 20; // as the fuzz targets (k_fuzz_max_memory)
  switch (c.entry) {
  case Entry::scene: expect_refusal(c, path, "load_scene_file", [&] { load_scene_file(path); }); break;
  case Entry::info_and_volume:
    expect_refusal(c, path, "read_volume_info", [&] { read_volume_info(path, options); });
    [[fallthrough]];
  case Entry::volume: expect_refusal(c, path, "read_volume", [&] { read_volume(path, options); }); break;
  }
}

// Named Files/Regression.Refuses/<index>; CTest shows the file instead of the index
// (io.Files/Regression.Refuses/dicom_invalid_vr.dcm), from PrintTo.
INSTANTIATE_TEST_SUITE_P(Files, Regression, ::testing::ValuesIn(k_cases));

// The allocation watch the cases rely on: a request over the limit is refused and recorded.
TEST(RegressionFiles, AllocationWatchRefusesAndRecordsLargeAllocations) {
  volatile std::size_t bytes = k_allocation_limit + 1;
  g_largest_allocation = 0;
  g_watch_allocations = true;
  bool refused = false;
  try {
    ::operator delete(::operator new(bytes));
  } catch (const std::bad_alloc&) {
    refused = true;
  }
  g_watch_allocations = false;
  EXPECT_TRUE(refused);
  EXPECT_EQ(g_largest_allocation.load(), k_allocation_limit + 1);
}

// Every file of tests/io/regressions/ (but README.md and make.py) has a row above, and
// README.md names every file.
TEST(RegressionFiles, EveryReproducerHasACaseAndAReadmeLine) {
  std::set<std::string> listed;
  for (const Case& c : k_cases) listed.insert(c.file);
  std::ifstream in(k_regressions / "README.md");
  const std::string readme{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(k_regressions)) {
    const std::string name = entry.path().filename().string();
    if (name == "README.md" || name == "make.py") continue;
    ++files;
    EXPECT_TRUE(listed.count(name)) << name << " has no case in k_cases";
    EXPECT_NE(readme.find("`" + name + "`"), std::string::npos) << name << " is not listed in README.md";
  }
  EXPECT_EQ(files, static_cast<int>(listed.size())) << "k_cases names a file that is not in " << k_regressions;
}

} // namespace
} // namespace focal

// The allocation rule of every volume reader (docs/volume-io.md "Limits"): checked size
// arithmetic, then the memory cap, then the bytes present, then one allocation; inflating
// stops at the size the header expects. Each limit is tried just under and just over.
#include <cstring>
#include <functional>
#include <limits>

#include <focal/io/memory_limits.h>
#include <focal/io/raw_stream.h>

#include "io/volume_files.h"
#include "support/test_data.h"

namespace focal {

namespace {

constexpr glm::ivec3 k_dims{4, 3, 2};
constexpr std::size_t k_voxels = 24;
/// What one uint8 read of k_dims holds at its peak: the voxels, kept as uint8 and read
/// straight into the volume's buffer (no second copy), plus the buffer's padding.
constexpr std::size_t k_needed = k_voxels * 1 + VoxelBuffer::k_padding;

std::vector<unsigned char> voxels() { return test::pattern_bytes(k_dims, VoxelType::uint8, Endian::little); }

std::string nrrd_file(const std::filesystem::path& dir) {
  const auto path = dir / "v.nrrd";
  const std::string header = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 4 3 2\nencoding: raw\n\n";
  test::write_file(path, test::concat(std::vector<unsigned char>(header.begin(), header.end()), voxels()));
  return path.string();
}

/// A NIfTI-1 (348-byte header) or NIfTI-2 (540) single file of uint8 k_dims.
std::string nifti_file(const std::filesystem::path& dir, int version) {
  const std::size_t header_size = version == 1 ? 348 : 540, offset = header_size + 4;
  std::vector<unsigned char> h(offset, 0);
  const auto put = [&](std::size_t at, auto value) { std::memcpy(h.data() + at, &value, sizeof value); };
  put(0, static_cast<std::int32_t>(header_size));
  if (version == 1) {
    const std::int16_t dim[8] = {3, 4, 3, 2, 1, 1, 1, 1};
    for (int n = 0; n < 8; ++n) put(40 + 2 * n, dim[n]);
    put(70, std::int16_t{2}); // DT_UINT8
    put(72, std::int16_t{8});
    for (int n = 0; n < 8; ++n) put(76 + 4 * n, 1.0f);
    put(108, static_cast<float>(offset));
    std::memcpy(h.data() + 344, "n+1", 4);
  } else {
    std::memcpy(h.data() + 4, "n+2\0\r\n\x1a\n", 8);
    put(12, std::int16_t{2});
    put(14, std::int16_t{8});
    const std::int64_t dim[8] = {3, 4, 3, 2, 1, 1, 1, 1};
    for (int n = 0; n < 8; ++n) put(16 + 8 * n, dim[n]);
    for (int n = 0; n < 8; ++n) put(104 + 8 * n, 1.0);
    put(168, static_cast<std::int64_t>(offset));
  }
  const auto path = dir / (version == 1 ? "v1.nii" : "v2.nii");
  test::write_file(path, test::concat(h, voxels()));
  return path.string();
}

std::string metaimage_file(const std::filesystem::path& dir) {
  const std::string header = "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementType = MET_UCHAR\n"
                             "ElementDataFile = LOCAL\n";
  const auto path = dir / "v.mha";
  test::write_file(path, test::concat(std::vector<unsigned char>(header.begin(), header.end()), voxels()));
  return path.string();
}

std::string raw_file(const std::filesystem::path& dir) {
  const auto path = dir / "v_4x3x2_uint8.raw";
  test::write_file(path, voxels());
  return path.string();
}

struct FormatCase {
  const char* name;
  std::function<std::string(const std::filesystem::path&)> write;
};

class MemoryCap : public ::testing::TestWithParam<FormatCase> {};

} // namespace

TEST_P(MemoryCap, ReadsAtTheCapAndRefusesOneByteBelow) {
  const std::string path = GetParam().write(test::temp_dir(std::string("limits_") + GetParam().name));
  ReadOptions options;
  options.max_memory = k_needed;
  const Volume v = read_volume(path, options);
  test::expect_pattern(v, VoxelType::uint8);
  EXPECT_EQ(v.voxels.type(), VoxelType::uint8) << "held as stored, 1 byte per voxel";
  options.max_memory = k_needed - 1;
  test::expect_error<ResourceLimitError>([&] { read_volume(path, options); }, "--max-memory");
}

INSTANTIATE_TEST_SUITE_P(Readers, MemoryCap,
                         ::testing::Values(FormatCase{"nrrd", nrrd_file},
                                           FormatCase{"nifti1", [](auto& d) { return nifti_file(d, 1); }},
                                           FormatCase{"nifti2", [](auto& d) { return nifti_file(d, 2); }},
                                           FormatCase{"metaimage", metaimage_file}, FormatCase{"raw", raw_file}),
                         [](const auto& test_info) { return std::string(test_info.param.name); });

TEST(SizeArithmetic, VoxelCountJustFitsAndJustOverflows) {
  // 2^21 · 2^21 · 2^21 = 2^63 fits in 64 bits; one more along x overflows 2^64 for 8-byte voxels.
  const std::size_t n = detail::checked_voxel_count(glm::ivec3(1 << 21), "f", "sizes");
  EXPECT_EQ(n, std::size_t{1} << 63);
  EXPECT_EQ(detail::checked_mul(n, 1, "f", "sizes", "byte count"), n);
  test::expect_error([&] { detail::checked_mul(n, 2, "f", "sizes", "byte count"); }, "overflows");
  test::expect_error([&] { detail::checked_add(std::numeric_limits<std::size_t>::max(), 1, "f", "x", "bytes"); },
                     "overflows");
}

TEST(SizeArithmetic, HugeHeaderOverATinyFileIsTruncatedBeforeAnyAllocation) {
  // 2^40 voxels claimed by the name of a 24-byte file: refused from the sizes alone.
  const auto path = test::temp_dir("limits_huge_raw") / "huge_65536x65536x256_uint8.raw";
  test::write_file(path, voxels());
  test::expect_error([&] { read_volume(path.string()); }, "truncated data");
}

TEST(Inflate, StopsAtTheExpectedSize) {
  const auto dir = test::temp_dir("limits_inflate");
  std::vector<unsigned char> bytes(4096);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<unsigned char>(i % 251);
  const auto path = dir / "data.gz";
  test::write_file(path, test::gzip(bytes));
  // The stream holds 4096 bytes; asking for 100 fills exactly 100 (ASan checks the buffer).
  std::vector<std::byte> out(100);
  detail::inflate_checked(path, 0, out.size(), out.data(), "data.gz", "data");
  EXPECT_EQ(std::memcmp(out.data(), bytes.data(), out.size()), 0);
  // Asking for one byte more than the stream holds is "truncated".
  test::expect_error([&] { detail::inflate_checked(path, 0, bytes.size() + 1, nullptr, "data.gz", "data"); },
                     "truncated compressed data");
}

TEST(Inflate, ClaimsBeyondTheDeflateRatioAreRefusedBeforeInflating) {
  const auto dir = test::temp_dir("limits_ratio");
  const auto path = dir / "data.gz";
  test::write_file(path, test::gzip(std::vector<unsigned char>(64, 7)));
  const std::uintmax_t compressed = std::filesystem::file_size(path);
  // Just under the bound: inflating starts and finds the stream too short.
  const std::uintmax_t at_bound = (compressed + 1024) * detail::max_deflate_ratio;
  test::expect_error([&] { detail::inflate_checked(path, 0, at_bound, nullptr, "data.gz", "data"); },
                     "truncated compressed data");
  // Just over: refused from the sizes alone.
  test::expect_error(
      [&] { detail::inflate_checked(path, 0, at_bound + detail::max_deflate_ratio, nullptr, "data.gz", "data"); },
      "deflate expands at most");
}

TEST(Inflate, GzipNrrdClaimingMoreThanTheRatioAllowsIsRefused) {
  const auto dir = test::temp_dir("limits_nrrd_gz");
  const std::string header = "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 1024 1024 1024\nencoding: gzip\n\n";
  const auto path = dir / "bomb.nrrd";
  test::write_file(path, test::concat(std::vector<unsigned char>(header.begin(), header.end()),
                                      test::gzip(std::vector<unsigned char>(4096, 0))));
  test::expect_error([&] { read_volume(path.string()); }, "deflate expands at most");
}

} // namespace focal

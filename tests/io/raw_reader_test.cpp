// The raw reader: layouts from options and from `name_WxHxD_type.raw`, every voxel type
// and byte order, and the size checks that run before anything is allocated.
#include <focal/io/raw_reader.h>

#include "io/volume_files.h"
#include "support/test_data.h"

namespace focal {
namespace {

ReadOptions raw_options(glm::ivec3 dims, VoxelType type, Endian endian = Endian::little) {
  ReadOptions options;
  options.raw = RawLayout{dims, type, glm::dvec3{1.0}, endian, 0};
  return options;
}

TEST(RawReader, ParsesLayoutFromFileName) {
  const auto layout = parse_raw_file_name("/data/head_256x256x128_uint16.raw");
  ASSERT_TRUE(layout);
  EXPECT_EQ(*layout->dims, glm::ivec3(256, 256, 128));
  EXPECT_EQ(*layout->type, VoxelType::uint16);
  EXPECT_FALSE(parse_raw_file_name("head.raw"));
  EXPECT_FALSE(parse_raw_file_name("head_2x2x2_complex.raw"));
}

TEST(RawReader, ReadsEveryVoxelTypeInBothByteOrders) {
  const auto dir = test::temp_dir("raw");
  const glm::ivec3 dims{5, 4, 3};
  for (const auto& [type, label] : EnumLabels<VoxelType>::table)
    for (Endian endian : {Endian::little, Endian::big}) {
      SCOPED_TRACE(std::string(label) + " " + std::string(to_string(endian)));
      const auto path = dir / ("v_" + std::string(label) + "_" + std::string(to_string(endian)) + ".bin");
      test::write_file(path, test::pattern_bytes(dims, type, endian));
      const Volume v = read_volume(path.string(), raw_options(dims, type, endian));
      EXPECT_EQ(v.format, "raw");
      EXPECT_EQ(v.stored_type, type);
      EXPECT_EQ(v.dims(), dims);
      test::expect_pattern(v, type);
    }
}

TEST(RawReader, ReadsLayoutFromFileNameWithoutOptions) {
  const auto path = test::temp_dir("raw") / "head_6x5x4_int16.raw";
  test::write_file(path, test::pattern_bytes({6, 5, 4}, VoxelType::int16, Endian::little));
  const Volume v = read_volume(path.string());
  EXPECT_EQ(v.dims(), glm::ivec3(6, 5, 4));
  test::expect_pattern(v, VoxelType::int16);
  EXPECT_EQ(v.range.min, -50);
}

TEST(RawReader, AppliesSpacingAndHeaderBytes) {
  const auto path = test::temp_dir("raw") / "skip.bin";
  test::write_file(path, test::concat(std::vector<unsigned char>(16, 0xAB),
                                      test::pattern_bytes({3, 3, 3}, VoxelType::uint8, Endian::little)));
  ReadOptions options = raw_options({3, 3, 3}, VoxelType::uint8);
  options.raw->spacing = {0.5, 0.75, 2.0};
  options.raw->header_bytes = 16;
  const Volume v = read_volume(path.string(), options);
  EXPECT_EQ(v.geometry.spacing, glm::dvec3(0.5, 0.75, 2.0));
  test::expect_pattern(v, VoxelType::uint8);
}

TEST(RawReader, RejectsTruncatedFile) {
  const auto path = test::temp_dir("raw") / "cut_8x8x8_uint16.raw";
  auto bytes = test::pattern_bytes({8, 8, 8}, VoxelType::uint16, Endian::little);
  bytes.resize(bytes.size() - 10);
  test::write_file(path, bytes);
  test::expect_error([&] { read_volume(path.string()); }, "truncated data");
}

TEST(RawReader, RejectsSizeThatIsNotWholeFrames) {
  const auto path = test::temp_dir("raw") / "odd_2x2x2_uint8.raw";
  test::write_file(path, std::vector<unsigned char>(11, 1));
  test::expect_error([&] { read_volume(path.string()); }, "not a whole number");
}

TEST(RawReader, RejectsMissingLayout) {
  const auto path = test::temp_dir("raw") / "head.raw";
  test::write_file(path, std::vector<unsigned char>(8, 1));
  test::expect_error([&] { read_volume(path.string()); }, "--dims WxHxD");
}

TEST(RawReader, RejectsZeroDimension) {
  const auto path = test::temp_dir("raw") / "zero.bin";
  test::write_file(path, std::vector<unsigned char>(8, 1));
  test::expect_error(
      [&] {
        read_volume(path.string(), raw_options({2, 0, 2}, VoxelType::uint8));
      },
      "dims: dimension 1 is 0 (expected > 0)");
}

TEST(RawReader, RejectsNegativeDimension) {
  const auto path = test::temp_dir("raw") / "neg.bin";
  test::write_file(path, std::vector<unsigned char>(8, 1));
  test::expect_error(
      [&] {
        read_volume(path.string(), raw_options({2, 2, -4}, VoxelType::uint8));
      },
      "dimension 2 is -4");
}

TEST(RawReader, RejectsNonPositiveSpacing) {
  const auto path = test::temp_dir("raw") / "sp.bin";
  test::write_file(path, std::vector<unsigned char>(8, 1));
  ReadOptions options = raw_options({2, 2, 2}, VoxelType::uint8);
  options.raw->spacing = {1.0, 0.0, 1.0};
  test::expect_error([&] { read_volume(path.string(), options); }, "spacing of axis 1 is 0");
  options.raw->spacing = {1.0, 1.0, std::nan("")};
  test::expect_error([&] { read_volume(path.string(), options); }, "spacing of axis 2 is nan");
}

TEST(RawReader, RejectsMissingFile) {
  test::expect_error([&] { read_volume((test::temp_dir("raw") / "absent_2x2x2_uint8.raw").string()); },
                     "file not found");
}

TEST(RawReader, RejectsOverMemoryLimitBeforeAllocating) {
  const auto path = test::temp_dir("raw") / "big_64x64x64_float32.raw";
  test::write_file(path, test::pattern_bytes({64, 64, 64}, VoxelType::float32, Endian::little));
  ReadOptions options;
  options.max_memory = 100000;
  test::expect_error<ResourceLimitError>([&] { read_volume(path.string(), options); }, "--max-memory");
  // The header alone needs no voxel memory.
  EXPECT_EQ(read_volume_info(path.string(), options).stored_bytes, 64u * 64 * 64 * 4);
}

TEST(RawReader, ComputesRangeIgnoringNaNAndInf) {
  const auto path = test::temp_dir("raw") / "nan_4x1x1_float32.raw";
  const float values[4] = {std::nanf(""), -2.0f, INFINITY, 7.5f};
  std::vector<unsigned char> bytes(sizeof values);
  std::memcpy(bytes.data(), values, sizeof values);
  test::write_file(path, bytes);
  const Volume v = read_volume(path.string());
  EXPECT_EQ(v.range.min, -2.0);
  EXPECT_EQ(v.range.max, 7.5);
}

} // namespace
} // namespace focal

namespace focal {
namespace {

TEST(RawReader, RejectsOverflowingByteCount) {
  const auto path = test::temp_dir("raw") / "huge.bin";
  test::write_file(path, std::vector<unsigned char>(8, 1));
  test::expect_error(
      [&] {
        read_volume(path.string(), raw_options({2000000000, 2000000000, 2000000000}, VoxelType::float64));
      },
      "overflows");
}

} // namespace
} // namespace focal

namespace focal {
namespace {

// read_volume reports its progress: chunk by chunk for raw data (the chunks the calling thread
// reads), increasing, ending at 1.
TEST(RawReader, ReportsProgressChunkByChunk) {
  const auto path = test::temp_dir("raw_progress") / "big.bin";
  const glm::ivec3 dims{256, 256, 520}; // 34 MB of uint8: nine 4 MiB chunks
  test::write_file(path, std::vector<unsigned char>(static_cast<std::size_t>(dims.x) * dims.y * dims.z, 7));
  ReadOptions options = raw_options(dims, VoxelType::uint8);
  std::vector<double> heard;
  options.progress = [&](double f) { heard.push_back(f); };
  const Volume v = read_volume(path.string(), options);
  EXPECT_EQ(v.at(255, 255, 519), 7.0f);
  ASSERT_GE(heard.size(), 3u) << "one report per chunk";
  for (std::size_t i = 1; i < heard.size(); ++i) EXPECT_GE(heard[i], heard[i - 1]);
  EXPECT_GT(heard.front(), 0.0);
  EXPECT_LT(heard.front(), 0.6);
  EXPECT_EQ(heard.back(), 1.0);
}

} // namespace
} // namespace focal

// The NRRD reader on the shared chest CT and on files written here: attached and
// detached data, raw and gzip, both byte orders, spacings and space directions, and
// one test per kind of bad header.
#include <focal/io/nrrd_reader.h>

#include <glm/geometric.hpp>

#include "io/volume_files.h"
#include "support/test_data.h"

namespace focal {
namespace {

struct NrrdSpec {
  glm::ivec3 dims{5, 4, 3};
  VoxelType type = VoxelType::uint16;
  std::string type_name = "uint16";
  Endian endian = Endian::little;
  std::string encoding = "raw";
  std::string geometry = "spacings: 1 1 1";
  bool detached = false;
  std::string extra; ///< more header lines
  long truncate = 0; ///< bytes to cut from the (encoded) data
};

std::filesystem::path write_nrrd(const std::filesystem::path& dir, const std::string& name, const NrrdSpec& s) {
  auto data = test::pattern_bytes(s.dims, s.type, s.endian);
  if (s.encoding == "gzip") data = test::gzip(data);
  if (s.encoding == "bzip2") data = test::bzip2(data);
  data.resize(data.size() - static_cast<std::size_t>(s.truncate));
  std::string header = "NRRD0004\n# written by the focal tests\ntype: " + s.type_name +
                       "\ndimension: 3\nsizes: " + std::to_string(s.dims.x) + " " + std::to_string(s.dims.y) + " " +
                       std::to_string(s.dims.z) + "\nendian: " + std::string(to_string(s.endian)) +
                       "\nencoding: " + s.encoding + "\n" + s.geometry + "\n" + s.extra;
  const auto path = dir / (name + (s.detached ? ".nhdr" : ".nrrd"));
  if (s.detached) {
    test::write_file(dir / (name + ".data"), data);
    test::write_file(path, header + "data file: " + name + ".data\n");
  } else {
    test::write_file(
        path, test::concat(std::vector<unsigned char>(header.begin(), header.end()), test::concat({'\n'}, data)));
  }
  return path;
}

TEST(NrrdReader, ReadsSharedChestCt) {
  FOCAL_REQUIRE_DATA(path, "lidc2-chest-ct.nhdr");
  const Volume v = read_volume(path.string());
  EXPECT_EQ(v.format, "NRRD");
  EXPECT_EQ(v.dims(), glm::ivec3(256, 256, 133));
  EXPECT_EQ(v.stored_type, VoxelType::uint8);
  EXPECT_EQ(v.geometry.spacing, glm::dvec3(1.40625, 1.40625, 2.5));
  EXPECT_EQ(v.geometry.direction, glm::dmat3(1.0));
  EXPECT_EQ(v.range.min, 0.0);
  EXPECT_EQ(v.range.max, 255.0);
  EXPECT_EQ(read_volume_info(path.string()).compression, "gzip");
}

TEST(NrrdReader, ReadsEveryVoxelTypeAttachedRawBothEndians) {
  const auto dir = test::temp_dir("nrrd");
  for (const auto& [type, label] : EnumLabels<VoxelType>::table)
    for (Endian endian : {Endian::little, Endian::big}) {
      SCOPED_TRACE(std::string(label) + " " + std::string(to_string(endian)));
      const std::string name_in_file = type == VoxelType::float32   ? "float"
                                       : type == VoxelType::float64 ? "double"
                                                                    : std::string(label);
      NrrdSpec s{.type = type, .type_name = name_in_file, .endian = endian};
      const Volume v = read_volume(write_nrrd(dir, std::string(label) + std::string(to_string(endian)), s).string());
      EXPECT_EQ(v.stored_type, type);
      test::expect_pattern(v, type);
    }
}

TEST(NrrdReader, ReadsDetachedGzipData) {
  NrrdSpec s{
      .type = VoxelType::int16, .type_name = "short", .endian = Endian::big, .encoding = "gzip", .detached = true};
  const auto path = write_nrrd(test::temp_dir("nrrd"), "detached", s);
  const Volume v = read_volume(path.string());
  test::expect_pattern(v, VoxelType::int16);
  EXPECT_EQ(read_volume_info(path.string()).compression, "gzip");
}

TEST(NrrdReader, ReadsAttachedGzipData) {
  NrrdSpec s{.type = VoxelType::float32, .type_name = "float", .encoding = "gzip"};
  test::expect_pattern(read_volume(write_nrrd(test::temp_dir("nrrd"), "attached", s).string()), VoxelType::float32);
}

TEST(NrrdReader, ReadsAnisotropicSpacings) {
  NrrdSpec s{.geometry = "spacings: 0.5 0.75 3"};
  const Volume v = read_volume(write_nrrd(test::temp_dir("nrrd"), "aniso", s).string());
  EXPECT_EQ(v.geometry.spacing, glm::dvec3(0.5, 0.75, 3.0));
}

TEST(NrrdReader, ReadsRotatedSpaceDirectionsInFileSpace) {
  // Index axis i along world y (0.5 mm), j along −x (2 mm), k along z (3 mm); RAS stays RAS.
  NrrdSpec s{.geometry = "space: right-anterior-superior\nspace directions: (0,0.5,0) (-2,0,0) (0,0,3)\n"
                         "space origin: (10,-20,30)"};
  const Volume v = read_volume(write_nrrd(test::temp_dir("nrrd"), "rotated", s).string());
  EXPECT_EQ(v.geometry.spacing, glm::dvec3(0.5, 2.0, 3.0));
  EXPECT_EQ(v.geometry.direction[0], glm::dvec3(0, 1, 0));
  EXPECT_EQ(v.geometry.direction[1], glm::dvec3(-1, 0, 0));
  EXPECT_EQ(v.geometry.origin, glm::dvec3(10, -20, 30));
  // docs/design.md §1: voxel (i,j,k) at origin + D·((i,j,k)∘spacing).
  EXPECT_EQ(v.geometry.index_to_world({2, 1, 1}), glm::dvec3(10 - 2, -20 + 1, 33));
}

TEST(NrrdReader, RejectsUnsupportedEncodingWithLine) {
  NrrdSpec s{.encoding = "hex"};
  const auto path = write_nrrd(test::temp_dir("nrrd"), "hex", s);
  test::expect_error([&] { read_volume(path.string()); },
                     "hex.nrrd:7: unsupported encoding \"hex\" (expected raw, gzip, bzip2)");
}

TEST(NrrdReader, RejectsZeroSize) {
  NrrdSpec s{.dims = {4, 4, 0}};
  const auto path = write_nrrd(test::temp_dir("nrrd"), "chest", s);
  test::expect_error([&] { read_volume(path.string()); }, "chest.nrrd:sizes: dimension 2 is 0 (expected > 0)");
}

TEST(NrrdReader, RejectsNegativeSize) {
  NrrdSpec s{.dims = {4, -3, 2}};
  test::expect_error([&] { read_volume(write_nrrd(test::temp_dir("nrrd"), "neg", s).string()); },
                     "sizes: dimension 1 is -3");
}

TEST(NrrdReader, RejectsOverflowingSizes) {
  const auto path = test::temp_dir("nrrd") / "huge.nhdr";
  test::write_file(path, "NRRD0004\ntype: double\ndimension: 3\nsizes: 2000000000 2000000000 2000000000\n"
                         "endian: little\nencoding: raw\ndata file: huge.raw\n");
  test::expect_error([&] { read_volume(path.string()); }, "overflows");
}

TEST(NrrdReader, RejectsTruncatedRawData) {
  NrrdSpec s{.detached = true, .truncate = 7};
  test::expect_error([&] { read_volume(write_nrrd(test::temp_dir("nrrd"), "cut", s).string()); }, "truncated data");
}

TEST(NrrdReader, RejectsTruncatedAttachedData) {
  NrrdSpec s{.truncate = 1};
  test::expect_error([&] { read_volume(write_nrrd(test::temp_dir("nrrd"), "cut", s).string()); }, "truncated data");
}

TEST(NrrdReader, RejectsTruncatedGzipData) {
  NrrdSpec s{.dims = {40, 40, 40}, .encoding = "gzip", .detached = true, .truncate = 40};
  test::expect_error([&] { read_volume(write_nrrd(test::temp_dir("nrrd"), "cutgz", s).string()); }, "truncated");
}

TEST(NrrdReader, RejectsCorruptGzipData) {
  const auto dir = test::temp_dir("nrrd");
  NrrdSpec s{.dims = {40, 40, 40}, .encoding = "gzip", .detached = true};
  const auto path = write_nrrd(dir, "corrupt", s);
  std::fstream f(dir / "corrupt.data", std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(30);
  f.write("garbage-garbage-garbage", 23);
  f.close();
  test::expect_error([&] { read_volume(path.string()); }, "corrupt compressed data");
}

TEST(NrrdReader, RejectsSizesBeyondGzipRatio) {
  // 100 bytes of gzip cannot hold 512 MB: rejected before inflating or allocating.
  const auto dir = test::temp_dir("nrrd");
  test::write_file(dir / "bomb.gz", test::gzip(std::vector<unsigned char>(1000, 0)));
  test::write_file(dir / "bomb.nhdr", "NRRD0004\ntype: float\ndimension: 3\nsizes: 512 512 512\nendian: little\n"
                                      "encoding: gzip\ndata file: bomb.gz\n");
  test::expect_error([&] { read_volume((dir / "bomb.nhdr").string()); }, "~1032");
}

TEST(NrrdReader, RejectsMissingDataFile) {
  const auto path = test::temp_dir("nrrd") / "lonely.nhdr";
  test::write_file(path, "NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: gone.raw\n");
  test::expect_error([&] { read_volume(path.string()); }, "gone.raw not found");
}

TEST(NrrdReader, RejectsUnknownType) {
  NrrdSpec s{.type_name = "complex"};
  test::expect_error([&] { read_volume(write_nrrd(test::temp_dir("nrrd"), "t", s).string()); },
                     "t.nrrd:3: unsupported type \"complex\"");
}

TEST(NrrdReader, RejectsMisspeltField) {
  NrrdSpec s{.extra = "spacnigs: 1 1 1\n"};
  test::expect_error([&] { read_volume(write_nrrd(test::temp_dir("nrrd"), "typo", s).string()); },
                     "unknown field \"spacnigs\"");
}

// fuzz_nrrd / fuzz_nhdr: ITK's NrrdIO (Teem) refuses a repeated field and leaks its
// parse state doing so; focal refuses it first, aliases ("datafile") included.
TEST(NrrdReader, RejectsRepeatedField) {
  NrrdSpec s{.extra = "encoding: gzip\n"};
  test::expect_error([&] { read_volume_info(write_nrrd(test::temp_dir("nrrd"), "twice", s).string()); },
                     "twice.nrrd:9: field \"encoding\" is repeated (first given on line 7");
  NrrdSpec d{.detached = true, .extra = "datafile: other.raw\n"};
  test::expect_error([&] { read_volume_info(write_nrrd(test::temp_dir("nrrd"), "alias", d).string()); },
                     "alias.nhdr:10: field \"data file\" is repeated (first given on line 9");
}

TEST(NrrdReader, RejectsNaNSpacing) {
  NrrdSpec s{.geometry = "spacings: 1 nan 1"};
  test::expect_error([&] { read_volume(write_nrrd(test::temp_dir("nrrd"), "nan", s).string()); },
                     "spacing of axis 1 is nan");
}

TEST(NrrdReader, RejectsNonPositiveSpacing) {
  NrrdSpec s{.geometry = "spacings: 1 1 -2"};
  test::expect_error([&] { read_volume(write_nrrd(test::temp_dir("nrrd"), "negsp", s).string()); },
                     "spacing of axis 2 is -2");
}

TEST(NrrdReader, RejectsZeroSpaceDirection) {
  NrrdSpec s{.geometry = "space directions: (1,0,0) (0,0,0) (0,0,1)"};
  test::expect_error([&] { read_volume(write_nrrd(test::temp_dir("nrrd"), "zerodir", s).string()); },
                     "vector 1 has length 0");
}

TEST(NrrdReader, RejectsMissingEndianForMultiByteTypes) {
  const auto path = test::temp_dir("nrrd") / "noendian.nhdr";
  test::write_file(path, "NRRD0004\ntype: short\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: x.raw\n");
  test::expect_error([&] { read_volume(path.string()); }, "endian: missing");
}

TEST(NrrdReader, RejectsOverMemoryLimit) {
  FOCAL_REQUIRE_DATA(path, "lidc2-chest-ct.nhdr");
  ReadOptions options;
  options.max_memory = 1000000;
  test::expect_error<ResourceLimitError>([&] { read_volume(path.string(), options); },
                                         "memory limit of 1.0 MB (1000000 bytes) (raise it with --max-memory");
}

} // namespace
} // namespace focal

namespace focal {
namespace {

TEST(NrrdReader, ReadsBzip2BigEndianDetached) {
  NrrdSpec s{
      .type = VoxelType::int16, .type_name = "short", .endian = Endian::big, .encoding = "bzip2", .detached = true};
  const auto path = write_nrrd(test::temp_dir("nrrd"), "bz", s);
  const Volume v = read_volume(path.string());
  EXPECT_EQ(v.dims(), s.dims);
  EXPECT_EQ(read_volume_info(path.string()).compression, "bzip2");
  test::expect_pattern(v, s.type);
}

TEST(NrrdReader, RejectsTruncatedBzip2) {
  NrrdSpec s{.dims = {40, 40, 40}, .encoding = "bzip2", .detached = true, .truncate = 40};
  test::expect_error([&] { read_volume(write_nrrd(test::temp_dir("nrrd"), "bz", s).string()); },
                     "truncated compressed data");
}

} // namespace
} // namespace focal

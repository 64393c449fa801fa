// The MetaImage reader: .mhd/.mha written by ITK (every type, rotated, compressed, 4D)
// and by hand, and one test per kind of bad header.
#include "io/metaimage_files.h"
#include "io/volume_files.h"
#include "support/test_data.h"
#include <glm/geometric.hpp>

namespace focal {
namespace {

using test::write_itk;

TEST(MetaImageReader, ReadsEveryVoxelTypeWrittenByItk) {
  const auto dir = test::temp_dir("meta");
  for (const auto& [type, label] : EnumLabels<VoxelType>::table)
    for (const char* ext : {".mhd", ".mha"}) {
      SCOPED_TRACE(std::string(label) + ext);
      const Volume v = read_volume(write_itk(dir / (std::string(label) + ext), {.type = type}).string());
      EXPECT_EQ(v.format, "MetaImage");
      EXPECT_EQ(v.stored_type, type);
      test::expect_pattern(v, type);
    }
}

TEST(MetaImageReader, ReadsCompressedData) {
  const auto dir = test::temp_dir("meta");
  for (const char* ext : {".mhd", ".mha"}) {
    const auto path =
        write_itk(dir / (std::string("z") + ext), {.dims = {20, 20, 20}, .type = VoxelType::uint16, .compress = true});
    EXPECT_EQ(read_volume_info(path.string()).compression, "zlib");
    test::expect_pattern(read_volume(path.string()), VoxelType::uint16);
  }
}

TEST(MetaImageReader, ReadsRotatedAnisotropicGeometryAsWritten) {
  glm::dmat3 d(0.0);
  d[0] = {0, 1, 0}; // i → +y
  d[1] = {0, 0, 1}; // j → +z
  d[2] = {1, 0, 0}; // k → +x
  const auto path =
      write_itk(test::temp_dir("meta") / "rot.mha", {.spacing = {0.5, 1.5, 4.0}, .origin = {1, 2, 3}, .direction = d});
  const Volume v = read_volume(path.string());
  EXPECT_EQ(v.geometry.spacing, glm::dvec3(0.5, 1.5, 4.0));
  EXPECT_EQ(v.geometry.origin, glm::dvec3(1, 2, 3));
  for (int a = 0; a < 3; ++a) EXPECT_LT(glm::distance(v.geometry.direction[a], d[a]), 1e-9) << "axis " << a;
  EXPECT_LT(glm::distance(v.geometry.index_to_world({2, 1, 1}), glm::dvec3(1 + 4, 2 + 1, 3 + 1.5)), 1e-9);
}

std::filesystem::path write_mhd(const std::filesystem::path& dir, const std::string& body,
                                std::size_t data_bytes = 60) {
  test::write_file(dir / "d.raw", std::vector<unsigned char>(data_bytes, 1));
  test::write_file(dir / "h.mhd", "ObjectType = Image\n" + body + "ElementDataFile = d.raw\n");
  return dir / "h.mhd";
}

const std::string good = "NDims = 3\nDimSize = 5 4 3\nElementType = MET_UCHAR\n";

TEST(MetaImageReader, ReadsHandWrittenHeader) {
  const Volume v = read_volume(write_mhd(test::temp_dir("meta"), good + "ElementSpacing = 1 2 3\n").string());
  EXPECT_EQ(v.geometry.spacing, glm::dvec3(1, 2, 3));
  EXPECT_EQ(v.range.max, 1.0);
}

TEST(MetaImageReader, RejectsZeroDimension) {
  test::expect_error(
      [&] {
        read_volume(
            write_mhd(test::temp_dir("meta"), "NDims = 3\nDimSize = 5 0 3\nElementType = MET_UCHAR\n").string());
      },
      "h.mhd:DimSize: dimension 1 is 0 (expected > 0)");
}

TEST(MetaImageReader, RejectsTruncatedData) {
  test::expect_error([&] { read_volume(write_mhd(test::temp_dir("meta"), good, 59).string()); }, "truncated data");
}

TEST(MetaImageReader, RejectsUnknownElementType) {
  test::expect_error(
      [&] {
        read_volume(
            write_mhd(test::temp_dir("meta"), "NDims = 3\nDimSize = 5 4 3\nElementType = MET_STRING\n").string());
      },
      "unsupported ElementType \"MET_STRING\"");
}

TEST(MetaImageReader, RejectsNonPositiveSpacing) {
  test::expect_error(
      [&] { read_volume(write_mhd(test::temp_dir("meta"), good + "ElementSpacing = 1 -1 1\n").string()); },
      "spacing of axis 1 is -1");
}

TEST(MetaImageReader, RejectsMissingDataFile) {
  const auto dir = test::temp_dir("meta");
  const auto path = write_mhd(dir, good);
  std::filesystem::remove(dir / "d.raw");
  test::expect_error([&] { read_volume(path.string()); }, "d.raw not found");
}

// fuzz_metaimage: "ElementDataFile =\r\r LOCAL" is LOCAL after trimming, but MetaIO keeps
// the CRs, takes it for a file name and leaks the stream it fails to open.
TEST(MetaImageReader, RejectsControlCharactersInHeader) {
  const auto path = test::temp_dir("meta") / "cr.mha";
  test::write_file(path, "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementType = MET_UCHAR\n"
                         "ElementDataFile =\r\r LOCAL\n" +
                             std::string(24, '\0'));
  test::expect_error([&] { read_volume_info(path.string()); },
                     "cr.mha:5: control character 0x0D in the header (expected a text line \"Key = Value\")");
}

// fuzz_metaimage (crash-74ce8f70, 10-minute run): a 400-byte field name of non-ASCII bytes
// overflowed MetaIO's 255-byte name buffer (glibc's strcpy check aborted).
TEST(MetaImageReader, RejectsFieldNamesMetaIoCannotHold) {
  const auto path = test::temp_dir("meta") / "name.mha";
  test::write_file(path, "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementSpa" + std::string(300, '\x86') +
                             "cing = 1 1 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n" +
                             std::string(24, '\0'));
  test::expect_error([&] { read_volume_info(path.string()); }, "name.mha:4: \"ElementSpa");
  test::expect_error([&] { read_volume_info(path.string()); },
                     "is not a field name (expected up to 64 letters, digits or underscores)");
}

// fuzz_metaimage (timeout-0c6d3526, 10-minute run): "CompressedData = Trre" is true for
// MetaIO (first character) but was false for focal, so the compressed-data checks did not
// run and MetaIO's inflate loop never ended.
TEST(MetaImageReader, RejectsBooleansOtherThanTrueOrFalse) {
  const auto path = test::temp_dir("meta") / "bool.mha";
  test::write_file(path, "ObjectType = Image\nNDims = 3\nCompressedData = Trre\nDimSize = 3 3 3\n"
                         "ElementType = MET_SHORT\nElementDataFile = LOCAL\n" +
                             std::string(54, '\0'));
  test::expect_error([&] { read_volume_info(path.string()); },
                     "bool.mha:3: CompressedData: \"Trre\" (expected True or False)");
}

// fuzz_metaimage (timeout-f79ca476, 10-minute run): NDims = 4 and later NDims = -3; focal
// took the last, MetaIO read both and looped reading numbers.
TEST(MetaImageReader, RejectsRepeatedFields) {
  const auto path = test::temp_dir("meta") / "twice.mha";
  test::write_file(path, "ObjectType = Image\nNDims = 4\nNDims = 3\nDimSize = 3 3 3\n"
                         "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n" +
                             std::string(27, '\0'));
  test::expect_error([&] { read_volume_info(path.string()); }, "twice.mha:3: field NDims repeated (first on line 2)");
}

TEST(MetaImageReader, ReadsCrlfHeader) {
  const auto path = test::temp_dir("meta") / "crlf.mha";
  test::write_file(path, "ObjectType = Image\r\nNDims = 3\r\nDimSize = 4 3 2\r\nElementType = MET_UCHAR\r\n"
                         "ElementDataFile = LOCAL\r\n" +
                             std::string(24, '\1'));
  EXPECT_EQ(read_volume(path.string()).dims(), glm::ivec3(4, 3, 2));
}

TEST(MetaImageReader, RejectsCorruptCompressedData) {
  const auto dir = test::temp_dir("meta");
  test::write_file(dir / "d.zraw", std::string(200, 'x'));
  test::write_file(dir / "h.mhd", "NDims = 3\nDimSize = 5 4 3\nElementType = MET_UCHAR\nCompressedData = True\n"
                                  "ElementDataFile = d.zraw\n");
  test::expect_error([&] { read_volume((dir / "h.mhd").string()); }, "corrupt compressed data");
}

// fuzz_metaimage (timeout-71a2af39, 10-minute run): a zlib stream whose Adler-32 check
// value is wrong. focal stopped inflating once it had DimSize's bytes, MetaIO inflates to
// the end of the stream and looped on zlib's "incorrect data check".
TEST(MetaImageReader, RejectsCompressedDataWithABadCheckValue) {
  const auto dir = test::temp_dir("meta");
  const auto path = write_itk(dir / "adler.mhd", {.dims = {20, 20, 20}, .type = VoxelType::uint16, .compress = true});
  const auto data = dir / "adler.zraw";
  std::string bytes = test::read_file(data);
  ASSERT_GT(bytes.size(), 4U);
  bytes.back() = static_cast<char>(bytes.back() ^ 0x5a); // the last byte of the Adler-32
  test::write_file(data, bytes);
  test::expect_error([&] { read_volume_info(path.string()); }, "adler.mhd:ElementDataFile: corrupt compressed data");
  test::expect_error([&] { read_volume_info(path.string()); }, "incorrect data check after 16000 bytes");
  bytes.resize(bytes.size() - 4); // no check value at all (and no CompressedDataSize to catch it)
  test::write_file(data, bytes);
  std::string header = test::read_file(path);
  const auto at = header.find("CompressedDataSize");
  ASSERT_NE(at, std::string::npos) << header;
  header.erase(at, header.find('\n', at) + 1 - at);
  test::write_file(path, header);
  test::expect_error([&] { read_volume_info(path.string()); }, "the stream does not end after its 16000 bytes");
}

TEST(MetaImageReader, RejectsCompressedDataLongerThanDimSize) {
  const auto dir = test::temp_dir("meta");
  const auto path = write_itk(dir / "long.mhd", {.dims = {20, 20, 20}, .type = VoxelType::uint16, .compress = true});
  std::string header = test::read_file(path);
  const auto at = header.find("DimSize = 20 20 20");
  ASSERT_NE(at, std::string::npos) << header;
  header.replace(at, 18, "DimSize = 20 20 19");
  test::write_file(path, header);
  test::expect_error([&] { read_volume_info(path.string()); },
                     "long.mhd:ElementDataFile: the compressed data holds more than the 15200 bytes the header gives");
}

} // namespace
} // namespace focal

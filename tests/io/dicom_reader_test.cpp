// The DICOM reader on a series written here with ITK's GDCMImageIO: slices in shuffled
// file order must come back sorted by ImagePositionPatient, with rescale applied.
#include <glm/geometric.hpp>
#include <itkGDCMImageIO.h>
#include <itkMetaDataObject.h>

#include "io/volume_files.h"
#include "support/test_data.h"

namespace focal {
namespace {

/// Writes `depth` int16 slices of the test pattern (in data units, e.g. HU) at z = 5 + 2.5k,
/// rescale slope 1 / intercept −1024, named so that file order is not position order.
std::filesystem::path write_series(int depth, glm::ivec2 size = {6, 5}) {
  const auto dir = test::temp_dir("dicom");
  auto io = itk::GDCMImageIO::New(); // one IO: one study/series UID for all slices
  for (int k = 0; k < depth; ++k) {
    itk::MetaDataDictionary dict;
    itk::EncapsulateMetaData<std::string>(dict, "0008|0060", "CT");
    itk::EncapsulateMetaData<std::string>(dict, "0020|0013", std::to_string(depth - k));
    itk::EncapsulateMetaData<std::string>(dict, "0020|0032", "-10\\20\\" + std::to_string(5 + 2.5 * k));
    itk::EncapsulateMetaData<std::string>(dict, "0020|0037", "1\\0\\0\\0\\1\\0");
    itk::EncapsulateMetaData<std::string>(dict, "0028|1052", "-1024");
    itk::EncapsulateMetaData<std::string>(dict, "0028|1053", "1");
    itk::EncapsulateMetaData<std::string>(dict, "0028|0030", "0.75\\0.5");
    io->SetMetaDataDictionary(dict);
    io->SetNumberOfDimensions(2);
    io->SetDimensions(0, static_cast<unsigned>(size.x));
    io->SetDimensions(1, static_cast<unsigned>(size.y));
    io->SetSpacing(0, 0.5);
    io->SetSpacing(1, 0.75);
    io->SetOrigin(0, -10);
    io->SetOrigin(1, 20);
    io->SetComponentType(itk::IOComponentEnum::SHORT);
    io->SetPixelType(itk::IOPixelEnum::SCALAR);
    io->SetNumberOfComponents(1);
    itk::ImageIORegion region(2);
    region.SetSize(0, static_cast<std::size_t>(size.x));
    region.SetSize(1, static_cast<std::size_t>(size.y));
    io->SetIORegion(region);
    std::vector<int16_t> slice;
    for (int j = 0; j < size.y; ++j)
      for (int i = 0; i < size.x; ++i)
        slice.push_back(static_cast<int16_t>(test::pattern_value(i, j, k, VoxelType::int16)));
    // Reverse names: slice 0 (lowest z) is the last file alphabetically.
    io->SetFileName((dir / ("img" + std::to_string(100 - k) + ".dcm")).string());
    io->Write(slice.data());
  }
  return dir;
}

TEST(DicomReader, ReadsSeriesSortedByPositionWithRescale) {
  const auto dir = write_series(4);
  const VolumeInfo info = read_volume_info(dir.string());
  EXPECT_EQ(info.format, "DICOM");
  EXPECT_EQ(info.geometry.dims, glm::ivec3(6, 5, 4));
  EXPECT_EQ(info.rescale_intercept, -1024.0);
  const Volume v = read_volume(dir.string());
  EXPECT_EQ(v.dims(), glm::ivec3(6, 5, 4));
  EXPECT_NEAR(v.geometry.spacing.z, 2.5, 1e-6);
  EXPECT_LT(glm::distance(v.geometry.origin, glm::dvec3(-10, 20, 5)), 1e-6);
  EXPECT_LT(glm::distance(v.geometry.direction[2], glm::dvec3(0, 0, 1)), 1e-9);
  test::expect_pattern(v, VoxelType::int16);
  EXPECT_EQ(v.range.min, -50.0);
}

TEST(DicomReader, RejectsFolderWithoutSeries) {
  const auto dir = test::temp_dir("dicom_empty");
  test::write_file(dir / "readme.txt", std::string("no images here"));
  test::expect_error([&] { read_volume(dir.string()); }, "no DICOM series");
}

TEST(DicomReader, RejectsUnevenlySpacedSlices) {
  const auto dir = write_series(4);
  std::filesystem::remove(dir / "img99.dcm"); // slice k = 1: a gap of 5 mm between 0 and 2
  test::expect_error([&] { read_volume(dir.string()); }, "not evenly spaced");
}

/// Appends an explicit VR little endian data element.
void put_element(std::string& out, unsigned group, unsigned element, const std::string& vr, const std::string& value) {
  const auto u16 = [&](std::size_t v) {
    out += static_cast<char>(v & 0xFF);
    out += static_cast<char>((v >> 8) & 0xFF);
  };
  u16(group);
  u16(element);
  out += vr;
  if (vr == "OB" || vr == "OW" || vr == "SQ" || vr == "UN") {
    u16(0);
    u16(value.size() & 0xFFFF);
    u16(value.size() >> 16);
  } else {
    u16(value.size());
  }
  out += value;
}

/// A DICOM file with a file meta group whose (0002,0000) says `delta` bytes more than the
/// meta elements hold (132 + 12 bytes before them, 92 bytes of elements: they end at 236),
/// two data elements (236..256) and then `trailing`.
std::filesystem::path write_meta_group(const std::string& name, int delta, const std::string& trailing = {},
                                       const std::string& image_elements = {}) {
  std::string meta;
  put_element(meta, 0x0002, 0x0001, "OB", std::string("\0\1", 2));
  put_element(meta, 0x0002, 0x0002, "UI", std::string("1.2.840.10008.5.1.4.1.1.2\0", 26));
  put_element(meta, 0x0002, 0x0003, "UI", std::string("1.2.3.4\0", 8));
  put_element(meta, 0x0002, 0x0010, "UI", std::string("1.2.840.10008.1.2.1\0", 20));
  const auto length = static_cast<std::uint32_t>(static_cast<int>(meta.size()) + delta);
  std::string file(128, '\0');
  file += "DICM";
  std::string value;
  for (int k = 0; k < 4; ++k) value += static_cast<char>((length >> (8 * k)) & 0xFF);
  put_element(file, 0x0002, 0x0000, "UL", value);
  file += meta;
  put_element(file, 0x0008, 0x0060, "CS", "CT");
  file += image_elements; // encoded elements between (0008,0060) and (0028,0010)
  put_element(file, 0x0028, 0x0010, "US", std::string("\2\0", 2));
  file += trailing;
  const auto path = test::temp_dir("dicom_meta") / (name + ".dcm");
  test::write_file(path, file);
  return path;
}

// fuzz_dicom: a group length that ends the meta information inside (0002,0010) made GDCM
// read the rest of that element as a data element and abort on an assertion.
// fuzz_dicom (crash-886245f0): four bytes of a data element header after the last element.
// GDCM fails on the missing VR, re-reads the data set as VR16 explicit and asserts.
TEST(DicomReader, RejectsPartialDataElementAtTheEnd) {
  test::expect_error([&] { read_volume(write_meta_group("tail", 0, std::string("\x2e\x35\x28\x00", 4)).string()); },
                     "tail.dcm:(352E,0028): ");
  test::expect_error([&] { read_volume_info(write_meta_group("tail3", 0, "abc").string()); }, "tail3.dcm:data set: ");
  test::expect_error([&] { read_volume_info(write_meta_group("tail3", 0, "abc").string()); },
                     "ends inside a data element header: 3 bytes after byte 256 (a header needs 8)");
}

/// One encoded explicit VR little endian element.
std::string encoded(unsigned group, unsigned element, const std::string& vr, const std::string& value) {
  std::string out;
  put_element(out, group, element, vr, value);
  return out;
}

// fuzz_dicom (crash-6e659331): GDCM's PixelFormat::SetSamplesPerPixel asserts spp <= 4.
TEST(DicomReader, RejectsSamplesPerPixelGdcmCannotHold) {
  test::expect_error(
      [&] {
        read_volume_info(
            write_meta_group("spp", 0, {}, encoded(0x0028, 0x0002, "US", std::string("\5\0", 2))).string());
      },
      "spp.dcm:(0028,0002): SamplesPerPixel 5 (expected 1, 3 or 4)");
  test::expect_error(
      [&] { read_volume_info(write_meta_group("spp1", 0, {}, encoded(0x0028, 0x0002, "US", "\5")).string()); },
      "spp1.dcm:(0028,0002): SamplesPerPixel is not a 2-byte US");
}

// fuzz_dicom (crash-38d72114): gdcm::Attribute asserts that PlanarConfiguration is US.
TEST(DicomReader, RejectsImageAttributeWithTheWrongVr) {
  test::expect_error(
      [&] { read_volume_info(write_meta_group("vr", 0, {}, encoded(0x0028, 0x0006, "CS", "MONOCHROME2 ")).string()); },
      "vr.dcm:(0028,0006): value representation CS (expected US)");
}

TEST(DicomReader, RejectsMetaGroupLengthEndingInsideAnElement) {
  const auto path = write_meta_group("short", -2);
  test::expect_error([&] { read_volume(path.string()); },
                     "short.dcm:(0002,0010): file meta element ends at byte 236, past the end of the file meta "
                     "information at byte 234 given by (0002,0000)");
}

TEST(DicomReader, RejectsMetaGroupLengthBeyondTheMetaElements) {
  const auto path = write_meta_group("long", 4);
  test::expect_error([&] { read_volume_info(path.string()); },
                     "long.dcm:(0002,0000): the file meta information ends at byte 236 but its group length says 240");
}

TEST(DicomReader, RejectsMetaGroupLengthBeyondTheFile) {
  const auto path = write_meta_group("huge", 100000);
  test::expect_error([&] { read_volume_info(path.string()); }, "huge.dcm:(0002,0000): file meta group length");
}

TEST(DicomReader, ReadsFileWhoseMetaGroupLengthIsExact) {
  // ITK/GDCM write (0002,0000); the walk accepts it and the slice reads.
  const auto dir = write_series(1);
  const Volume v = read_volume((dir / "img100.dcm").string());
  EXPECT_EQ(v.dims(), glm::ivec3(6, 5, 1));
}

TEST(DicomReader, RejectsOverMemoryLimit) {
  const auto dir = write_series(3);
  ReadOptions options;
  options.max_memory = 64;
  test::expect_error<ResourceLimitError>([&] { read_volume(dir.string(), options); }, "--max-memory");
}

} // namespace
} // namespace focal

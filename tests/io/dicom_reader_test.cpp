// The DICOM reader on a series written here with ITK's GDCMImageIO: slices in shuffled
// file order must come back sorted by ImagePositionPatient, with rescale applied.
#include <fstream>
#include <iterator>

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
                                       const std::string& image_elements = {},
                                       const std::string& sop_class = std::string("1.2.840.10008.5.1.4.1.1.2\0", 26)) {
  std::string meta;
  put_element(meta, 0x0002, 0x0001, "OB", std::string("\0\1", 2));
  put_element(meta, 0x0002, 0x0002, "UI", sop_class);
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

// fuzz_dicom (crash-a0df84e0, 10-minute run): an (FFFE,FFFF) tag after the last element at
// the data set's top level. GDCM asserts on (FFFE,xxxx) tags that are not items or
// delimiters of a sequence.
TEST(DicomReader, RejectsItemTagsOutsideSequences) {
  const auto tag = [](unsigned element, std::uint32_t length) {
    std::string t("\xFE\xFF", 2);
    t += static_cast<char>(element & 0xFF), t += static_cast<char>(element >> 8);
    for (int k = 0; k < 4; ++k) t += static_cast<char>((length >> (8 * k)) & 0xFF);
    return t;
  };
  test::expect_error([&] { read_volume_info(write_meta_group("fffe", 0, tag(0xFFFF, 0x03002F20)).string()); },
                     "fffe.dcm:(FFFE,FFFF): not an item or delimiter tag");
  test::expect_error([&] { read_volume_info(write_meta_group("item", 0, tag(0xE000, 0)).string()); },
                     "item.dcm:(FFFE,E000): item outside a sequence");
  test::expect_error([&] { read_volume_info(write_meta_group("delim", 0, tag(0xE0DD, 0)).string()); },
                     "delim.dcm:(FFFE,E0DD): delimiter outside a sequence");
}

/// One encoded explicit VR little endian element.
std::string encoded(unsigned group, unsigned element, const std::string& vr, const std::string& value) {
  std::string out;
  put_element(out, group, element, vr, value);
  return out;
}

// fuzz_dicom (crash-502c1a67, 10-minute run): a RescaleIntercept with a control character,
// and BitsStored 1 of 16 with a slope of 2: ITK asserts that the rescaled type is not
// narrower than the stored one.
TEST(DicomReader, RejectsRescalesItkCannotRead) {
  test::expect_error(
      [&] {
        read_volume_info(write_meta_group("bad_ds", 0,
                                          encoded(0x0028, 0x1052, "DS",
                                                  std::string("-\x11"
                                                              "024 ",
                                                              6)))
                             .string());
      },
      "bad_ds.dcm:(0028,1052): RescaleIntercept \"-\\x11024\" is not a decimal number");
  const auto narrow = [](const std::string& slope) {
    return encoded(0x0028, 0x1052, "DS", "0 ") + encoded(0x0028, 0x1053, "DS", slope);
  };
  const std::string bits =
      encoded(0x0028, 0x0100, "US", std::string("\x10\0", 2)) + encoded(0x0028, 0x0101, "US", std::string("\1\0", 2));
  test::expect_error([&] { read_volume_info(write_meta_group("narrow", 0, bits + narrow("2 ")).string()); },
                     "narrow.dcm:(0028,1053): RescaleSlope 2 and RescaleIntercept 0 map the 1-bit stored range into "
                     "8-bit values, narrower than BitsAllocated 16");
}

// fuzz_dicom (crash-8542ef81, 10-minute run): PALETTE COLOR without its lookup tables made
// GDCM's PixmapReader assert; colour is refused by focal's own walk, before GDCM.
TEST(DicomReader, RejectsColourBeforeGdcmReadsIt) {
  test::expect_error(
      [&] {
        read_volume_info(write_meta_group("palette", 0, {}, encoded(0x0028, 0x0004, "CS", "PALETTE COLOR ")).string());
      },
      "palette.dcm:PhotometricInterpretation: colour DICOM images are not supported (expected MONOCHROME, got "
      "\"PALETTE COLOR\")");
}

// fuzz_dicom (crash-c764c32e, 10-minute run): native Pixel Data shorter than Rows × Columns ×
// BitsAllocated; GDCM's RAW codec copied the image's size out of the shorter buffer (an
// ASan heap-buffer-overflow inside gdcm::RAWCodec::DecodeBytes).
TEST(DicomReader, RejectsPixelDataShorterThanTheImage) {
  const auto image = [](std::size_t pixel_bytes) {
    return encoded(0x0028, 0x0011, "US", std::string("\3\0", 2)) +   // Columns 3 (Rows 2)
           encoded(0x0028, 0x0100, "US", std::string("\x10\0", 2)) + // BitsAllocated 16
           encoded(0x7FE0, 0x0010, "OW", std::string(pixel_bytes, '\0'));
  };
  test::expect_error([&] { read_volume_info(write_meta_group("short_pixels", 0, image(10)).string()); },
                     "short_pixels.dcm:(7FE0,0010): Pixel Data holds 10 bytes but");
  test::expect_error([&] { read_volume_info(write_meta_group("short_pixels", 0, image(10)).string()); },
                     "(2 × 3 × 1 × 1 × 16 bits) needs 12");
  // crash-f1741b2b: a Columns of 18 bytes hid the size from the check; GDCM reads its first two
  test::expect_error(
      [&] {
        read_volume_info(write_meta_group("long_columns", 0,
                                          encoded(0x0028, 0x0011, "US", std::string("\4\0\0\0", 4)) +
                                              encoded(0x7FE0, 0x0010, "OW", std::string(4, '\0')))
                             .string());
      },
      "long_columns.dcm:(0028,0011): Columns is not a 2-byte US");
  // the right size passes this check (the file still lacks what GDCM needs to read it)
  try {
    read_volume_info(write_meta_group("full_pixels", 0, image(12)).string());
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("Pixel Data holds"), std::string::npos) << e.what();
  }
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
  // fuzz_dicom (crash-7db8468e, 10-minute run): the ACR-NEMA ImageDimensions as text made
  // GDCM's ReadACRNEMAImage assert in gdcm::Attribute<0028,0005>
  test::expect_error(
      [&] { read_volume_info(write_meta_group("vr5", 0, {}, encoded(0x0028, 0x0005, "CS", "MONOCHROME1 ")).string()); },
      "vr5.dcm:(0028,0005): value representation CS (expected US)");
  // fuzz_dicom (crash-9e60dfbe, 10-minute run): FrameIncrementPointer as IS made GDCM's
  // ImageHelper::GetSpacingValue assert in gdcm::Attribute<0028,0009>; any tag of the image
  // groups is checked against GDCM's dictionary
  test::expect_error(
      [&] { read_volume_info(write_meta_group("vr9", 0, {}, encoded(0x0028, 0x0009, "IS", "1 ")).string()); },
      "vr9.dcm:(0028,0009): value representation IS (the DICOM dictionary gives AT)");
  test::expect_error(
      [&] { read_volume_info(write_meta_group("vr18", 0, {}, encoded(0x0018, 0x1164, "US", "12")).string()); },
      "vr18.dcm:(0018,1164): value representation US (the DICOM dictionary gives DS)");
  // UN stays allowed (the walk passes this file on; it has no image, so GDCM refuses it)
  test::expect_error(
      [&] { read_volume_info(write_meta_group("vrok", 0, {}, encoded(0x0028, 0x0009, "UN", "1234")).string()); },
      "vrok.dcm is not a readable DICOM file");
  // ImageDimensions 4 with another RecognitionCode: ReadACRNEMAImage asserts
  test::expect_error(
      [&] {
        read_volume_info(
            write_meta_group("dims4", 0, {}, encoded(0x0028, 0x0005, "US", std::string("\4\0", 2))).string());
      },
      "dims4.dcm:(0028,0005): ImageDimensions 4 (expected 2 or 3)");
  // crash-4b691c61: a RecognitionCode other than ACR-NEMA's two makes ReadACRNEMAImage assert
  {
    const auto path = write_meta_group("code", 0);
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    const std::size_t at = bytes.find(std::string("\x08\x00\x60\x00"
                                                  "CS",
                                                  6)); // (0008,0060) Modality
    ASSERT_NE(at, std::string::npos);
    bytes.insert(at, encoded(0x0008, 0x0010, "SH", "ACR-NEMA 3.0"));
    test::write_file(path, bytes);
    test::expect_error([&] { read_volume_info(path.string()); },
                       "code.dcm:(0008,0010): RecognitionCode \"ACR-NEMA 3.0\" (expected ACR-NEMA 1.0 or 2.0)");
  }
}

// fuzz_dicom (crash-458d53ad): Pixel Data without BitsAllocated. GDCM's PixelFormat then has
// BitsAllocated 0 but its default BitsStored 8 and asserts BitsStored <= BitsAllocated.
TEST(DicomReader, RejectsBitsAllocatedStoredAndHighBitGdcmCannotCombine) {
  const auto us = [](unsigned v) { return std::string{static_cast<char>(v & 0xFF), static_cast<char>(v >> 8)}; };
  const std::string pixels = encoded(0x7FE0, 0x0010, "OW", std::string(8, '\0'));
  test::expect_error([&] { read_volume_info(write_meta_group("nobits", 0, pixels).string()); },
                     "nobits.dcm:(0028,0100): BitsAllocated is missing in ");
  test::expect_error(
      [&] { read_volume_info(write_meta_group("ba12", 0, encoded(0x0028, 0x0100, "US", us(12)) + pixels).string()); },
      "ba12.dcm:(0028,0100): BitsAllocated 12 (expected 1, 8, 16, 32 or 64)");
  test::expect_error(
      [&] {
        read_volume_info(
            write_meta_group("bs", 0,
                             encoded(0x0028, 0x0100, "US", us(8)) + encoded(0x0028, 0x0101, "US", us(12)) + pixels)
                .string());
      },
      "bs.dcm:(0028,0101): BitsStored 12 (expected 1..BitsAllocated 8)");
  test::expect_error(
      [&] {
        read_volume_info(
            write_meta_group("bs0", 0,
                             encoded(0x0028, 0x0100, "US", us(16)) + encoded(0x0028, 0x0101, "US", us(0)) + pixels)
                .string());
      },
      "bs0.dcm:(0028,0101): BitsStored 0 (expected 1..BitsAllocated 16)");
  test::expect_error(
      [&] {
        read_volume_info(write_meta_group("hb", 0,
                                          encoded(0x0028, 0x0100, "US", us(16)) +
                                              encoded(0x0028, 0x0101, "US", us(12)) +
                                              encoded(0x0028, 0x0102, "US", us(16)) + pixels)
                             .string());
      },
      "hb.dcm:(0028,0102): HighBit 16 (expected < BitsAllocated 16)");
  test::expect_error(
      [&] { read_volume_info(write_meta_group("ba1b", 0, encoded(0x0028, 0x0100, "US", "\x08") + pixels).string()); },
      "ba1b.dcm:(0028,0100): BitsAllocated is not a 2-byte US");
  // fuzz_dicom (crash-dcd95f63): GDCM masks unused bits only in 16-bit words and asserts
  // in ImageCodec::DoOverlayCleanup for 32-bit pixels with BitsStored 16.
  test::expect_error(
      [&] {
        read_volume_info(
            write_meta_group("bs32", 0,
                             encoded(0x0028, 0x0100, "US", us(32)) + encoded(0x0028, 0x0101, "US", us(16)) + pixels)
                .string());
      },
      "bs32.dcm:(0028,0101): BitsStored 16 with BitsAllocated 32: unused bits in pixels wider than 16 bits are not "
      "supported");
}

// Interop (pydicom rtdose_1frame.dcm): an RT Dose with GridFrameOffsetVector but no
// NumberOfFrames made GDCM's ImageHelper::GetSpacingValue assert (focal aborted).
TEST(DicomReader, RejectsRtDoseWithGridFrameOffsetsButNoNumberOfFrames) {
  const std::string rt_dose("1.2.840.10008.5.1.4.1.1.481.2\0", 30);
  const std::string offsets = encoded(0x3004, 0x000C, "DS", "0\\5 ");
  test::expect_error([&] { read_volume_info(write_meta_group("dose", 0, offsets, {}, rt_dose).string()); },
                     "dose.dcm:(0028,0008): RT Dose with a GridFrameOffsetVector (3004,000C) but no NumberOfFrames");
  test::expect_error(
      [&] {
        read_volume_info(write_meta_group("dose1", 0, encoded(0x3004, 0x000C, "DS", "0 "),
                                          encoded(0x0028, 0x0008, "IS", "1 "), rt_dose)
                             .string());
      },
      "dose1.dcm:(3004,000C): GridFrameOffsetVector has 1 value(s) (GDCM needs at least 2)");
}

TEST(DicomReader, RejectsPydicomRtDoseWithoutNumberOfFramesIfInstalled) {
  const std::filesystem::path path = "/usr/lib/python3/dist-packages/pydicom/data/test_files/rtdose_1frame.dcm";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not installed (python3-pydicom)";
  test::expect_error([&] { read_volume(path.string()); }, "rtdose_1frame.dcm:(0028,0008): RT Dose");
}

/// A minimal uncompressed CT image in explicit VR little or big endian: `rows` x `columns`
/// pixels of `bits` bits (`pixels` already encoded), PixelSpacing "0.5\0.25" unless given.
std::filesystem::path write_image(const std::string& name, bool little, unsigned bits, int rows, int columns,
                                  const std::string& pixels, const std::string& extra = {},
                                  const std::string& spacing = "0.5\\0.25") {
  const auto u16 = [&](unsigned v) {
    std::string out{static_cast<char>(v & 0xFF), static_cast<char>((v >> 8) & 0xFF)};
    if (!little) std::swap(out[0], out[1]);
    return out;
  };
  const auto element = [&](std::string& out, unsigned group, unsigned elem, const std::string& vr, std::string value) {
    if (value.size() % 2) value += vr == "UI" ? '\0' : ' ';
    out += u16(group) + u16(elem) + vr;
    if (vr == "OB" || vr == "OW") {
      const auto n = static_cast<std::uint32_t>(value.size());
      out += std::string(2, '\0') + (little ? u16(n & 0xFFFF) + u16(n >> 16) : u16(n >> 16) + u16(n & 0xFFFF));
    } else {
      out += u16(static_cast<unsigned>(value.size()));
    }
    out += value;
  };
  std::string meta;
  put_element(meta, 0x0002, 0x0001, "OB", std::string("\0\1", 2));
  put_element(meta, 0x0002, 0x0002, "UI", std::string("1.2.840.10008.5.1.4.1.1.2\0", 26));
  put_element(meta, 0x0002, 0x0003, "UI", std::string("1.2.3.4\0", 8));
  const std::string syntax =
      little ? std::string("1.2.840.10008.1.2.1\0", 20) : std::string("1.2.840.10008.1.2.2\0", 20);
  put_element(meta, 0x0002, 0x0010, "UI", syntax);
  std::string file(128, '\0');
  file += "DICM";
  const auto length = static_cast<std::uint32_t>(meta.size());
  put_element(file, 0x0002, 0x0000, "UL",
              std::string{static_cast<char>(length & 0xFF), static_cast<char>(length >> 8), '\0', '\0'});
  file += meta;
  std::string ds;
  element(ds, 0x0008, 0x0016, "UI", "1.2.840.10008.5.1.4.1.1.2");
  element(ds, 0x0008, 0x0018, "UI", "1.2.3.4");
  element(ds, 0x0008, 0x0060, "CS", "CT");
  element(ds, 0x0020, 0x000D, "UI", "1.2.3.5");
  element(ds, 0x0020, 0x000E, "UI", "1.2.3.6");
  element(ds, 0x0020, 0x0032, "DS", "0\\0\\0");
  element(ds, 0x0020, 0x0037, "DS", "1\\0\\0\\0\\1\\0");
  element(ds, 0x0028, 0x0002, "US", u16(1));
  element(ds, 0x0028, 0x0004, "CS", "MONOCHROME2");
  element(ds, 0x0028, 0x0010, "US", u16(static_cast<unsigned>(rows)));
  element(ds, 0x0028, 0x0011, "US", u16(static_cast<unsigned>(columns)));
  if (!spacing.empty()) element(ds, 0x0028, 0x0030, "DS", spacing);
  element(ds, 0x0028, 0x0100, "US", u16(bits));
  element(ds, 0x0028, 0x0101, "US", u16(bits));
  element(ds, 0x0028, 0x0102, "US", u16(bits - 1));
  element(ds, 0x0028, 0x0103, "US", u16(0));
  ds += extra;
  element(ds, 0x7FE0, 0x0010, bits <= 8 ? "OB" : "OW", pixels);
  const auto path = test::temp_dir("dicom_image") / (name + ".dcm");
  test::write_file(path, file + ds);
  return path;
}

// Interop (pydicom rtdose_expb.dcm): GDCM swaps big endian pixels as 16-bit words whatever
// BitsAllocated is, so 32-bit values came out with their halves exchanged (2.3e7..4.29e9
// instead of 795000..1254000).
TEST(DicomReader, ReadsBigEndian32BitPixelsLikeLittleEndian) {
  const std::uint32_t values[6] = {795000, 1254000, 0x01020304, 0, 1, 0xFFFFFFFE};
  for (bool little : {true, false}) {
    SCOPED_TRACE(little ? "little endian" : "big endian");
    std::string pixels;
    for (std::uint32_t v : values)
      for (int k = 0; k < 4; ++k) pixels += static_cast<char>((v >> (8 * (little ? k : 3 - k))) & 0xFF);
    const Volume v = read_volume(write_image(little ? "le32" : "be32", little, 32, 2, 3, pixels).string());
    ASSERT_EQ(v.dims(), glm::ivec3(3, 2, 1));
    EXPECT_EQ(v.stored_type, VoxelType::uint32);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(v.at(i % 3, i / 3, 0), static_cast<float>(values[i])) << i;
  }
}

// fuzz_dicom (crash-f0c499a8, 10-minute run): GDCM inverts MONOCHROME1 to MONOCHROME2 and
// asserts on signed 16-bit pixels with BitsStored 12 (ImageCodec::DoInvertMonochrome).
TEST(DicomReader, RejectsSigned12BitMonochrome1) {
  const std::string pixels(12, '\0');
  // PixelRepresentation 0 (unsigned), 1 and 2: GDCM takes any non-zero value as signed
  for (const int representation : {0, 1, 2}) {
    const bool is_signed = representation != 0;
    SCOPED_TRACE("PixelRepresentation " + std::to_string(representation));
    const auto path = write_image(is_signed ? "mono1s" : "mono1u", true, 16, 2, 3, pixels);
    std::string bytes = test::read_file(path);
    const auto patch = [&](const std::string& from, const std::string& to) {
      const auto at = bytes.find(from);
      ASSERT_NE(at, std::string::npos);
      bytes.replace(at, from.size(), to);
    };
    patch("MONOCHROME2", "MONOCHROME1");
    patch(std::string("\x28\x00\x01\x01US\x02\x00\x10\x00", 10), std::string("\x28\x00\x01\x01US\x02\x00\x0C\x00", 10));
    patch(std::string("\x28\x00\x02\x01US\x02\x00\x0F\x00", 10), std::string("\x28\x00\x02\x01US\x02\x00\x0B\x00", 10));
    if (is_signed)
      patch(std::string("\x28\x00\x03\x01US\x02\x00\x00\x00", 10),
            std::string("\x28\x00\x03\x01US\x02\x00", 8) + static_cast<char>(representation) + '\0');
    test::write_file(path, bytes);
    if (is_signed) {
      test::expect_error([&] { read_volume(path.string()); },
                         "mono1s.dcm:(0028,0101): signed 12-bit MONOCHROME1 pixels are not supported");
    } else {
      const Volume v = read_volume(path.string()); // unsigned: GDCM inverts, 0 becomes 4095
      EXPECT_EQ(v.at(0, 0, 0), 4095.0f);
    }
  }
}

TEST(DicomReader, ReadsBigEndian16BitPixels) {
  const std::string pixels("\x01\x02\x00\x05\xFF\xFE\x00\x00\x12\x34\x00\x01", 12);
  const Volume v = read_volume(write_image("be16", false, 16, 2, 3, pixels).string());
  EXPECT_EQ(v.at(0, 0, 0), 0x0102);
  EXPECT_EQ(v.at(2, 0, 0), 0xFFFE);
  EXPECT_EQ(v.at(2, 1, 0), 1);
}

TEST(DicomReader, RejectsBigEndian32BitPixelsWithARescale) {
  // RescaleSlope 2: ITK converts GDCM's wrongly ordered integers to float itself.
  std::string extra;
  extra += std::string("\x00\x28\x10\x52", 4) + "DS" + std::string("\x00\x02", 2) + "0 ";
  extra += std::string("\x00\x28\x10\x53", 4) + "DS" + std::string("\x00\x02", 2) + "2 ";
  const auto path = write_image("be32rescale", false, 32, 1, 2, std::string(8, '\1'), extra);
  test::expect_error([&] { read_volume(path.string()); },
                     "be32rescale.dcm:(0028,0100): big endian pixels with BitsAllocated 32 and a rescale");
}

// Interop (pydicom JPEG-lossy.dcm & al.): GDCM reports 1 mm for some SOP classes; focal takes
// PixelSpacing = [between rows (y), between columns (x)] itself.
TEST(DicomReader, UsesPixelSpacingRowsThenColumns) {
  const Volume v = read_volume(write_image("spacing", true, 16, 2, 3, std::string(12, '\0')).string());
  EXPECT_EQ(v.geometry.spacing.x, 0.25);
  EXPECT_EQ(v.geometry.spacing.y, 0.5);
  test::expect_error(
      [&] { read_volume_info(write_image("spacing0", true, 16, 2, 3, std::string(12, '\0'), {}, "0\\1").string()); },
      "spacing0.dcm:(0028,0030): PixelSpacing \"0\\1\" (expected two positive numbers");
  test::expect_error(
      [&] { read_volume_info(write_image("spacing1", true, 16, 2, 3, std::string(12, '\0'), {}, "0.5").string()); },
      "spacing1.dcm:(0028,0030): PixelSpacing \"0.5\"");
}

// Interop (pydicom liver_1frame.dcm, a segmentation): GDCM unpacks 1-bit pixels to 0/255;
// focal maps them to 0/1, the stored values.
TEST(DicomReader, ReadsOneBitPixelsAsZeroOrOne) {
  // 2 rows x 8 columns, bits in DICOM order (least significant bit first).
  const Volume v = read_volume(write_image("bits1", true, 1, 2, 8, std::string("\x05\x80", 2)).string());
  ASSERT_EQ(v.dims(), glm::ivec3(8, 2, 1));
  const int expected[16] = {1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1};
  for (int i = 0; i < 16; ++i) EXPECT_EQ(v.at(i % 8, i / 8, 0), expected[i]) << i;
  EXPECT_EQ(v.range.max, 1.0);
}

// fuzz_dicom (leak-7fbe96b2): native (defined-length) Pixel Data under the RLE Lossless
// transfer syntax; GDCM's ImageChangeTransferSyntax fails on it and leaks.
TEST(DicomReader, RejectsNativePixelDataUnderACompressedTransferSyntax) {
  const auto path = write_image("rle_native", true, 16, 2, 3, std::string(12, '\0'));
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), {});
  in.close();
  const std::string native("1.2.840.10008.1.2.1\0", 20), rle("1.2.840.10008.1.2.5\0", 20);
  const auto at = bytes.find(native);
  ASSERT_NE(at, std::string::npos);
  bytes.replace(at, native.size(), rle);
  test::write_file(path, bytes);
  test::expect_error([&] { read_volume_info(path.string()); },
                     "rle_native.dcm:(7FE0,0010): Pixel Data is not encapsulated (a defined length of 12 bytes)");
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

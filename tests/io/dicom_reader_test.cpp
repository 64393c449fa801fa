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

TEST(DicomReader, RejectsOverMemoryLimit) {
  const auto dir = write_series(3);
  ReadOptions options;
  options.max_memory = 64;
  test::expect_error<ResourceLimitError>([&] { read_volume(dir.string(), options); }, "--max-memory");
}

} // namespace
} // namespace focal

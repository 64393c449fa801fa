// The NIfTI reader on the shared MRI and on files written here: NIfTI-1 and -2 headers
// by hand (sform, qform, scl_slope, 4D, both byte orders, .hdr/.img, gzip) and by ITK,
// which fixes the space convention: focal keeps the file's RAS, ITK reports LPS.
#include <focal/io/nifti_reader.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>

#include <glm/geometric.hpp>
#include <itkNiftiImageIO.h>

#include "io/nifti_files.h"
#include "io/volume_files.h"
#include "support/test_data.h"

namespace focal {
namespace {

using test::NiftiSpec;
using test::write_nifti;

TEST(NiftiReader, ReadsSharedMriHead) {
  FOCAL_REQUIRE_DATA(path, "colin27-mri-head.nii.gz");
  const Volume v = read_volume(path.string());
  EXPECT_EQ(v.format, "NIfTI-1");
  EXPECT_EQ(v.dims(), glm::ivec3(181, 217, 181));
  EXPECT_EQ(v.stored_type, VoxelType::uint8);
  EXPECT_EQ(v.geometry.spacing, glm::dvec3(1.0));
  // RAS (README): +i right, +j anterior, +k superior; the origin is the file's, not ITK's LPS.
  EXPECT_EQ(v.geometry.direction, glm::dmat3(1.0));
  EXPECT_EQ(v.geometry.origin, glm::dvec3(-90, -125, -71));
  EXPECT_GT(v.range.max, 200.0);
}

TEST(NiftiReader, ReadsEveryVoxelTypeInBothVersionsAndEndians) {
  const auto dir = test::temp_dir("nifti");
  const std::pair<VoxelType, int> types[] = {
      {VoxelType::uint8, 2},    {VoxelType::int8, 256}, {VoxelType::uint16, 512}, {VoxelType::int16, 4},
      {VoxelType::uint32, 768}, {VoxelType::int32, 8},  {VoxelType::float32, 16}, {VoxelType::float64, 64}};
  for (int version : {1, 2})
    for (const auto& [type, code] : types)
      for (Endian endian : {Endian::little, Endian::big}) {
        const std::string name =
            std::string("v").append(std::to_string(version)).append(to_string(type)).append(to_string(endian));
        SCOPED_TRACE(name);
        NiftiSpec s{.version = version, .type = type, .datatype = code, .endian = endian};
        const Volume v = read_volume(write_nifti(dir, name, s).string());
        EXPECT_EQ(v.format, version == 1 ? "NIfTI-1" : "NIfTI-2");
        EXPECT_EQ(v.stored_type, type);
        test::expect_pattern(v, type);
      }
}

TEST(NiftiReader, ReadsGzipAndHeaderImagePairs) {
  const auto dir = test::temp_dir("nifti");
  for (int version : {1, 2}) {
    SCOPED_TRACE(version);
    test::expect_pattern(
        read_volume(write_nifti(dir, "gz" + std::to_string(version), {.version = version, .gzip = true}).string()),
        VoxelType::int16);
    const auto hdr = write_nifti(dir, "pair" + std::to_string(version), {.version = version, .pair = true});
    test::expect_pattern(read_volume(hdr.string()), VoxelType::int16);
    test::expect_pattern(read_volume(std::filesystem::path(hdr).replace_extension(".img").string()), VoxelType::int16);
  }
}

TEST(NiftiReader, AppliesSclSlopeAndIntercept) {
  const auto dir = test::temp_dir("nifti");
  for (int version : {1, 2})
    for (auto [type, code] : {std::pair{VoxelType::int16, 4}, std::pair{VoxelType::float32, 16}}) {
      SCOPED_TRACE(std::to_string(version) + std::string(to_string(type)));
      NiftiSpec s{.version = version, .type = type, .datatype = code, .slope = 2.0, .intercept = -10.0};
      const auto path = write_nifti(dir, "slope" + std::to_string(version) + std::to_string(code), s);
      test::expect_pattern(read_volume(path.string()), type, 0, 2.0, -10.0);
      EXPECT_EQ(read_volume_info(path.string()).rescale_slope, 2.0);
    }
}

// Interop (nibabel resampled_anat_moved.nii): ITK's nifti1_io turns NaN voxels into 0, so
// float NIfTI-1 is decoded by focal; NaN stays NaN (transparent, outside the range). A
// NaN scl_slope means "no scaling", as 0 does (nifti1_io, nibabel).
TEST(NiftiReader, KeepsNaNVoxelsWithSclSlopeNaNOrZero) {
  const auto dir = test::temp_dir("nifti_nan");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int version : {1, 2})
    for (Endian endian : {Endian::little, Endian::big})
      for (double slope : {0.0, nan}) {
        const std::string name = "nan" + std::to_string(version) + std::string(to_string(endian)) +
                                 (std::isnan(slope) ? "slope_nan" : "slope0");
        SCOPED_TRACE(name);
        NiftiSpec s{.version = version,
                    .type = VoxelType::float32,
                    .datatype = 16,
                    .endian = endian,
                    .slope = slope,
                    .intercept = nan};
        const auto path = write_nifti(dir, name, s);
        // Voxels 0 and 7 = (2,1,0) become NaN.
        std::ifstream in(path, std::ios::binary);
        std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), {});
        in.close();
        const std::size_t offset = version == 1 ? 352 : 544;
        for (std::size_t voxel : {0, 7}) {
          unsigned char b[4];
          const float value = std::numeric_limits<float>::quiet_NaN();
          std::memcpy(b, &value, 4);
          if ((endian == Endian::little) != (std::endian::native == std::endian::little)) std::reverse(b, b + 4);
          std::memcpy(bytes.data() + offset + 4 * voxel, b, 4);
        }
        test::write_file(path, bytes);
        const Volume v = read_volume(path.string());
        EXPECT_EQ(v.geometry.voxel_count(), 60u);
        EXPECT_TRUE(std::isnan(v.at(0, 0, 0)));
        EXPECT_TRUE(std::isnan(v.at(2, 1, 0)));
        EXPECT_FLOAT_EQ(v.at(1, 0, 0), static_cast<float>(test::pattern_value(1, 0, 0, VoxelType::float32)));
        EXPECT_FLOAT_EQ(v.at(4, 3, 2), static_cast<float>(test::pattern_value(4, 3, 2, VoxelType::float32)));
        EXPECT_TRUE(std::isfinite(v.range.min) && std::isfinite(v.range.max));
        EXPECT_EQ(read_volume_info(path.string()).rescale_slope, 1.0);
      }
}

TEST(NiftiReader, RejectsNonFiniteSclInterWithASlope) {
  NiftiSpec s{
      .type = VoxelType::float32, .datatype = 16, .slope = 2.0, .intercept = std::numeric_limits<double>::infinity()};
  const auto path = write_nifti(test::temp_dir("nifti_nan"), "inter_inf", s);
  test::expect_error([&] { read_volume_info(path.string()); }, "inter_inf.nii:scl_inter: not finite with scl_slope 2");
}

TEST(NiftiReader, UsesSformInFileSpace) {
  // i along +y (2 mm), j along −x (0.5 mm), k along z (3 mm), as written in the file (RAS).
  NiftiSpec s{.pixdim = {2, 0.5, 3}, .sform_code = 1, .srow = {{{0, -0.5, 0, 10}, {2, 0, 0, -20}, {0, 0, 3, 5}}}};
  for (int version : {1, 2}) {
    s.version = version;
    const Volume v = read_volume(write_nifti(test::temp_dir("nifti"), "sform", s).string());
    EXPECT_EQ(v.geometry.spacing, glm::dvec3(2.0, 0.5, 3.0));
    EXPECT_EQ(v.geometry.direction[0], glm::dvec3(0, 1, 0));
    EXPECT_EQ(v.geometry.direction[1], glm::dvec3(-1, 0, 0));
    EXPECT_EQ(v.geometry.origin, glm::dvec3(10, -20, 5));
    EXPECT_EQ(v.geometry.index_to_world({1, 2, 1}), glm::dvec3(10 - 1, -20 + 2, 8));
  }
}

TEST(NiftiReader, UsesQformWithQfac) {
  // Quaternion (0,0,sin 45°): 90° about z, so i → +y and j → −x; qfac −1 flips k.
  const double h = std::sqrt(0.5);
  NiftiSpec s{.pixdim = {1.5, 2, 2.5}, .qfac = -1, .qform_code = 1, .quatern = {0, 0, h}, .qoffset = {1, 2, 3}};
  const Volume v = read_volume(write_nifti(test::temp_dir("nifti"), "qform", s).string());
  EXPECT_EQ(v.geometry.spacing, glm::dvec3(1.5, 2, 2.5));
  EXPECT_LT(glm::distance(v.geometry.direction[0], glm::dvec3(0, 1, 0)), 1e-6);
  EXPECT_LT(glm::distance(v.geometry.direction[1], glm::dvec3(-1, 0, 0)), 1e-6);
  EXPECT_LT(glm::distance(v.geometry.direction[2], glm::dvec3(0, 0, -1)), 1e-6);
  EXPECT_LT(glm::distance(v.geometry.origin, glm::dvec3(1, 2, 3)), 1e-6);
}

TEST(NiftiReader, KeepsFileRasWhereItkReportsLps) {
  // ITK writes LPS geometry as RAS in the file: focal must see x and y negated.
  const auto path = test::temp_dir("nifti") / "itk.nii.gz";
  auto io = itk::NiftiImageIO::New();
  io->SetNumberOfDimensions(3);
  const glm::ivec3 dims{4, 3, 2};
  const double lps_dir[3][3] = {{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}; // columns
  for (int a = 0; a < 3; ++a) {
    io->SetDimensions(a, dims[a]);
    io->SetSpacing(a, 1.0 + a);
    io->SetOrigin(a, 10.0 * (a + 1));
    io->SetDirection(a, std::vector<double>(lps_dir[a], lps_dir[a] + 3));
  }
  io->SetComponentType(itk::IOComponentEnum::SHORT);
  io->SetPixelType(itk::IOPixelEnum::SCALAR);
  io->SetNumberOfComponents(1);
  io->SetFileName(path.string());
  itk::ImageIORegion region(3);
  for (int a = 0; a < 3; ++a) region.SetSize(a, dims[a]);
  io->SetIORegion(region);
  const auto bytes = test::pattern_bytes(dims, VoxelType::int16,
                                         (std::endian::native == std::endian::little ? Endian::little : Endian::big));
  io->WriteImageInformation();
  io->Write(bytes.data());
  const Volume v = read_volume(path.string());
  test::expect_pattern(v, VoxelType::int16);
  EXPECT_EQ(v.geometry.spacing, glm::dvec3(1, 2, 3));
  EXPECT_LT(glm::distance(v.geometry.origin, glm::dvec3(-10, -20, 30)), 1e-5);
  EXPECT_LT(glm::distance(v.geometry.direction[0], glm::dvec3(0, -1, 0)), 1e-6);
  EXPECT_LT(glm::distance(v.geometry.direction[1], glm::dvec3(1, 0, 0)), 1e-6);
  EXPECT_LT(glm::distance(v.geometry.direction[2], glm::dvec3(0, 0, 1)), 1e-6);
}

TEST(NiftiReader, RejectsZeroDimension) {
  test::expect_error(
      [&] {
        read_volume(write_nifti(test::temp_dir("nifti"), "zero", {.dims = {4, 0, 2}}).string());
      },
      "zero.nii:dim: dimension 1 is 0 (expected > 0)");
}

TEST(NiftiReader, RejectsNegativeDimension) {
  test::expect_error(
      [&] {
        read_volume(write_nifti(test::temp_dir("nifti"), "neg", {.dims = {4, 2, -1}}).string());
      },
      "dimension 2 is -1");
}

TEST(NiftiReader, RejectsTruncatedData) {
  test::expect_error([&] { read_volume(write_nifti(test::temp_dir("nifti"), "cut", {.truncate = 3}).string()); },
                     "truncated data");
}

TEST(NiftiReader, RejectsTruncatedGzipData) {
  test::expect_error(
      [&] {
        read_volume(write_nifti(test::temp_dir("nifti"), "cutgz", {.dims = {30, 30, 30}, .gzip = true, .truncate = 3})
                        .string());
      },
      "truncated compressed data");
}

TEST(NiftiReader, RejectsCorruptGzip) {
  const auto path = write_nifti(test::temp_dir("nifti"), "bad", {.dims = {30, 30, 30}, .gzip = true});
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(200);
  f.write("not deflate data at all", 23);
  f.close();
  test::expect_error([&] { read_volume(path.string()); }, "corrupt");
}

TEST(NiftiReader, RejectsUnknownDatatype) {
  test::expect_error([&] { read_volume(write_nifti(test::temp_dir("nifti"), "cplx", {.datatype = 32}).string()); },
                     "datatype: 32 is not supported");
}

TEST(NiftiReader, RejectsNonPositivePixdim) {
  test::expect_error(
      [&] {
        read_volume(write_nifti(test::temp_dir("nifti"), "pd", {.pixdim = {1, 0, 1}}).string());
      },
      "pixdim: spacing of axis 1 is 0");
}

TEST(NiftiReader, RejectsNaNPixdim) {
  test::expect_error(
      [&] {
        read_volume(write_nifti(test::temp_dir("nifti"), "pdnan", {.pixdim = {1, 1, std::nan("")}}).string());
      },
      "spacing of axis 2 is nan");
}

// fuzz_nifti: ITK's NiftiImageIO takes the SVD of the sform/qform in single precision and
// never returns when a value overflows there (an sform offset of 3e38 is finite in float).
// read_volume_info does not reach ITK, so without the check this test fails instead of hanging.
TEST(NiftiReader, RejectsHugeSformValuesBeforeItk) {
  for (int version : {1, 2}) {
    SCOPED_TRACE(version);
    NiftiSpec s{.version = version, .sform_code = 1};
    s.srow[2][3] = 3e38;
    test::expect_error([&] { read_volume_info(write_nifti(test::temp_dir("nifti"), "hugesrow", s).string()); },
                       "hugesrow.nii:srow_z: srow_z[3] = 3e+38 (expected a finite value with magnitude <= 1e9)");
  }
}

TEST(NiftiReader, RejectsHugeQformAndPixdimValues) {
  test::expect_error(
      [&] {
        read_volume_info(
            write_nifti(test::temp_dir("nifti"), "hugeq", {.qform_code = 1, .qoffset = {0, -2e38, 0}}).string());
      },
      "hugeq.nii:qoffset_y: qoffset_y = -2e+38");
  // pixdim enters nifti1_io's qform matrix even when the sform is used.
  test::expect_error(
      [&] {
        read_volume_info(
            write_nifti(test::temp_dir("nifti"), "hugepd", {.pixdim = {1, 1e30, 1}, .sform_code = 1}).string());
      },
      "hugepd.nii:pixdim: pixdim[2] = 1e+30");
}

TEST(NiftiReader, RejectsUnknownXformCode) {
  test::expect_error(
      [&] { read_volume_info(write_nifti(test::temp_dir("nifti"), "code", {.qform_code = 8224}).string()); },
      "code.nii:qform_code: 8224 (expected 0..5");
  test::expect_error(
      [&] { read_volume_info(write_nifti(test::temp_dir("nifti"), "code", {.sform_code = -1}).string()); },
      "code.nii:sform_code: -1 (expected 0..5");
}

TEST(NiftiReader, RejectsMissingImageFile) {
  const auto hdr = write_nifti(test::temp_dir("nifti"), "lonely", {.pair = true});
  std::filesystem::remove(std::filesystem::path(hdr).replace_extension(".img"));
  test::expect_error([&] { read_volume(hdr.string()); }, "lonely.img not found");
}

TEST(NiftiReader, RejectsBadSizeofHdr) {
  const auto path = test::temp_dir("nifti") / "junk.nii";
  test::write_file(path, std::string(400, 'x'));
  test::expect_error([&] { read_volume(path.string()); }, "sizeof_hdr");
}

TEST(NiftiReader, RejectsOverMemoryLimit) {
  ReadOptions options;
  options.max_memory = 100;
  test::expect_error<ResourceLimitError>(
      [&] { read_volume(write_nifti(test::temp_dir("nifti"), "mem", {}).string(), options); }, "--max-memory");
}

} // namespace
} // namespace focal

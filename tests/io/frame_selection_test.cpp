// Frame selection, the same for every format with frames (4D MetaImage, 4D NIfTI-1 and -2,
// raw time series): read_volume_info counts the frames, ReadOptions::frame picks one, and a
// frame past the end names the range.
#include <functional>
#include <ostream>

#include "io/metaimage_files.h"
#include "io/nifti_files.h"
#include "io/volume_files.h"
#include "support/test_data.h"

namespace focal {
namespace {

/// A format with frames: a writer of a 3-frame file of the test pattern in `type`.
struct FramedFormat {
  const char* name;
  VoxelType type;
  std::function<std::filesystem::path(const std::filesystem::path& dir)> write;
};

void PrintTo(const FramedFormat& format, std::ostream* out) { *out << format.name; }

const FramedFormat k_formats[] = {
    {"MetaImage", VoxelType::float32,
     [](const std::filesystem::path& dir) {
       return test::write_itk(dir / "t.mha", {.frames = 3, .type = VoxelType::float32});
     }},
    {"NIfTI1", VoxelType::int16,
     [](const std::filesystem::path& dir) {
       return test::write_nifti(dir, "t1", {.version = 1, .frames = 3, .gzip = true});
     }},
    {"NIfTI2", VoxelType::int16,
     [](const std::filesystem::path& dir) {
       return test::write_nifti(dir, "t2", {.version = 2, .frames = 3, .gzip = true});
     }},
    {"raw", VoxelType::uint8,
     [](const std::filesystem::path& dir) {
       const auto path = dir / "series_4x3x2_uint8.raw";
       test::write_file(path, test::pattern_bytes({4, 3, 2}, VoxelType::uint8, Endian::little, 3));
       return path;
     }},
};

class FrameSelection : public testing::TestWithParam<FramedFormat> {};

TEST_P(FrameSelection, ReadsEachFrameAndRejectsOneOutOfRange) {
  const FramedFormat& format = GetParam();
  const std::string path = format.write(test::temp_dir(std::string("frames-") + format.name)).string();
  EXPECT_EQ(read_volume_info(path).frame_count, 3);
  ReadOptions options;
  for (int frame = 0; frame < 3; ++frame) {
    SCOPED_TRACE(frame);
    options.frame = frame;
    const Volume v = read_volume(path, options);
    EXPECT_EQ(v.frame, frame);
    EXPECT_EQ(v.frame_count, 3);
    test::expect_pattern(v, format.type, frame);
  }
  options.frame = 3;
  test::expect_error([&] { read_volume(path, options); }, "frame 3 is out of range (the file has 3 frames: 0..2)");
  options.frame = -1;
  test::expect_error([&] { read_volume(path, options); }, "frame -1 is out of range");
}

INSTANTIATE_TEST_SUITE_P(Formats, FrameSelection, testing::ValuesIn(k_formats),
                         [](const testing::TestParamInfo<FramedFormat>& param) { return param.param.name; });

} // namespace
} // namespace focal

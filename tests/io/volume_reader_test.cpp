// The dispatcher and shared limits: format detection, unknown files, the default memory
// cap, and the size helpers every reader uses.
#include <focal/io/memory_limits.h>
#include <focal/io/volume_format.h>
#include <focal/io/volume_reader.h>

#include <unistd.h>

#include "io/volume_files.h"
#include "support/test_data.h"

namespace focal {
namespace {

TEST(VolumeReader, DefaultMemoryLimitIsHalfThePhysicalRam) {
  const double ram = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  EXPECT_NEAR(static_cast<double>(default_max_memory()), ram / 2, ram * 0.01);
}

TEST(VolumeReader, RejectsMissingPath) {
  test::expect_error([] { read_volume("/nonexistent/volume.nrrd"); }, "/nonexistent/volume.nrrd: file not found");
}

TEST(VolumeReader, RejectsUnknownFormat) {
  const auto path = test::temp_dir("dispatch") / "notes.txt";
  test::write_file(path, std::string("hello"));
  test::expect_error([&] { read_volume(path.string()); }, "unknown volume format");
}

TEST(VolumeReader, DetectsNrrdByMagicWithoutExtension) {
  const auto path = test::temp_dir("dispatch") / "volume";
  test::write_file(path, std::string("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n") +
                             std::string(8, '\x07'));
  const Volume v = read_volume(path.string());
  EXPECT_EQ(v.format, "NRRD");
  EXPECT_EQ(v.range.max, 7.0);
}

TEST(VolumeFormats, EachFormatHasEntryPointsAndExtensionsOfItsOwn) {
  const auto formats = detail::volume_formats();
  for (const detail::VolumeFormat& format : formats) {
    SCOPED_TRACE(std::string(format.name));
    EXPECT_TRUE(format.read_info && format.read);
    EXPECT_FALSE(format.extensions.empty());
    for (const std::string_view extension : format.extensions) {
      EXPECT_TRUE(extension.starts_with('.')) << extension;
      for (const detail::VolumeFormat& other : formats)
        for (const std::string_view other_extension : other.extensions)
          if (&other != &format) {
            EXPECT_FALSE(extension.ends_with(other_extension)) << extension;
          }
    }
  }
}

TEST(VolumeFormats, DetectsEachFormatByExtensionAndFolders) {
  const auto dir = test::temp_dir("dispatch");
  for (const detail::VolumeFormat& format : detail::volume_formats())
    for (const std::string_view extension : format.extensions) {
      const auto path = dir / ("Volume" + std::string(extension));
      test::write_file(path, std::string("x"));
      EXPECT_EQ(detail::detect_volume_format(path.string(), {}).name, format.name) << extension;
    }
  EXPECT_EQ(detail::detect_volume_format(dir.string(), {}).name, "DICOM");
  ReadOptions raw;
  raw.raw = RawLayout{};
  EXPECT_EQ(detail::detect_volume_format((dir / "Volume.nrrd").string(), raw).name, "raw");
}

TEST(MemoryLimits, CheckedMultiplicationRejectsOverflow) {
  EXPECT_EQ(detail::checked_mul(1u << 20, 1u << 20, "f", "sizes", "bytes"), std::size_t{1} << 40);
  test::expect_error([] { detail::checked_mul(std::size_t{1} << 40, std::size_t{1} << 40, "f", "sizes", "bytes"); },
                     "f:sizes: bytes overflows");
}

TEST(MemoryLimits, LimitErrorNamesSizeLimitAndOption) {
  ReadOptions options;
  options.max_memory = 1000;
  test::expect_error<ResourceLimitError>([&] { detail::check_memory(5000, options, "v.nrrd"); },
                                         "v.nrrd: reading the voxels needs 5.0 KB (5000 bytes), more than the memory "
                                         "limit of 1.0 KB (1000 bytes) (raise it with --max-memory BYTES)");
  EXPECT_NO_THROW(detail::check_memory(1000, options, "v.nrrd"));
}

} // namespace
} // namespace focal

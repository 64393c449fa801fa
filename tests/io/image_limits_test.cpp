// Image reading limits (docs/volume-io.md "Limits"): at most 2^28 pixels, and no more
// pixels than the file's bytes can hold (8 · 1032 per byte), both checked before the
// pixels are allocated. Only headers are written: a real 2^28-pixel image is 1 GiB.
#include <zlib.h>

#include <ImfChannelList.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <focal/io/image_io.h>

#include "io/volume_files.h"
#include "support/test_data.h"

namespace focal {

namespace {

void put_be32(std::vector<unsigned char>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<unsigned char>(v >> shift));
}

void put_chunk(std::vector<unsigned char>& out, const char* type, const std::vector<unsigned char>& data) {
  put_be32(out, static_cast<std::uint32_t>(data.size()));
  std::vector<unsigned char> body(type, type + 4);
  body.insert(body.end(), data.begin(), data.end());
  out.insert(out.end(), body.begin(), body.end());
  put_be32(out, static_cast<std::uint32_t>(crc32(0, body.data(), static_cast<uInt>(body.size()))));
}

/// A PNG whose IHDR claims width × height 8-bit grey pixels, with a token IDAT.
std::string png_claiming(const std::filesystem::path& dir, std::uint32_t width, std::uint32_t height) {
  std::vector<unsigned char> png{0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<unsigned char> ihdr;
  put_be32(ihdr, width);
  put_be32(ihdr, height);
  ihdr.insert(ihdr.end(), {8, 0, 0, 0, 0}); // 8-bit grey, deflate, no filter, no interlace
  put_chunk(png, "IHDR", ihdr);
  put_chunk(png, "IDAT", test::gzip({0, 0, 0, 0}));
  put_chunk(png, "IEND", {});
  const auto path = dir / ("claims_" + std::to_string(width) + "x" + std::to_string(height) + ".png");
  test::write_file(path, png);
  return path.string();
}

/// An EXR whose header claims 16384 × height half pixels, written without pixels: with ZIP
/// compression (OpenEXR's default, 16 lines a block) its line-offset table is 8 KB, far
/// below what 2^28 pixels need (32 KB at 8 · 1032 pixels a byte).
std::string exr_claiming(const std::filesystem::path& dir, int height) {
  const auto path = dir / ("claims_16384x" + std::to_string(height) + ".exr");
  Imf::Header header(16384, height);
  header.channels().insert("Y", Imf::Channel(Imf::HALF));
  { Imf::OutputFile file(path.c_str(), header); }
  return path.string();
}

} // namespace

TEST(ImageLimits, PngOverThePixelLimitIsAResourceLimit) {
  const auto dir = test::temp_dir("image_limits_png");
  test::expect_error<ResourceLimitError>([&] { read_image(png_claiming(dir, 16384, 16385)); }, "exceeds the limit");
}

TEST(ImageLimits, PngAtThePixelLimitStillNeedsTheBytes) {
  // 2^28 pixels pass the cap and are then refused by the bytes-available check, not allocated.
  const auto dir = test::temp_dir("image_limits_png");
  try {
    read_image(png_claiming(dir, 16384, 16384));
    ADD_FAILURE() << "a 2^28-pixel claim in a 60-byte file was read";
  } catch (const ResourceLimitError& e) {
    ADD_FAILURE() << "the pixel cap refused an image at the cap: " << e.what();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated image"), std::string::npos) << e.what();
  }
}

TEST(ImageLimits, SmallPngClaimWithinTheBytesIsReadUntilTheDataEnds) {
  // 8 × 8 pixels in ~70 bytes passes both checks; libpng then finds the IDAT too short.
  const auto dir = test::temp_dir("image_limits_png");
  test::expect_error([&] { read_image(png_claiming(dir, 8, 8)); }, "PNG");
}

TEST(ImageLimits, ExrOverThePixelLimitIsAResourceLimit) {
  const auto dir = test::temp_dir("image_limits_exr");
  test::expect_error<ResourceLimitError>([&] { read_image(exr_claiming(dir, 16385)); }, "exceeds the limit");
}

TEST(ImageLimits, ExrAtThePixelLimitStillNeedsTheBytes) {
  const auto dir = test::temp_dir("image_limits_exr");
  test::expect_error([&] { read_image(exr_claiming(dir, 16384)); }, "truncated image");
}

} // namespace focal

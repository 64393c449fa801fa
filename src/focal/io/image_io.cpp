#include <focal/io/image_io.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include <unistd.h>

#include <Iex.h>
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <fmt/format.h>
#include <png.h>

#include <focal/core/error.h>
#include <focal/io/io_helpers.h>

namespace focal {
namespace {

namespace fs = std::filesystem;

static_assert(sizeof(glm::vec4) == 4 * sizeof(float), "Image pixels must be 4 packed floats (EXR slices)");

/// Largest image read or written: 2^28 pixels (4 GiB of float RGBA).
constexpr std::uint64_t max_pixels = std::uint64_t{1} << 28;

std::string lower_extension(const std::string& path) { return detail::to_lower(fs::path(path).extension().string()); }

void check_size(const std::string& path, std::uint64_t width, std::uint64_t height) {
  if (width == 0 || height == 0) throw InputError(path, fmt::format("empty image ({}x{})", width, height));
  std::uint64_t pixels = 0;
  if (__builtin_mul_overflow(width, height, &pixels) || pixels > max_pixels)
    throw ResourceLimitError(
        path, fmt::format("image of {}x{} pixels exceeds the limit of {} pixels", width, height, max_pixels));
}

/// Bytes available: PNG and EXR store at least 1/8 byte per pixel before compression (1-bit
/// grey PNG; an EXR half channel is 2 bytes, subsampled at most 2×2 here), and no codec of
/// either (deflate, RLE, PIZ, B44, ...) expands more than ~1032:1, so a header claiming more
/// than 8 · 1032 pixels per file byte is lying or truncated. Checked before allocating.
void check_compressed_bytes(const std::string& path, std::uint64_t pixels) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(path, fmt::format("cannot read the file size: {}", ec.message()));
  constexpr std::uint64_t max_pixels_per_byte = 8 * 1032;
  if (pixels / max_pixels_per_byte > size)
    throw InputError(
        path, fmt::format("truncated image: the header claims {} pixels but the file has only {} bytes", pixels, size));
}

/// Writes through `write_to(temp_path)` to a temporary file beside `path`, then renames it
/// over `path`; on any failure the temporary is removed and the error propagates, so a
/// reader never sees a half-written image.
template <class WriteTo> void write_atomically(const std::string& path, WriteTo&& write_to) {
  const fs::path target(path);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::exists(folder, ec)) throw InputError(path, fmt::format("folder \"{}\" does not exist", folder.string()));
  if (!fs::is_directory(folder, ec)) throw InputError(path, fmt::format("\"{}\" is not a folder", folder.string()));
  if (fs::is_directory(target, ec)) throw InputError(path, "is a folder, not a file");

  static std::atomic<unsigned> counter{0};
  const fs::path temp =
      folder / fmt::format(".{}.tmp-{}-{}", target.filename().string(), ::getpid(), counter.fetch_add(1));
  try {
    write_to(temp.string());
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
  fs::rename(temp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw InputError(path, fmt::format("cannot replace the file: {}", ec.message()));
  }
}

/// libpng's simplified API (png_image_*) does its setjmp/longjmp inside libpng and reports
/// failure as a return value plus png_image::message, so no longjmp crosses our C++ frames.
struct PngImage {
  png_image image{};
  PngImage() { image.version = PNG_IMAGE_VERSION; }
  ~PngImage() { png_image_free(&image); }
  PngImage(const PngImage&) = delete;
  PngImage& operator=(const PngImage&) = delete;
};

void write_png_to(const std::string& temp, const std::string& path, const Image8& bytes) {
  detail::File file = detail::open_file(temp, "wb");
  if (!file) throw InputError(path, fmt::format("cannot create a file in its folder: {}", std::strerror(errno)));
  PngImage png;
  png.image.width = static_cast<png_uint_32>(bytes.width);
  png.image.height = static_cast<png_uint_32>(bytes.height);
  png.image.format = PNG_FORMAT_RGBA; // 8-bit sRGB; libpng writes the sRGB (and gAMA) chunk
  if (!png_image_write_to_stdio(&png.image, file.get(), 0, bytes.data.data(), 0, nullptr))
    throw InputError(path, fmt::format("PNG write failed: {}", png.image.message));
  if (std::fclose(file.release()) != 0) throw InputError(path, fmt::format("write failed: {}", std::strerror(errno)));
}

Image read_png(const std::string& path) {
  PngImage png;
  if (!png_image_begin_read_from_file(&png.image, path.c_str()))
    throw InputError(path, fmt::format("not a readable PNG file: {}", png.image.message));
  check_size(path, png.image.width, png.image.height);
  check_compressed_bytes(path, std::uint64_t{png.image.width} * png.image.height);
  // Any PNG (grey, palette, 16-bit, other gamma) is converted by libpng to 8-bit sRGB RGBA
  // with straight alpha; files in sRGB already (ours) pass through unchanged.
  png.image.format = PNG_FORMAT_RGBA;
  std::vector<std::uint8_t> bytes(PNG_IMAGE_SIZE(png.image));
  if (!png_image_finish_read(&png.image, nullptr, bytes.data(), 0, nullptr))
    throw InputError(path, fmt::format("corrupt or truncated PNG file: {}", png.image.message));

  Image image(static_cast<int>(png.image.width), static_cast<int>(png.image.height));
  const std::uint8_t* src = bytes.data();
  for (glm::vec4& p : image.pixels) {
    const float a = static_cast<float>(src[3]) / 255.0f;
    p = glm::vec4(srgb8_to_linear(src[0]) * a, srgb8_to_linear(src[1]) * a, srgb8_to_linear(src[2]) * a, a);
    src += 4;
  }
  return image;
}

Imf::Slice float_slice(const Image& image, int channel, const Imath::Box2i& window, double fill = 0.0) {
  const float* base = &image.pixels.front()[0] + channel;
  return Imf::Slice::Make(Imf::FLOAT, base, window, sizeof(glm::vec4), sizeof(glm::vec4) * image.width, 1, 1, fill);
}

Image read_exr(const std::string& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    const std::int64_t width = std::int64_t{window.max.x} - window.min.x + 1;
    const std::int64_t height = std::int64_t{window.max.y} - window.min.y + 1;
    if (width <= 0 || height <= 0) throw InputError(path, "EXR data window is empty");
    check_size(path, static_cast<std::uint64_t>(width), static_cast<std::uint64_t>(height));
    check_compressed_bytes(path, static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height));

    Image image(static_cast<int>(width), static_cast<int>(height));
    const Imf::ChannelList& channels = file.header().channels();
    const bool has_rgb = channels.findChannel("R") || channels.findChannel("G") || channels.findChannel("B");
    const bool luminance_only = !has_rgb && channels.findChannel("Y");
    Imf::FrameBuffer frame;
    if (luminance_only) {
      frame.insert("Y", float_slice(image, 0, window));
    } else {
      frame.insert("R", float_slice(image, 0, window));
      frame.insert("G", float_slice(image, 1, window));
      frame.insert("B", float_slice(image, 2, window));
    }
    frame.insert("A", float_slice(image, 3, window, 1.0)); // absent alpha: opaque
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    if (luminance_only)
      for (glm::vec4& p : image.pixels) p.g = p.b = p.r;
    return image;
  } catch (const Iex::BaseExc& e) {
    throw InputError(path, fmt::format("not a readable EXR file: {}", e.what()));
  }
}

} // namespace

void write_png(const std::string& path, const Image& image) {
  check_size(path, static_cast<std::uint64_t>(std::max(image.width, 0)),
             static_cast<std::uint64_t>(std::max(image.height, 0)));
  const Image8 bytes = to_srgb8_rgba(image);
  write_atomically(path, [&](const std::string& temp) { write_png_to(temp, path, bytes); });
}

void write_exr(const std::string& path, const Image& image) {
  check_size(path, static_cast<std::uint64_t>(std::max(image.width, 0)),
             static_cast<std::uint64_t>(std::max(image.height, 0)));
  write_atomically(path, [&](const std::string& temp) {
    try {
      Imf::Header header(image.width, image.height); // ZIP compression, lossless
      for (const char* name : {"R", "G", "B", "A"}) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
      const Imath::Box2i window = header.dataWindow();
      Imf::FrameBuffer frame;
      frame.insert("R", float_slice(image, 0, window));
      frame.insert("G", float_slice(image, 1, window));
      frame.insert("B", float_slice(image, 2, window));
      frame.insert("A", float_slice(image, 3, window));
      Imf::OutputFile file(temp.c_str(), header);
      file.setFrameBuffer(frame);
      file.writePixels(image.height);
    } catch (const Iex::BaseExc& e) {
      throw InputError(path, fmt::format("EXR write failed: {}", e.what()));
    }
  });
}

void write_image(const std::string& path, const Image& image) {
  const std::string ext = lower_extension(path);
  if (ext == ".png") return write_png(path, image);
  if (ext == ".exr") return write_exr(path, image);
  throw InputError(path, fmt::format("unknown image extension \"{}\" (expected .png or .exr)", ext));
}

Image read_image(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext != ".png" && ext != ".exr")
    throw InputError(path, fmt::format("unknown image extension \"{}\" (expected .png or .exr)", ext));
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "file does not exist");
  if (!fs::is_regular_file(path, ec)) throw InputError(path, "is not a regular file");
  return ext == ".png" ? read_png(path) : read_exr(path);
}

} // namespace focal

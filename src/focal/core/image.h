#pragma once
// Image buffers: linear, premultiplied RGBA in 32-bit float (docs/design.md §1).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace focal {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<glm::vec4> pixels; ///< row-major, top row first

  Image() = default;
  Image(int w, int h, glm::vec4 fill = glm::vec4(0.0f));

  glm::vec4& at(int x, int y) { return pixels[static_cast<std::size_t>(y) * width + x]; }
  const glm::vec4& at(int x, int y) const { return pixels[static_cast<std::size_t>(y) * width + x]; }
  bool empty() const { return pixels.empty(); }
};

/// Composites a premultiplied image over an opaque or transparent background colour
/// (straight RGBA), returning premultiplied RGBA.
Image composite_over(const Image& image, glm::vec4 background);

/// Linear → sRGB transfer function for one channel (IEC 61966-2-1), input clamped to [0,1].
float linear_to_srgb(float v);
/// sRGB → linear for one channel.
float srgb_to_linear(float v);

/// The one 8-bit quantisation of the project (PNG writer, metrics): the 8-bit sRGB code
/// round(255 · linear_to_srgb(v)) of a linear channel value, clamped to [0,1].
std::uint8_t linear_to_srgb8(float v);
/// Linear value of an 8-bit sRGB code (exact inverse: linear_to_srgb8(srgb8_to_linear(c)) == c).
float srgb8_to_linear(std::uint8_t code);

/// An 8-bit image, `channels` interleaved bytes per pixel, row-major, top row first.
struct Image8 {
  int width = 0;
  int height = 0;
  int channels = 4;
  std::vector<std::uint8_t> data;
};

/// Straight-alpha 8-bit sRGB RGBA, as PNG stores it: colour un-premultiplied, then
/// linear_to_srgb8; alpha quantised linearly. Pixels with alpha 0 become (0,0,0,0).
Image8 to_srgb8_rgba(const Image& image);
/// 8-bit sRGB RGB of the premultiplied colour, i.e. of the image composited over black
/// (for a finished, opaque image this is exactly what the PNG stores); alpha is dropped.
Image8 to_srgb8_rgb(const Image& image);

} // namespace focal

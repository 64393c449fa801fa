#pragma once
// Image buffers: linear, premultiplied RGBA in 32-bit float (DESIGN §1).
#include <cstddef>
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

} // namespace focal

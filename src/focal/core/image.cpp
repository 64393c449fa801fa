#include <focal/core/image.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace focal {

Image::Image(int w, int h, glm::vec4 fill)
    : width(w), height(h), pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill) {}

Image composite_over(const Image& image, glm::vec4 background) {
  Image out = image;
  const glm::vec4 bg(glm::vec3(background) * background.a, background.a); // premultiply
  for (auto& p : out.pixels) p = p + (1.0f - p.a) * bg;
  return out;
}

float linear_to_srgb(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

float srgb_to_linear(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

std::uint8_t linear_to_srgb8(float v) {
  if (!(v > 0.0f)) return 0; // also NaN
  return static_cast<std::uint8_t>(std::lround(255.0f * linear_to_srgb(v)));
}

float srgb8_to_linear(std::uint8_t code) {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) t[i] = srgb_to_linear(static_cast<float>(i) / 255.0f);
    return t;
  }();
  return table[code];
}

namespace {

std::uint8_t quantise_unit(float v) {
  if (!(v > 0.0f)) return 0;
  return static_cast<std::uint8_t>(std::lround(255.0f * std::min(v, 1.0f)));
}

} // namespace

Image8 to_srgb8_rgba(const Image& image) {
  Image8 out{image.width, image.height, 4, std::vector<std::uint8_t>(image.pixels.size() * 4)};
  std::uint8_t* dst = out.data.data();
  for (const glm::vec4& p : image.pixels) {
    const std::uint8_t a = quantise_unit(p.a);
    const glm::vec3 rgb = a > 0 ? glm::vec3(p) / std::min(p.a, 1.0f) : glm::vec3(0.0f);
    dst[0] = a > 0 ? linear_to_srgb8(rgb.r) : 0;
    dst[1] = a > 0 ? linear_to_srgb8(rgb.g) : 0;
    dst[2] = a > 0 ? linear_to_srgb8(rgb.b) : 0;
    dst[3] = a;
    dst += 4;
  }
  return out;
}

Image8 to_srgb8_rgb(const Image& image) {
  Image8 out{image.width, image.height, 3, std::vector<std::uint8_t>(image.pixels.size() * 3)};
  std::uint8_t* dst = out.data.data();
  for (const glm::vec4& p : image.pixels) {
    dst[0] = linear_to_srgb8(p.r);
    dst[1] = linear_to_srgb8(p.g);
    dst[2] = linear_to_srgb8(p.b);
    dst += 3;
  }
  return out;
}

} // namespace focal

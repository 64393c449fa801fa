#include <focal/core/image.h>

#include <algorithm>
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

} // namespace focal

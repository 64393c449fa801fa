#include <focal/frame/post_process.h>

#include <glm/common.hpp>

namespace focal {

namespace {
glm::vec3 tonemap(glm::vec3 c, Tonemap op) {
  switch (op) {
  case Tonemap::none: return c;
  case Tonemap::reinhard: return c / (glm::vec3(1.0f) + c);
  case Tonemap::aces: { // Narkowicz 2015 fit of the ACES filmic curve
    const glm::vec3 num = c * (2.51f * c + 0.03f);
    const glm::vec3 den = c * (2.43f * c + 0.59f) + 0.14f;
    return glm::clamp(num / den, 0.0f, 1.0f);
  }
  }
  return c;
}
} // namespace

Image finish_image(const Image& rendered, const RenderSettings& settings) {
  Image out = composite_over(rendered, settings.background);
  if (settings.tonemap == Tonemap::none && settings.exposure == 1.0f) return out;
  for (auto& p : out.pixels) {
    const glm::vec3 c = tonemap(glm::vec3(p) * settings.exposure, settings.tonemap);
    p = glm::vec4(c, p.a);
  }
  return out;
}

} // namespace focal

#include "image_layout.h"

#include <algorithm>

namespace focal::view {

void ImageLayout::set_area(glm::dvec2 display, double panel_width) {
  area_origin = {0.0, 0.0};
  area_size = {std::max(1.0, display.x - panel_width), std::max(1.0, display.y)};
}

glm::ivec2 ImageLayout::area_pixels(glm::dvec2 framebuffer_scale) const {
  return {std::max(16, static_cast<int>(area_size.x * framebuffer_scale.x)),
          std::max(16, static_cast<int>(area_size.y * framebuffer_scale.y))};
}

void ImageLayout::fit(int w, int h) {
  const double s = std::min(area_size.x / w, area_size.y / h);
  rect.size = {w * s, h * s};
  rect.origin = area_origin + 0.5 * (area_size - rect.size);
}

bool ImageLayout::in_area(glm::dvec2 window) const {
  const glm::dvec2 rel = window - area_origin;
  return rel.x >= 0 && rel.y >= 0 && rel.x < area_size.x && rel.y < area_size.y;
}

} // namespace focal::view

#include <focal/frame/chromatic.h>

#include <algorithm>
#include <cmath>

#include <focal/core/check.h>

namespace focal {

void scale_channel(const Image& src, Image& dst, int channel, double scale, glm::dvec2 centre) {
  FOCAL_CHECK(dst.width == src.width && dst.height == src.height && scale > 0.0);
  const int w = src.width, h = src.height;
  for (int y = 0; y < h; ++y) {
    // pixel centres at +0.5; the sample's position in pixel indices
    const double sy = centre.y + (y + 0.5 - centre.y) / scale - 0.5;
    const double fy = std::floor(sy);
    const auto ty = static_cast<float>(sy - fy);
    const int y0 = std::clamp(static_cast<int>(fy), 0, h - 1), y1 = std::clamp(static_cast<int>(fy) + 1, 0, h - 1);
    for (int x = 0; x < w; ++x) {
      const double sx = centre.x + (x + 0.5 - centre.x) / scale - 0.5;
      const double fx = std::floor(sx);
      const auto tx = static_cast<float>(sx - fx);
      const int x0 = std::clamp(static_cast<int>(fx), 0, w - 1), x1 = std::clamp(static_cast<int>(fx) + 1, 0, w - 1);
      const float a = src.at(x0, y0)[channel] + tx * (src.at(x1, y0)[channel] - src.at(x0, y0)[channel]);
      const float b = src.at(x0, y1)[channel] + tx * (src.at(x1, y1)[channel] - src.at(x0, y1)[channel]);
      dst.at(x, y)[channel] = a + ty * (b - a);
    }
  }
}

} // namespace focal

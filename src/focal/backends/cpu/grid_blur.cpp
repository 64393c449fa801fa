#include <focal/backends/cpu/grid_blur.h>

#include <algorithm>
#include <cmath>

#include <focal/render/circle_of_confusion.h>

namespace focal::cpu {

BlurTaps make_blur_taps(double radius, int n) {
  BlurTaps taps;
  taps.inv_n = 1.0f / static_cast<float>(n);
  taps.reach_lo = 0;
  taps.reach_hi = 0;
  for (int i = 0; i < n; ++i) {
    const double o = radius * grid_factor(i, n);
    const double fl = std::floor(o);
    taps.offset.push_back(static_cast<int>(fl));
    taps.frac.push_back(static_cast<float>(o - fl));
    taps.reach_lo = std::min(taps.reach_lo, static_cast<int>(fl));
    taps.reach_hi = std::max(taps.reach_hi, static_cast<int>(fl) + 1);
  }
  return taps;
}

void blur_row_x(const Image& src, Image& dst, int y, int x0, int x1, const BlurTaps& taps) {
  const int last = src.width - 1;
  const glm::vec4* row = &src.pixels[static_cast<std::size_t>(y) * src.width];
  glm::vec4* out = &dst.pixels[static_cast<std::size_t>(y) * dst.width];
  const std::size_t n = taps.offset.size();
  for (int x = x0; x < x1; ++x) {
    glm::vec4 sum(0.0f);
    for (std::size_t i = 0; i < n; ++i) {
      const int xa0 = x + taps.offset[i];
      const int xa = std::clamp(xa0, 0, last);
      const int xb = std::clamp(xa0 + 1, 0, last);
      sum += row[xa] + taps.frac[i] * (row[xb] - row[xa]);
    }
    out[x] = sum * taps.inv_n;
  }
}

} // namespace focal::cpu

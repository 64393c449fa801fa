#pragma once
// The paper's incremental filter (DESIGN §4): the mean of n×n bilinear fetches of the
// previous buffer at offsets r·(g_i, g_j), clamp-to-edge. The grid and bilinear
// interpolation are both separable, so it is computed exactly as an x pass then a y pass
// of n linear taps each (4n fetches per pixel instead of 4n²).
#include <vector>

#include <focal/core/image.h>

namespace focal::cpu {

/// The n taps along one axis for grid radius r: tap i reads (1−frac)·p[x+offset] + frac·p[x+offset+1].
struct BlurTaps {
  std::vector<int> offset;
  std::vector<float> frac;
  float inv_n = 1.0f;
  int reach_lo = 0, reach_hi = 0; ///< smallest and largest pixel offset read
};

BlurTaps make_blur_taps(double radius, int n);

/// dst(x, y) = x-filtered src for x in [x0, x1) of row y.
void blur_row_x(const Image& src, Image& dst, int y, int x0, int x1, const BlurTaps& taps);

/// The y-filtered value of `src` (already x-filtered) at (x, y).
inline glm::vec4 blur_at_y(const Image& src, int x, int y, const BlurTaps& taps) {
  glm::vec4 sum(0.0f);
  const int last = src.height - 1;
  for (std::size_t i = 0; i < taps.offset.size(); ++i) {
    const int y0 = y + taps.offset[i];
    const int ya = y0 < 0 ? 0 : (y0 > last ? last : y0);
    const int yb = y0 + 1 < 0 ? 0 : (y0 + 1 > last ? last : y0 + 1);
    sum += src.at(x, ya) + taps.frac[i] * (src.at(x, yb) - src.at(x, ya));
  }
  return sum * taps.inv_n;
}

} // namespace focal::cpu

#pragma once
// The paper's incremental filter (DESIGN §4): the mean of n×n bilinear fetches of the
// previous buffer at offsets r·(g_i, g_j), clamp-to-edge. The grid and bilinear
// interpolation are both separable, so it is computed exactly as an x pass then a y pass
// of n linear taps each (4n fetches per pixel instead of 4n²). Both passes have a SIMD
// kernel (Highway, several pixels per vector, core/simd.h) beside the scalar code here.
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

/// How a slice's sample S goes onto the blurred buffer D (DESIGN §4).
enum class Over {
  sample_over_buffer, ///< back set: E' = S + (1 − α_S)·D
  buffer_over_sample  ///< front set: I' = D + (1 − α_D)·S
};

/// The y pass of row y over x in [x0, x1), composited with the slice's samples:
/// out[x] = D over/under S with D = blur_at_y(src, x, y), S = samples[x] (zero when
/// `samples` is nullptr). `samples` and `out` are indexed by x.
void blur_y_composite(const Image& src, int y, int x0, int x1, const BlurTaps& taps, const glm::vec4* samples,
                      Over over, glm::vec4* out);

} // namespace focal::cpu

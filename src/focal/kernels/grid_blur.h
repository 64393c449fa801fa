#pragma once
// The paper's incremental filter (docs/design.md §4): the mean of n×n bilinear fetches of the
// previous buffer at offsets r·(g_i, g_j), clamp-to-edge. The grid and bilinear
// interpolation are both separable, so it is computed exactly as an x pass then a y pass
// of n linear taps each (4n fetches per pixel instead of 4n²). Both passes have a SIMD
// kernel (Highway, several pixels per vector, kernels/simd.h) beside the scalar code here.
#include <algorithm>
#include <vector>

#include <focal/core/image.h>
#include <focal/kernels/blur_taps.h>

namespace focal::cpu {

/// dst[x] = the x-filtered row[x] for x in [x0, x1): `row` has `width` pixels, the taps clamp to it.
void blur_row_x(const glm::vec4* row, int width, glm::vec4* dst, int x0, int x1, const BlurTaps& taps);

/// dst(x, y) = x-filtered src for x in [x0, x1) of row y.
inline void blur_row_x(const Image& src, Image& dst, int y, int x0, int x1, const BlurTaps& taps) {
  const std::size_t row = static_cast<std::size_t>(y) * src.width;
  blur_row_x(&src.pixels[row], src.width, &dst.pixels[row], x0, x1, taps);
}

/// The x-filtered rows that the y pass of one row reads: tap i blends a[i] and b[i], the rows
/// y + offset_i and y + offset_i + 1 clamped to the image (pixels indexed by x).
struct TapRows {
  static constexpr int k_max_taps = 64; ///< ≥ k_max_grid
  const glm::vec4* a[k_max_taps];
  const glm::vec4* b[k_max_taps];
  int n = 0;
};

/// The tap rows of row y of an image `height` rows tall whose x-filtered row r is row_of(r).
template <class RowOf> TapRows tap_rows(int y, int height, const BlurTaps& taps, RowOf&& row_of) {
  TapRows rows;
  rows.n = std::min(static_cast<int>(taps.offset.size()), TapRows::k_max_taps);
  const int last = height - 1;
  for (int i = 0; i < rows.n; ++i) {
    const int y0 = y + taps.offset[i];
    rows.a[i] = row_of(std::clamp(y0, 0, last)), rows.b[i] = row_of(std::clamp(y0 + 1, 0, last));
  }
  return rows;
}

/// The y-filtered value at x of the rows `rows`.
inline glm::vec4 blur_at_y(const TapRows& rows, int x, const BlurTaps& taps) {
  glm::vec4 sum(0.0f);
  for (int i = 0; i < rows.n; ++i) sum += rows.a[i][x] + taps.frac[i] * (rows.b[i][x] - rows.a[i][x]);
  return sum * taps.inv_n;
}

/// How a slice's sample S goes onto the blurred buffer D (docs/design.md §4).
enum class Over {
  sample_over_buffer, ///< back set: E' = S + (1 − α_S)·D
  buffer_over_sample  ///< front set: I' = D + (1 − α_D)·S
};

/// The y pass of one row over x in [x0, x1), composited with the slice's samples:
/// out[x] = D over/under S with D = blur_at_y(rows, x), S = samples[x] (zero when `samples`
/// is nullptr). `samples` and `out` are indexed by x.
void blur_y_composite(const TapRows& rows, int x0, int x1, const BlurTaps& taps, const glm::vec4* samples, Over over,
                      glm::vec4* out);

/// out[i] = out[i] over/under samples[i] for i in [0, count): a slice without a blur, whose
/// D is the buffer itself.
void composite_span(const glm::vec4* samples, int count, Over over, glm::vec4* out);

/// The same for row y of `src` (already x-filtered).
inline void blur_y_composite(const Image& src, int y, int x0, int x1, const BlurTaps& taps, const glm::vec4* samples,
                             Over over, glm::vec4* out) {
  const TapRows rows =
      tap_rows(y, src.height, taps, [&](int r) { return &src.pixels[static_cast<std::size_t>(r) * src.width]; });
  blur_y_composite(rows, x0, x1, taps, samples, over, out);
}

} // namespace focal::cpu

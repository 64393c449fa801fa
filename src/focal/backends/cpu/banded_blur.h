#pragma once
// The grid blur's two passes over a buffer in place, fused with a per-row step, band by band:
// the DOF traversal's row loop for a slice that blurs (slice_compositor.cpp). Fusing keeps a
// band's x-filtered rows in the cache for its y pass, where a whole-buffer x pass into a
// frame-sized scratch buffer sent them out to L3 and back (docs/performance.md).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <focal/backends/cpu/grid_blur.h>
#include <focal/backends/cpu/pixel_rect.h>
#include <focal/core/image.h>
#include <focal/core/parallel.h>

namespace focal::cpu {

/// Rows per band (for_each_blurred_row): 32 rows of a 512-pixel frame's x-filtered rows are
/// 256 KiB, which stay in a core's L2 cache between the two passes.
inline constexpr int k_band_rows = 32;

/// Calls row(y, tap_rows) once for every row y in [rows.y0, rows.y1), in parallel bands of at
/// least `band_rows` rows, where tap_rows (a `const TapRows*`) holds the x-filtered rows of
/// `buffer` that row y's y pass reads, filtered over the pixels [active.x0, active.x1), or is
/// null where y is outside [active.y0, active.y1). Row y may overwrite buffer row y: every row
/// is x-filtered from the buffer as it was before the call. Each band filters its own rows into
/// a per-thread scratch just before its y pass; the rows around it that other bands own are
/// filtered first, for every band, into `halo` (resized here). `rows` must hold `active`'s rows.
template <class Row>
void for_each_blurred_row(Image& buffer, Rect rows, Rect active, const BlurTaps& taps, std::vector<glm::vec4>& halo,
                          const Row& row, int band_rows = k_band_rows) {
  const int width = buffer.width, height = buffer.height;
  const int top = -taps.reach_lo, bottom = taps.reach_hi; // halo rows above and below a band, at most
  const int band = std::max(band_rows, 2 * (top + bottom));
  // every row a band reads or writes: its y-pass rows and the x-filtered rows they read
  const int u0 = std::min(rows.y0, std::max(active.y0 - top, 0));
  const int u1 = std::max(rows.y1, std::min(active.y1 + bottom, height));
  const int bands = (u1 - u0 + band - 1) / band;
  const auto halo_rows = static_cast<std::size_t>(top) + static_cast<std::size_t>(bottom);
  halo.resize(static_cast<std::size_t>(bands) * halo_rows * width);
  struct Band {
    int b0, b1; // its rows
    int n0, n1; // the x-filtered rows its y pass reads (empty: none)
  };
  const auto band_at = [&](std::int64_t b) {
    Band r{u0 + static_cast<int>(b) * band, 0, 0, 0};
    r.b1 = std::min(r.b0 + band, u1);
    const int a0 = std::max(r.b0, active.y0), a1 = std::min(r.b1, active.y1);
    if (a0 < a1) r.n0 = std::max(a0 - top, 0), r.n1 = std::min(a1 + bottom, height);
    return r;
  };
  // halo row r of band b: rows [b0 − top, b0) then [b1, b1 + bottom)
  const auto halo_row = [&](std::int64_t b, const Band& r, int y) {
    const std::size_t slot = y < r.b0 ? static_cast<std::size_t>(y - (r.b0 - top)) : top + (y - r.b1);
    return &halo[(static_cast<std::size_t>(b) * halo_rows + slot) * width];
  };
  const auto filter = [&](int y, glm::vec4* out) {
    blur_row_x(&buffer.pixels[static_cast<std::size_t>(y) * width], width, out, active.x0, active.x1, taps);
  };
  parallel_for(bands, 1, [&](std::int64_t lo, std::int64_t hi) {
    for (std::int64_t b = lo; b < hi; ++b) {
      const Band r = band_at(b);
      for (int y = r.n0; y < std::min(r.b0, r.n1); ++y) filter(y, halo_row(b, r, y));
      for (int y = std::max(r.b1, r.n0); y < r.n1; ++y) filter(y, halo_row(b, r, y));
    }
  });
  parallel_for(bands, 1, [&](std::int64_t lo, std::int64_t hi) {
    thread_local std::vector<glm::vec4> own; // the band's own x-filtered rows
    own.resize(static_cast<std::size_t>(band) * width);
    for (std::int64_t b = lo; b < hi; ++b) {
      const Band r = band_at(b);
      for (int y = std::max(r.b0, r.n0); y < std::min(r.b1, r.n1); ++y)
        filter(y, &own[static_cast<std::size_t>(y - r.b0) * width]);
      const auto row_of = [&](int y) -> const glm::vec4* {
        return y >= r.b0 && y < r.b1 ? &own[static_cast<std::size_t>(y - r.b0) * width] : halo_row(b, r, y);
      };
      for (int y = std::max(r.b0, rows.y0); y < std::min(r.b1, rows.y1); ++y) {
        if (y < active.y0 || y >= active.y1) {
          row(y, static_cast<const TapRows*>(nullptr));
          continue;
        }
        const TapRows taps_y = tap_rows(y, height, taps, row_of);
        row(y, &taps_y);
      }
    }
  });
}

} // namespace focal::cpu

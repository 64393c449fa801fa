#pragma once
// The grid blur's two passes over a buffer in place, fused with a per-row step, band by band:
// the DOF traversal's row loop for a slice that blurs (slice_compositor.cpp). Fusing keeps a
// band's x-filtered rows in the cache for its y pass, where a whole-buffer x pass into a
// frame-sized scratch buffer sent them out to L3 and back (docs/performance.md).
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <thread>
#include <vector>

#include <focal/core/image.h>
#include <focal/core/parallel.h>
#include <focal/frame/pixel_rect.h>
#include <focal/kernels/grid_blur.h>

namespace focal::cpu {

/// Rows per band (for_each_blurred_row): 32 rows of a 512-pixel frame's x-filtered rows are
/// 256 KiB, which stay in a core's L2 cache between the two passes.
inline constexpr int k_band_rows = 32;

/// The band loop of for_each_blurred_row with the x pass and the taps left to the caller:
/// filter(y, out) writes buffer row y x-filtered over the pixels it needs into `out` (a row
/// of `width` pixels, indexed by x); row(y, row_of) is called once for every row y in
/// [rows.y0, rows.y1), where row_of (a `const RowOf*`, RowOf callable as row_of(r) → the
/// x-filtered row r, `const glm::vec4*`) serves the rows [y − top, y + bottom] that row y's y
/// pass reads, or is null where y is outside [active.y0, active.y1). Bands, zones and threads
/// as for_each_blurred_row describes.
template <class Filter, class Row>
void for_each_filtered_row(Image& buffer, PixelRect rows, PixelRect active, int top, int bottom,
                           std::vector<glm::vec4>& halo, const Filter& filter, const Row& row,
                           int band_rows = k_band_rows, int workers = 0) {
  const int width = buffer.width, height = buffer.height;
  const int f0 = std::max(active.y0 - top, 0), f1 = std::min(active.y1 + bottom, height); // rows filtered
  const int u0 = std::min(rows.y0, f0), u1 = std::max(rows.y1, f1);                       // every row read or written
  // at most band_rows, but 8 bands per thread where there are fewer rows (the bands' work
  // differs: few bands leave a thread idle); zones [B − top, B + bottom) around the
  // boundaries B must not overlap: band ≥ top + bottom
  const int threads = worker_count(workers);
  const int per_thread = (u1 - u0 + 8 * threads - 1) / (8 * threads);
  const int band = std::max(std::min(band_rows, per_thread), std::max(top + bottom, 1));
  const int bands = (u1 - u0 + band - 1) / band;
  const auto zone_rows = static_cast<std::size_t>(top) + static_cast<std::size_t>(bottom);
  halo.resize(static_cast<std::size_t>(std::max(bands - 1, 0)) * zone_rows * width);
  // row y of the zone around the start of band b ≥ 1
  const auto zone_row = [&](int b, int y) {
    const auto slot = static_cast<std::size_t>(y - (u0 + b * band - top));
    return &halo[(static_cast<std::size_t>(b - 1) * zone_rows + slot) * width];
  };
  // zone b (around the start of band b ≥ 1): 0 not started, 1 being filtered, 2 filtered.
  // Both bands beside it read it and write rows it reads, so each claims it if no one has,
  // and waits for it before its first write: a zone claimed is being filtered by a running
  // thread that waits on nothing, so no wait can deadlock.
  const std::unique_ptr<std::atomic<int>[]> zone_state(new std::atomic<int>[static_cast<std::size_t>(bands)]());
  const auto claim = [&](int b) {
    int expected = 0;
    if (b < 1 || b >= bands || !zone_state[b].compare_exchange_strong(expected, 1, std::memory_order_acquire)) return;
    const int boundary = u0 + b * band;
    for (int y = std::max(boundary - top, f0); y < std::min(boundary + bottom, f1); ++y) filter(y, zone_row(b, y));
    zone_state[b].store(2, std::memory_order_release);
  };
  const auto wait = [&](int b) {
    if (b < 1 || b >= bands) return;
    while (zone_state[b].load(std::memory_order_acquire) != 2) std::this_thread::yield();
  };
  const auto run_band = [&](int b) {
    thread_local std::vector<glm::vec4> own; // the band's own x-filtered rows
    own.resize(static_cast<std::size_t>(band) * width);
    const int b0 = u0 + b * band, b1 = std::min(b0 + band, u1);
    claim(b), claim(b + 1);
    // its rows outside the zones: [own0, own1)
    const int own0 = b > 0 ? b0 + bottom : b0, own1 = b < bands - 1 ? b1 - top : b1;
    for (int y = std::max(own0, f0); y < std::min(own1, f1); ++y)
      filter(y, &own[static_cast<std::size_t>(y - b0) * width]);
    wait(b), wait(b + 1);
    const auto row_of = [&](int y) -> const glm::vec4* {
      if (y < own0) return zone_row(b, y);
      if (y >= own1) return zone_row(b + 1, y);
      return &own[static_cast<std::size_t>(y - b0) * width];
    };
    using RowOf = decltype(row_of);
    for (int y = std::max(b0, rows.y0); y < std::min(b1, rows.y1); ++y)
      row(y, y < active.y0 || y >= active.y1 ? static_cast<const RowOf*>(nullptr) : &row_of);
  };
  parallel_for_each(
      bands, [&](std::int64_t b) { run_band(static_cast<int>(b)); }, threads);
}

/// Calls row(y, tap_rows) once for every row y in [rows.y0, rows.y1), in parallel bands of up
/// to `band_rows` rows, where tap_rows (a `const TapRows*`) holds the x-filtered rows of
/// `buffer` that row y's y pass reads, filtered over the pixels span(r, x0, x1) sets for
/// row r (within [active.x0, active.x1): what the rows that read row r need), or is null
/// where y is outside [active.y0, active.y1). Row y may overwrite buffer row y: every row
/// is x-filtered from the buffer as it was before the call, exactly once. The rows around each
/// boundary between bands (a zone), which the bands on both sides read, are filtered into
/// `halo` (resized here) by whichever of the two bands starts first; each band filters the
/// rest of its own rows into a per-thread scratch, and waits for both its zones before its y
/// pass. One parallel loop (on at most `workers` threads, 0: all): a pass over the zones first
/// was a second fork-join per slice (docs/performance.md). `rows` must hold `active`'s rows.
template <class Row, class Span>
void for_each_blurred_row(Image& buffer, PixelRect rows, PixelRect active, const BlurTaps& taps,
                          std::vector<glm::vec4>& halo, const Row& row, const Span& span, int band_rows = k_band_rows,
                          int workers = 0) {
  const int width = buffer.width, height = buffer.height;
  const auto filter = [&](int y, glm::vec4* out) {
    int x0 = active.x0, x1 = active.x1;
    span(y, x0, x1);
    if (x0 < x1) blur_row_x(&buffer.pixels[static_cast<std::size_t>(y) * width], width, out, x0, x1, taps);
  };
  const auto filtered_row = [&](int y, const auto* row_of) {
    if (row_of == nullptr) return row(y, static_cast<const TapRows*>(nullptr));
    const TapRows taps_y = tap_rows(y, height, taps, *row_of);
    row(y, &taps_y);
  };
  for_each_filtered_row(buffer, rows, active, -taps.reach_lo, taps.reach_hi, halo, filter, filtered_row, band_rows,
                        workers);
}

/// The same with every row filtered over [active.x0, active.x1).
template <class Row>
void for_each_blurred_row(Image& buffer, PixelRect rows, PixelRect active, const BlurTaps& taps,
                          std::vector<glm::vec4>& halo, const Row& row, int band_rows = k_band_rows, int workers = 0) {
  for_each_blurred_row(
      buffer, rows, active, taps, halo, row, [](int, int&, int&) {}, band_rows, workers);
}

} // namespace focal::cpu

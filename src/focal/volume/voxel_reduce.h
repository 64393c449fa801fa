#pragma once
// Min/max of voxels in data units, at memory speed, for the passes over a whole volume
// (Volume::update_range, MinMaxGrid). They give bit for bit what the plain loop gives:
//   lo = INFINITY, hi = -INFINITY; for each voxel v in order: skip non-finite v,
//   lo = std::min(lo, v), hi = std::max(hi, v)
// The plain loop keeps the first of equal values, so only the sign of a zero result can
// depend on the order: the reductions below find the value in any order and then take a
// zero's sign from the first zero in order (fix_zero_sign).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

namespace focal::detail {

/// Voxel s in data units, the expression VoxelBuffer::value uses.
template <class T> float mapped(T s, float scale, float offset) { return static_cast<float>(s) * scale + offset; }

/// Whether min/max can run on the stored integers of T: every stored value maps to a finite
/// value, and the map is monotonic (non-decreasing for scale ≥ 0, else non-increasing), so
/// the extreme values come from the extreme stored ones.
template <class T> bool reduce_stored(float scale, float offset) {
  if constexpr (std::is_floating_point_v<T>) {
    return false;
  } else {
    return std::isfinite(mapped(std::numeric_limits<T>::lowest(), scale, offset)) &&
           std::isfinite(mapped(std::numeric_limits<T>::max(), scale, offset));
  }
}

/// Elementwise lo[i] = min(lo[i], in[i]), hi[i] = max(hi[i], in[i]) over stored values (a loop
/// the compiler vectorises).
template <class T> void fold_stored(const T* in, std::size_t n, T* lo, T* hi) {
  for (std::size_t i = 0; i < n; ++i) {
    const T v = in[i];
    lo[i] = v < lo[i] ? v : lo[i];
    hi[i] = v > hi[i] ? v : hi[i];
  }
}

/// The same over values in data units, non-finite ones left out (±0 may come out either way).
template <class T> void fold_values(const T* in, std::size_t n, float scale, float offset, float* lo, float* hi) {
  constexpr float big = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < n; ++i) {
    const float v = mapped(in[i], scale, offset);
    const bool finite = v >= -big && v <= big; // false for NaN and ±Inf
    const float a = finite ? v : INFINITY, b = finite ? v : -INFINITY;
    lo[i] = a < lo[i] ? a : lo[i];
    hi[i] = b > hi[i] ? b : hi[i];
  }
}

/// Min and max of the n stored values at `in` (scalar accumulators over a vector loop).
template <class T> void minmax_stored(const T* in, std::size_t n, T& lo, T& hi) {
  constexpr std::size_t k_lanes = 64 / sizeof(T);
  T l[k_lanes], h[k_lanes];
  std::fill(l, l + k_lanes, lo);
  std::fill(h, h + k_lanes, hi);
  std::size_t i = 0;
  for (; i + k_lanes <= n; i += k_lanes) fold_stored(in + i, k_lanes, l, h);
  fold_stored(in + i, n - i, l, h);
  lo = *std::min_element(l, l + k_lanes);
  hi = *std::max_element(h, h + k_lanes);
}

/// Min and max of the n values at `in` in data units, non-finite ones left out.
template <class T> void minmax_values(const T* in, std::size_t n, float scale, float offset, float& lo, float& hi) {
  constexpr std::size_t k_lanes = 16;
  float l[k_lanes], h[k_lanes];
  std::fill(l, l + k_lanes, lo);
  std::fill(h, h + k_lanes, hi);
  std::size_t i = 0;
  for (; i + k_lanes <= n; i += k_lanes) fold_values(in + i, k_lanes, scale, offset, l, h);
  fold_values(in + i, n - i, scale, offset, l, h);
  for (std::size_t k = 0; k < k_lanes; ++k) lo = std::min(lo, l[k]), hi = std::max(hi, h[k]);
}

/// The data-unit min and max of stored extremes lo_s, hi_s (reduce_stored's case).
template <class T> void map_extremes(T lo_s, T hi_s, float scale, float offset, float& lo, float& hi) {
  const float a = mapped(lo_s, scale, offset), b = mapped(hi_s, scale, offset);
  lo = std::min(a, b), hi = std::max(a, b);
}

/// Gives a zero `lo` / `hi` the sign the plain loop gives it: that of the first zero value in
/// order. `first_zero()` returns it (called only when needed).
template <class F> void fix_zero_sign(float& lo, float& hi, F&& first_zero) {
  if (lo != 0.0f && hi != 0.0f) return;
  const float z = first_zero();
  if (lo == 0.0f) lo = z;
  if (hi == 0.0f) hi = z;
}

} // namespace focal::detail

#pragma once
// Occlusion culling for the back set of the DOF traversal (docs/design.md §4, docs/performance.md).
// The back set is composited far to near, so unlike the no-DOF pass it cannot stop once a pixel
// is opaque: without culling it shades everything behind an opaque surface near the focal plane.
//
// A coarse front-to-back pre-pass over the back set (every `k_cull_cell`-th pixel of every
// `k_cull_cell`-th row, the real shader, each slice) finds per cell the first back slice at
// which the back set's own accumulated α reaches `k_cull_alpha`. A back-set sample at pixel p
// of slice j is then skipped when every pixel its light can still reach lies behind such an
// opaque layer nearer than j. The light of slice j is spread by the blurs of the back slices
// between j and the focal plane: a sum of independent per-blur displacements, so by
// Bernstein's inequality all but `k_cull_tail` of it stays within a square of half-size t_j
// (pixels) around p. The mask for slice j is the per-cell termination slice max-filtered over
// that square (and over the cells next to p's, since the pre-pass samples one pixel per cell).
//
// What it drops per pixel: at most (1 − k_cull_alpha) of the light behind the layer, plus the
// tail of the blur. The front set's occlusion is not used (it is blurred itself). The bound
// assumes the occluding layer is not perforated between the pre-pass's samples and its opacity
// does not vary across the blur's reach faster than the blur spreads the light; the tests
// (tests/cpu/back_set_culling_test.cpp) and the scenes keep ≥ 50 dB against no culling.
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <focal/backends/cpu/shade_span.h>
#include <focal/render/frame_setup.h>

namespace focal::cpu {

inline constexpr int k_cull_cell = 4;          ///< pixels per pre-pass cell along each axis
inline const float k_cull_alpha = std::getenv("FOCAL_CULL_A") ? std::atof(std::getenv("FOCAL_CULL_A")) : 0.999f; ///< accumulated α behind which samples are skipped
inline constexpr double k_cull_tail = 1.0e-3;  ///< blurred light allowed outside the square, per axis
inline constexpr int k_cull_steps = 8;         ///< transmittance thresholds ε·2^m of the back set, m < steps

/// Bernstein's bound: the half-width t (pixels) outside which at most `tail` of a sum of
/// independent, centred displacements of total variance `variance` (px²), each at most
/// `max_step` pixels from its mean, falls along one axis.
double blur_reach_bound(double variance, double max_step, double tail);

class BackSetCulling {
public:
  /// The pre-pass for `frame`'s back set (slices plan.first_back … count − 1). seg: the
  /// frame's segment lengths (segment_lengths.h).
  BackSetCulling(const FrameSetup& frame, const SpanShader& span, const VolumeGeometry& geometry,
                 const std::vector<float>& seg);

  /// Makes the mask of back slice k current (serial: call before slice k's rows; the values of
  /// skip() change when level(k) differs from the last prepared). False: no sample of slice k
  /// can be culled.
  bool prepare(int k);

  /// The skip test of slice k's row y, pixels from x0, after prepare(k) returned true.
  SkipTest skip(int k, int y, int x0) const {
    // skip where the mask's slice −m < k, i.e. m > 0.5 − k
    return {&m_mask[static_cast<std::size_t>(y) * m_width + x0], 1, 0.5f - static_cast<float>(k)};
  }

  /// Which mask slice k uses: the cell radius of its blur reach.
  int level(int k) const;
  /// The level of the current mask (−1: none yet).
  int current_level() const { return m_level; }

  /// Half-size (pixels) of the square that keeps all but the tail of slice k's light.
  int reach(int k) const { return m_reach[static_cast<std::size_t>(k)]; }

private:
  int m_width = 0, m_height = 0, m_cells_x = 0, m_cells_y = 0, m_count = 0;
  std::vector<int> m_reach; ///< per slice: blur reach bound, pixels
  /// per level l: per cell, the latest first back slice with α ≥ k_cull_alpha over the cells
  /// within l + 1 (m_count where some never gets there)
  std::vector<std::vector<std::int32_t>> m_levels;
  std::vector<std::int32_t> m_levels_min; ///< the smallest entry of each level
  std::vector<float> m_mask;              ///< per pixel: −(its cell's entry at the current level)
  int m_level = -1;                       ///< level of m_mask
};

} // namespace focal::cpu

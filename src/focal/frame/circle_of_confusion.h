#pragma once
// Circle of confusion and per-slice filter radii (docs/design.md §4–5; paper eqs. 4–7).
#include <vector>

#include <focal/frame/slicing.h>
#include <focal/scene/dof_settings.h>

namespace focal {

/// CoC radius of the slice at view depth z in pixels: ρ = R·|z − z_f| · s / z.
inline double coc_pixels(double z, double focus_depth, double rate, double pixels_per_unit) {
  return rate * (z > focus_depth ? z - focus_depth : focus_depth - z) * pixels_per_unit / z;
}

/// Offset factor g_i = −1 + (2i+1)/n of grid tap i (docs/design.md §4).
inline double grid_factor(int i, int n) { return -1.0 + (2.0 * i + 1.0) / n; }

/// Per-axis variance of one bilinear fetch at offset |o| = i + f about 0:
/// v = i² + (2i+1)·f (docs/design.md §5).
double bilinear_tap_variance(double offset);

/// Per-axis variance of the n×n grid of bilinear taps with radius r (offsets r·g_i).
double grid_filter_variance(double radius, int n);

/// The grid radius whose filter has per-axis variance `variance` (inverse of
/// grid_filter_variance; monotone, found by bisection).
double grid_radius_for_variance(double variance, int n);

/// grid_radius_for_variance for many calls per frame: closed form for n = 2 (one bilinear
/// tap per side at r/2, so v = i² + (2i+1)·f for r/2 = i + f); otherwise exact too: the
/// variance is piecewise linear in r, with a break where a tap's offset r·|g_i| crosses an
/// integer, so the breaks up to `max_radius` and their variances are tabulated and v is
/// interpolated between the two around it (beyond them: the bisection).
class GridRadiusTable {
public:
  GridRadiusTable() = default;
  GridRadiusTable(int n, double max_radius);
  double operator()(double variance) const;

private:
  int m_n = 2;
  std::vector<double> m_radius;   ///< the breaks, ascending, from 0
  std::vector<double> m_variance; ///< the variance at each
};

/// For every slice of `plan`, the radius (pixels) of the grid that blurs the buffer before
/// the slice is composited, and the footprint dilation ρ_k.
struct SliceFilters {
  std::vector<double> radius;   ///< grid radius per slice, full-resolution pixels
  std::vector<double> dilation; ///< ρ_k per slice, full-resolution pixels
  /// The resolution level L of each slice's buffer: 1/2^L of the image's (0: full); within
  /// each set never coarser than the slice visited before it (docs/design.md §4, "Levels").
  std::vector<int> level;
};

/// A DOF set composites and blurs slice k at level L, the coarsest with ρ_k ≥ k_level_coc · 2^L
/// full-resolution pixels (L ≤ the frame's render.blur_levels): its circle of confusion then
/// spans at least three of the level's pixels.
inline constexpr double k_level_coc = 3.0;

/// Per-axis variance, in full-resolution px², that going from level L to level L − 1 adds to
/// the buffer: each pixel is ¾ of its coarse pixel and ¼ of the neighbour towards it, per
/// axis, a second moment of 3/16 coarse px².
double upsample_variance(int level);

/// Per-axis variance, in full-resolution px², of a level-L sample: the mean of the 2^L × 2^L
/// full-resolution samples it covers, (4^L − 1)/12.
double downsample_variance(int level);

/// What a calibrated set pays at a change from level L to L − 1 out of the variance it owes
/// everything composited before: the upsample, and the box of level L beyond that of L − 1
/// (the slices after the change get the smaller one), 4^L / 4 in all.
double level_change_variance(int level);

/// Calibrated mode merges consecutive slices' blurs into one pass per run of slices whose
/// summed variance stays below max(k_calibrated_merge_variance, k_calibrated_merge_fraction
/// · ρ²/4), ρ the CoC where the run ends, and applies it where half of it has accrued: a
/// feature composited inside a run gets at most half the run's variance too much or too
/// little (docs/design.md §5). The run costs one blur pass instead of one per slice. Paper
/// mode never merges.
inline constexpr double k_calibrated_merge_variance = 0.05;
inline constexpr double k_calibrated_merge_fraction = 0.05;

/// paper: radius = ρ_k. calibrated: radius chosen so the filter's variance (bilinear
/// included) is (ρ_{u−1}² − ρ_u²)/4 along each set's order towards the focal plane,
/// consecutive small variances merged into runs as above (`merge_variance` and
/// `merge_fraction` 0: never merge; radius 0 on the slices between a run's blurs). Up to
/// `levels` coarser levels (as above); calibrated radii then give the variance in the slice's
/// level, and each level change's upsample_variance is paid out of what the set still owes.
SliceFilters slice_filters(const SlicePlan& plan, const DofSettings& dof, double pixels_per_unit,
                           double merge_variance = k_calibrated_merge_variance,
                           double merge_fraction = k_calibrated_merge_fraction, int levels = 0);

} // namespace focal

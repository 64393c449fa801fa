#pragma once
// The per-pixel split and blur of the slice renderers under a tilted plane of focus
// (docs/design.md §4.6). Slices stay view-aligned; on each slice k the pixels p whose focus
// lies beyond it (z_k < z_f(p)) take its sample into the front set, the others into the back
// set, along a straight line in the image, since 1/z_f(p) = L(p) is affine in the pixel. The
// CoC is ρ_k(p) = a·s·|1/z_k − L(p)| for aperture radius a and s pixels per unit: affine on
// each side of the line.
#include <vector>

#include <focal/frame/circle_of_confusion.h>
#include <focal/frame/focal_plane.h>
#include <focal/frame/pixel_rect.h>
#include <focal/frame/slicing.h>
#include <focal/scene/dof_settings.h>

namespace focal {

/// Calibrated mode under a tilted plane merges blurs into runs, as without a tilt
/// (circle_of_confusion.h), while each pixel is owed less than k_calibrated_merge_variance
/// or k_calibrated_merge_fraction of its CoC's variance (ρ²/4), whichever is larger; a run's
/// variance is applied where half of it has accrued at the corner with the widest CoCs.

/// One slice of a DOF set, in the set's compositing order.
struct TiltedSlice {
  int k = 0;                   ///< index into the plan
  double inv_depth = 0.0;      ///< 1 / z_k
  double blur_inv_depth = 0.0; ///< calibrated: 1 / z_j of the slice the blur's variance is owed from
  double owed_inv_depth = 0.0; ///< calibrated: 1 / z of the slice it is owed to (the run's end)
  bool blur = false;           ///< the buffer is blurred before this slice is composited
  bool samples = false;        ///< some pixel of the image takes this slice's sample into this set
};

/// The slices of one set: the back set (side +1, far → near) takes the samples where
/// L(p) − 1/z_k ≥ 0, the front set (side −1, near → far) where 1/z_k − L(p) > 0.
struct TiltedSet {
  int side = 1;
  std::vector<TiltedSlice> slices;
  /// g(p) = side·(L(p) − 1/z): ≥ 0 (back) or > 0 (front) where the sample belongs to the set.
  double reach(double inverse_depth_at_p, double inv_depth) const { return side * (inverse_depth_at_p - inv_depth); }
  bool takes(double g) const { return side > 0 ? g >= 0.0 : g > 0.0; }
};

struct TiltedFilters {
  InverseDepthField field;  ///< L(x, y)
  double rate_pixels = 0.0; ///< a·s: ρ = a·s·|1/z − L(p)| pixels
  DofMode mode = DofMode::paper;
  int grid = 2;
  GridRadiusTable table;       ///< calibrated: variance → grid radius
  double radius_limit = 1e300; ///< radii are clamped to the image diagonal
  TiltedSet back, front;

  /// The grid radius of `slice` of `set` at a pixel whose inverse focus depth is `l`.
  double radius(const TiltedSet& set, const TiltedSlice& slice, double l) const;
  /// The largest radius of `slice` over the pixel rectangle `rect` (radius is monotone in L,
  /// and L affine, so at a corner).
  double max_radius(const TiltedSet& set, const TiltedSlice& slice, PixelRect rect) const;
  /// CoC radius ρ (pixels) at inverse depth `inv_depth` for a pixel with inverse focus depth `l`.
  double coc(const TiltedSet& set, double l, double inv_depth) const;
  /// How far the slice's footprint is dilated (the paper's scaled proxy geometry): the largest
  /// CoC of the slice over the footprint's bounds dilated by the largest CoC over its own.
  double dilation(const TiltedSet& set, const TiltedSlice& slice, const SliceFootprint& footprint, int width,
                  int height) const;
};

/// The schedule of both sets for `plan` seen by `view` with the plane `plane` and aperture
/// radius `aperture` (world units): paper mode blurs every slice by its CoC; calibrated
/// mode owes each pixel the variance (ρ_j(p)² − ρ_k(p)²)/4 between a run's ends j and k; a
/// run ends where the owed variance somewhere in the image reaches max(`merge_variance`,
/// `merge_fraction`·ρ²/4), and at the set's last slice.
TiltedFilters tilted_filters(const SlicePlan& plan, const View& view, const FocalPlane& plane, double aperture,
                             DofMode mode, int grid, double merge_variance = k_calibrated_merge_variance,
                             double merge_fraction = k_calibrated_merge_fraction);

} // namespace focal

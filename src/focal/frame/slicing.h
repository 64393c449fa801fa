#pragma once
// View-aligned slices anchored on the focal plane (docs/design.md §3) and their screen footprints
// (docs/design.md §4, traversal step 5: the paper's "scaled proxy geometry"). Shared by every backend.
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <focal/camera/camera.h>
#include <focal/frame/pixel_rect.h>
#include <focal/volume/volume.h>

namespace focal {

struct SlicePlan {
  double focus_depth = 0.0;   ///< z_f, view depth of the focus point
  double delta = 1.0;         ///< Δ, world units
  std::vector<double> depths; ///< z_k = z_f + kΔ inside the box's depth range, near → far
  int first_back = 0;         ///< depths[0, first_back) is the front set (z_k < z_f)
  int slice_count() const { return static_cast<int>(depths.size()); }
};

/// Near clipping depth: slices closer than this are dropped (camera inside the volume).
inline constexpr double k_near_depth_fraction = 1e-3;

/// The slices of `geometry` seen from `view`, anchored on `focus_depth`, `delta` apart.
/// Throws ResourceLimitError when more than `max_slices` would be needed.
SlicePlan plan_slices(const View& view, const VolumeGeometry& geometry, double focus_depth, double delta,
                      int max_slices);

/// A slice's proxy polygon in pixel coordinates (convex; plane ∩ box), as half-planes
/// n·p + c ≤ 0 with unit n, so the polygon dilated by r is n·p + c ≤ r for every edge.
struct SliceFootprint {
  std::vector<glm::dvec2> vertices; ///< pixel coordinates, counter-clockwise in the image
  std::vector<glm::dvec3> edges;    ///< (n.x, n.y, c) per edge
  bool empty() const { return vertices.size() < 3; }
  /// Is the pixel centre (x+0.5, y+0.5) within `dilation` pixels of the polygon's edges?
  bool contains(double px, double py, double dilation) const;
  /// Pixel rectangle [x0,x1)×[y0,y1) covering the polygon dilated by `dilation`, clipped
  /// to the image.
  PixelRect bounds(double dilation, int width, int height) const;
  /// The pixels [x0, x1) of the row whose centres lie at `py` (= y + 0.5) that contains()
  /// accepts; false (and x0 = x1) when none.
  bool row_span(double py, double dilation, int width, int& x0, int& x1) const;
};

/// The footprint of the slice at view depth `depth` (empty when the plane misses the box).
SliceFootprint slice_footprint(const View& view, const VolumeGeometry& geometry, double depth);

} // namespace focal

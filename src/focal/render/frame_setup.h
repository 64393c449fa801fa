#pragma once
// What every backend derives from (scene, volume) before drawing a frame: the view, the
// slices, the rasterised TF, the per-slice filters. Computed once here so the CPU and GL
// backends cannot disagree.
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>

#include <focal/render/circle_of_confusion.h>
#include <focal/render/scene.h>
#include <focal/render/slicing.h>
#include <focal/volume/transfer_function.h>

namespace focal {

struct FrameSetup {
  View view;
  glm::dvec3 focus{0.0}; ///< world space
  SlicePlan plan;        ///< z_k near → far, anchored on the focal plane
  SliceFilters filters;  ///< per-slice grid radius and footprint dilation (DOF only)
  TfLut lut;
  double reference_length = 1.0; ///< ℓ_ref, world units
  /// |∇v| at or below this has no normal: shaded with k_a + k_d (DESIGN §2).
  double min_gradient = 0.0;
  /// Maps an index-space gradient in data units per world unit along each index axis
  /// (central differences divided by spacing) to world space: inverse(transpose(D)).
  glm::dmat3 gradient_to_world{1.0};
  bool dof = false;            ///< DOF compositing (front/back sets) instead of one front-to-back pass
  bool needs_gradient = false; ///< phong or a 2D TF
  /// Parameters clamped rather than rejected ("dof.R: ... clamped"), for the caller to show.
  std::vector<std::string> warnings;
};

/// Validates the render parameters (InputError naming the parameter) and derives the frame.
FrameSetup prepare_frame(const Scene& scene, const Volume& volume);

/// Upper end of the 2D TF's gradient-magnitude axis: the largest central-difference
/// gradient the data range allows, √3·(max − min)/(2·min spacing).
double gradient_magnitude_limit(const Volume& volume);

/// Segment length factor |dir_p| of pixel (x,y): ℓ_p = Δ·|dir_p| (DESIGN §3).
double pixel_dir_length(const View& view, double x, double y);

} // namespace focal

#pragma once
// The one per-frame description: what every renderer derives from (scene, volume) before
// drawing: the view, the slices, the rasterised TF, the per-slice filters, the shading
// constants and the light. Plain data, computed once here, read by the CPU kernels, the
// thin-lens reference and the GL uniform packer, so the backends cannot disagree.
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include <glm/mat3x3.hpp>

#include <focal/frame/circle_of_confusion.h>
#include <focal/frame/focal_plane.h>
#include <focal/frame/lens.h>
#include <focal/frame/shading.h>
#include <focal/frame/slicing.h>
#include <focal/frame/tilted_filters.h>
#include <focal/scene/scene.h>
#include <focal/volume/preintegrated_tf.h>
#include <focal/volume/transfer_function.h>

namespace focal {

/// How a sample is classified and shaded (docs/design.md §2). The light is a headlight: at
/// the eye (or, in the reference, at the lens sample), two-sided Blinn-Phong with h = l.
struct SampleShading {
  ShadingSettings settings;           ///< model, k_a, k_d, k_s, shininess, gradient source
  bool phong = false;                 ///< Blinn-Phong; otherwise emission-absorption
  bool tf_2d = false;                 ///< the TF reads (value, |∇v|)
  bool preintegrated = false;         ///< segments classified by FrameSetup::preint (§2)
  bool needs_gradient = false;        ///< phong or a 2D TF
  bool precomputed_gradients = false; ///< needs_gradient and settings.gradients == precomputed
  double reference_length = 1.0;      ///< ℓ_ref of the opacity correction, world units
  /// |∇v| at or below this has no normal: shaded with k_a + k_d.
  double min_gradient = 0.0;
  /// Maps an index-space gradient in data units per world unit along each index axis
  /// (central differences divided by spacing) to world space: inverse(transpose(D)).
  glm::dmat3 gradient_to_world{1.0};
};

/// What only the thin-lens reference reads (render.lens_samples, lens_noise, seed; dof.aperture),
/// taken from the scene and checked once, by prepare_frame.
struct ReferenceOptions {
  int lens_samples = 64;
  double lens_noise = 0.0; ///< 0: lens_samples per pixel; above 0: adaptive sampling
  std::uint64_t seed = 1;
  Aperture aperture = Aperture::disk;
};

/// Chromatic aberration (docs/design.md §4.7), from dof.axial_ca and dof.lateral_ca.
struct ChromaticAberration {
  double axial = 0.0, lateral = 0.0;
  bool any() const { return axial != 0.0 || lateral != 0.0; }
};

/// A channel frame's colour (channel_frame): one of three drawings under chromatic aberration.
struct ChannelFrame {
  int channel = -1;           ///< 0 red, 1 green, 2 blue; -1: not a channel frame
  double lateral_scale = 1.0; ///< the channel's image scale about the optical centre
};

/// What only the GL renderer reads (render.gl_half_float, gl_hardware_filter, gl_separable_blur).
struct GlOptions {
  bool half_float_buffers = false; ///< RGBA16F colour buffers, as the paper used, instead of RGBA32F
  bool hardware_filtering = false; ///< the texture unit's bilinear filter for the DOF grid taps
  bool separable_blur = true;      ///< a DOF grid filter of radius >= 2 px as an x and a y pass
};

/// A frame's DOF filters: none without DOF; per slice (grid radius and footprint dilation)
/// under a fronto-parallel plane of focus; the per-pixel split and blur of both sets under a
/// tilted one.
using DofFilters = std::variant<std::monostate, SliceFilters, TiltedFilters>;

struct FrameSetup {
  View view;
  glm::dvec3 focus{0.0}; ///< world space
  SlicePlan plan;        ///< z_k near → far, anchored on the focal plane
  DofFilters filters;    ///< which apply: untilted_filters(), tilted_filters()
  FocalPlane plane;      ///< the plane of sharp focus (fronto-parallel at z_f unless tilted)
  LensDescription lens;  ///< the rate R the frame uses and its focal length and f-number
  TfLut lut;
  PreintegratedTf preint; ///< lut's integral functions, with render.classification preintegrated
  SampleShading shading;
  bool dof = false;              ///< DOF compositing (front/back sets) instead of one front-to-back pass
  DofMode mode = DofMode::paper; ///< the filter of the DOF sets
  int grid = 1;                  ///< n of the n×n filter grid (DOF only)
  /// Chromatic aberration: Renderer::render draws one frame per colour channel
  /// (channel_frame) and keeps that channel of each.
  ChromaticAberration chromatic;
  ChannelFrame channel;       ///< which channel this frame draws (channel frames only)
  ReferenceOptions reference; ///< the thin-lens reference's sampling and aperture
  bool cull_occluded = false; ///< render.cull_occluded: back-set occlusion culling (DOF, untilted)
  /// render.blur_levels: how many coarser levels the DOF filters use (SliceFilters::level);
  /// 0 under back-set culling, or for a renderer that draws none (without_blur_levels).
  int blur_levels = 0;
  bool coarse_shading = false; ///< render.coarse_shading: coarser levels shade at their own resolution
  GlOptions gl;
  /// Parameters clamped rather than rejected ("dof.R: ... clamped"), for the caller to show.
  std::vector<std::string> warnings;

  /// The per-slice filters of DOF under a fronto-parallel plane (std::bad_variant_access otherwise).
  const SliceFilters& untilted_filters() const { return std::get<SliceFilters>(filters); }
  /// The filters of DOF under a tilted plane (std::bad_variant_access otherwise).
  const TiltedFilters& tilted_filters() const { return std::get<TiltedFilters>(filters); }
};

/// Validates the render parameters (InputError naming the parameter) and derives the frame.
FrameSetup prepare_frame(const Scene& scene, const Volume& volume);

/// The frame with its DOF filters for full resolution throughout (blur_levels 0), for
/// renderers that draw no coarser levels (Renderer::draws_blur_levels).
FrameSetup without_blur_levels(const FrameSetup& frame);

/// Does the frame composite with the per-pixel split of a tilted plane (tilted_filters.h)?
inline bool tilted_dof(const FrameSetup& frame) { return frame.dof && frame.plane.tilted(); }

/// The frame of colour `channel` (0 red, 1 green, 2 blue) under chromatic aberration
/// (docs/design.md §4.7): the plane of focus scaled about the eye by 1 + axial_ca (red), 1,
/// 1 − axial_ca (blue) with the same aperture, the slices anchored on that focus, and the
/// channel's lateral scale 1 + lateral_ca, 1, 1 − lateral_ca.
FrameSetup channel_frame(const FrameSetup& frame, const Volume& volume, int channel);

/// Upper end of the 2D TF's gradient-magnitude axis: the largest central-difference
/// gradient the data range allows, √3·(max − min)/(2·min spacing).
double gradient_magnitude_limit(const Volume& volume);

/// Segment length factor |dir_p| of pixel (x,y): ℓ_p = Δ·|dir_p| (docs/design.md §3).
double pixel_dir_length(const View& view, double x, double y);

} // namespace focal

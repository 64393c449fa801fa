#pragma once
// Image and sampling settings of a render (docs/design.md §3, §7).
#include <array>
#include <cstdint>
#include <string>
#include <utility>

#include <glm/vec4.hpp>

#include <focal/core/enum_labels.h>

namespace focal {

enum class Tonemap { none, reinhard, aces };
template <> struct EnumLabels<Tonemap> {
  static constexpr std::array<std::pair<Tonemap, std::string_view>, 3> table{
      {{Tonemap::none, "none"}, {Tonemap::reinhard, "reinhard"}, {Tonemap::aces, "aces"}}};
};

/// How the segment between two slices is classified (docs/design.md §2): pre-integrated over
/// the values at its two ends (Engel, Kraus, Ertl 2001), or by the TF at one sample.
enum class Classification { preintegrated, post };
template <> struct EnumLabels<Classification> {
  static constexpr std::array<std::pair<Classification, std::string_view>, 2> table{
      {{Classification::preintegrated, "preintegrated"}, {Classification::post, "post"}}};
};

struct RenderSettings {
  int width = 512;
  int height = 512;
  /// Distance between view-aligned slices, world units; 0: half the smallest spacing.
  double slice_distance = 0.0;
  Classification classification = Classification::post;
  glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f}; ///< straight RGBA
  /// The renderer to draw with, by name (make_renderer: "cpu", "gl", "reference").
  std::string renderer = "cpu";
  int lens_samples = 64; ///< reference renderer: Monte Carlo lens samples per pixel (the most, when adaptive)
  /// Reference renderer: 0 draws lens_samples per pixel; above 0, adaptive sampling stops a
  /// pixel once its estimated standard error is below this (linear RGBA in [0, 1]).
  double lens_noise = 0.0;
  std::uint64_t seed = 1; ///< reference renderer: fixed seed
  /// DOF back set: skip samples behind what the back set provably makes opaque
  /// (kernels/back_set_culling.h). Exact within its bound; its pre-pass costs about what it
  /// saves on most scenes, so it is off unless asked for.
  bool cull_occluded = false;
  /// DOF: how many coarser resolutions (½, ¼, …) a set's buffer may drop to on the slices
  /// whose circle of confusion spans at least three of their pixels (docs/design.md §4); 0:
  /// every slice at full resolution.
  int blur_levels = 2;
  /// DOF: slices at a coarser level shade their samples at its resolution (a quarter of the
  /// samples per level; features smaller than its pixels alias) instead of averaging
  /// full-resolution samples.
  bool coarse_shading = true;
  /// GL renderer: RGBA16F colour buffers, as the paper used, instead of RGBA32F.
  bool gl_half_float = false;
  /// GL renderer: the texture unit's bilinear filter for the DOF grid taps (faster; its
  /// weights have only 8 fractional bits on most GPUs) instead of exact float interpolation
  /// in the shader, which is what matches the CPU.
  bool gl_hardware_filter = false;
  /// GL renderer: a DOF grid filter of radius >= 2 px as an x pass and a y pass of 2n fetches
  /// each (docs/gpu-backend.md) instead of one pass of 4n²; the same sum up to float rounding.
  bool gl_separable_blur = true;
  Tonemap tonemap = Tonemap::none;
  float exposure = 1.0f;
};

/// Limits that keep a render bounded (docs/robustness.md).
inline constexpr int k_max_image_size = 16384;
inline constexpr int k_max_slices = 20000;
inline constexpr int k_max_grid = 16;
inline constexpr int k_max_blur_levels = 4;

} // namespace focal

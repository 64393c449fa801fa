#pragma once
// The shading model and its parameters (docs/design.md §2).
#include <array>
#include <utility>

#include <glm/vec3.hpp>

#include <focal/core/enum_labels.h>

namespace focal {

enum class ShadingModel { emission_absorption, phong };
template <> struct EnumLabels<ShadingModel> {
  static constexpr std::array<std::pair<ShadingModel, std::string_view>, 2> table{
      {{ShadingModel::emission_absorption, "emission_absorption"}, {ShadingModel::phong, "phong"}}};
};

enum class GradientMode { on_the_fly, precomputed };
template <> struct EnumLabels<GradientMode> {
  static constexpr std::array<std::pair<GradientMode, std::string_view>, 2> table{
      {{GradientMode::on_the_fly, "on_the_fly"}, {GradientMode::precomputed, "precomputed"}}};
};

/// Directional occlusion shading (Schott et al. 2009, docs/design.md §2.1): each sample's
/// colour is scaled by the light that reaches it through a cone toward the eye.
enum class OcclusionModel { none, directional };
template <> struct EnumLabels<OcclusionModel> {
  static constexpr std::array<std::pair<OcclusionModel, std::string_view>, 2> table{
      {{OcclusionModel::none, "none"}, {OcclusionModel::directional, "directional"}}};
};

/// How the occlusion reaches a slice from the one in front of it (docs/design.md §2.1): the
/// 2009 paper's mean over a disk, or one buffer per cone ray shifted along it.
enum class OcclusionGather { disk, rays };
template <> struct EnumLabels<OcclusionGather> {
  static constexpr std::array<std::pair<OcclusionGather, std::string_view>, 2> table{
      {{OcclusionGather::disk, "disk"}, {OcclusionGather::rays, "rays"}}};
};

/// Bounds of the occlusion keys (the key table's ranges).
inline constexpr int k_max_occlusion_grid = 8;

struct ShadingSettings {
  ShadingModel model = ShadingModel::phong;
  float ambient = 0.3f;  ///< k_a
  float diffuse = 0.7f;  ///< k_d
  float specular = 0.3f; ///< k_s
  float shininess = 32.0f;
  GradientMode gradients = GradientMode::on_the_fly;
  OcclusionModel occlusion = OcclusionModel::none;
  float occlusion_angle = 45.0f;   ///< the cone's half-angle θ, degrees, in (0, 90)
  int occlusion_grid = 4;          ///< G of the G×G gather grid, clipped to the disk
  float occlusion_strength = 1.0f; ///< s: the colour is scaled by 1 − s·(1 − O)
  OcclusionGather occlusion_gather = OcclusionGather::disk;
  /// The direction toward the light in view space at the image centre (z > 0: the viewer's
  /// side); at other pixels the cone's axis keeps the same offset from the pixel's ray toward
  /// the eye. (0, 0, 1) is the headlight; any other direction is multidirectional occlusion
  /// (Šoltészová et al. 2010).
  glm::dvec3 occlusion_light{0.0, 0.0, 1.0};
};

} // namespace focal

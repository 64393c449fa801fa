#pragma once
// Shading models (docs/design.md §2).
#include <array>
#include <cmath>
#include <utility>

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

struct ShadingSettings {
  ShadingModel model = ShadingModel::phong;
  float ambient = 0.3f;  ///< k_a
  float diffuse = 0.7f;  ///< k_d
  float specular = 0.3f; ///< k_s
  float shininess = 32.0f;
  GradientMode gradients = GradientMode::on_the_fly;
};

/// |∇v| below this (data units per world unit, relative to the data range per smallest
/// spacing) counts as "no gradient": shaded with k_a + k_d, no specular (docs/design.md §2).
inline constexpr float k_min_gradient_fraction = 1e-4f;

/// Blinn-Phong factor pair for a unit normal n and the unit light/view direction l
/// (light at the eye, two-sided, h = l): colour = c_tf · first + second.
inline std::pair<float, float> phong_terms(const ShadingSettings& s, float n_dot_l, bool has_normal) {
  if (!has_normal) return {s.ambient + s.diffuse, 0.0f};
  const float d = std::abs(n_dot_l);
  return {s.ambient + s.diffuse * d, s.specular > 0.0f ? s.specular * std::pow(d, s.shininess) : 0.0f};
}

} // namespace focal

#pragma once
// The shading model and its parameters (docs/design.md §2).
#include <array>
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

} // namespace focal

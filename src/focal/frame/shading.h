#pragma once
// The Blinn-Phong terms of a sample (docs/design.md §2).
#include <cmath>
#include <utility>

#include <focal/scene/shading_settings.h>

namespace focal {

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

#include <focal/frame/occlusion_cone.h>

#include <cmath>

#include <glm/geometric.hpp>

namespace focal {

double cone_path_factor(double tan_theta) {
  const double t2 = tan_theta * tan_theta;
  if (t2 < 1e-8) return 1.0 + 0.25 * t2; // the series: 1 + t²/4 + …
  return 2.0 * (std::pow(1.0 + t2, 1.5) - 1.0) / (3.0 * t2);
}

double slab_cone_transmittance(double tau, double tan_theta) {
  const double t2 = tan_theta * tan_theta;
  if (tau < 1e-9) return 1.0;
  const double s = std::sqrt(1.0 + t2);
  // ∫₀ᵗ e^{−τ√(1+ρ²)} ρ dρ: with w = √(1+ρ²), ρ dρ = w dw, so ∫₁ˢ w e^{−τw} dw
  const auto antiderivative = [&](double w) { return -(1.0 + tau * w) * std::exp(-tau * w) / (tau * tau); };
  return 2.0 / t2 * (antiderivative(s) - antiderivative(1.0));
}

OcclusionCone occlusion_cone(const ShadingSettings& settings) {
  OcclusionCone cone;
  cone.enabled = settings.occlusion != OcclusionModel::none;
  if (!cone.enabled) return cone;
  constexpr double k_degrees = 3.14159265358979323846 / 180.0;
  cone.tan_theta = std::tan(settings.occlusion_angle * k_degrees);
  cone.path_factor = cone_path_factor(cone.tan_theta);
  cone.strength = settings.occlusion_strength;
  const int g = settings.occlusion_grid;
  for (int j = 0; j < g; ++j)
    for (int i = 0; i < g; ++i) {
      const glm::vec2 o((2.0f * static_cast<float>(i) + 1.0f) / static_cast<float>(g) - 1.0f,
                        (2.0f * static_cast<float>(j) + 1.0f) / static_cast<float>(g) - 1.0f);
      if (glm::dot(o, o) <= 1.0f + 1e-6f) cone.taps.push_back(o);
    }
  return cone;
}

} // namespace focal

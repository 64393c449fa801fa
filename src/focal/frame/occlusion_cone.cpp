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

namespace {

constexpr double k_pi = 3.14159265358979323846;
constexpr double k_degrees = k_pi / 180.0;

// The ray of the cone around `axis` through the point (ox, oy) of the unit disk.
glm::dvec3 cone_ray(glm::dvec3 axis, glm::dvec3 e1, glm::dvec3 e2, double tan_theta, double ox, double oy) {
  return axis + tan_theta * (ox * e1 + oy * e2);
}

} // namespace

double cone_path_factor(double tan_theta, glm::dvec3 axis) {
  if (axis.x == 0.0 && axis.y == 0.0) return cone_path_factor(tan_theta);
  glm::dvec3 e1, e2;
  cone_basis(axis, e1, e2);
  constexpr int k_rings = 64, k_turns = 64; // equal areas of the disk, midpoints
  double sum = 0.0;
  for (int i = 0; i < k_rings; ++i)
    for (int j = 0; j < k_turns; ++j) {
      const double rho = std::sqrt((i + 0.5) / k_rings), phi = 2.0 * k_pi * (j + 0.5) / k_turns;
      const glm::dvec3 d = cone_ray(axis, e1, e2, tan_theta, rho * std::cos(phi), rho * std::sin(phi));
      sum += glm::length(d) / d.z;
    }
  return sum / (k_rings * k_turns);
}

void cone_basis(glm::dvec3 axis, glm::dvec3& e1, glm::dvec3& e2) {
  // Rodrigues' rotation taking +z to the axis, applied to +x and +y
  const double k = 1.0 / (1.0 + axis.z);
  e1 = glm::dvec3(1.0 - axis.x * axis.x * k, -axis.x * axis.y * k, -axis.x);
  e2 = glm::dvec3(-axis.x * axis.y * k, 1.0 - axis.y * axis.y * k, -axis.y);
}

double occlusion_light_tilt(const ShadingSettings& settings) {
  const glm::dvec3 l = settings.occlusion_light;
  return std::atan2(std::hypot(l.x, l.y), l.z) / k_degrees;
}

OcclusionCone occlusion_cone(const ShadingSettings& settings) {
  OcclusionCone cone;
  cone.enabled = settings.occlusion != OcclusionModel::none;
  if (!cone.enabled) return cone;
  cone.tan_theta = std::tan(settings.occlusion_angle * k_degrees);
  const glm::dvec3 axis = glm::normalize(settings.occlusion_light);
  cone.shear = glm::dvec2(axis.x / axis.z, axis.y / axis.z);
  cone.path_factor = cone_path_factor(cone.tan_theta, axis);
  cone.strength = settings.occlusion_strength;
  cone.rays = settings.occlusion_gather == OcclusionGather::rays;
  glm::dvec3 e1, e2;
  cone_basis(axis, e1, e2);
  const int g = settings.occlusion_grid;
  for (int j = 0; j < g; ++j)
    for (int i = 0; i < g; ++i) {
      const glm::vec2 o((2.0f * static_cast<float>(i) + 1.0f) / static_cast<float>(g) - 1.0f,
                        (2.0f * static_cast<float>(j) + 1.0f) / static_cast<float>(g) - 1.0f);
      if (glm::dot(o, o) > 1.0f + 1e-6f) continue;
      // o is in pixel axes (y down); the ray through it crosses the slice one unit nearer at
      // w relative to the pixel's own ray, in units of tan θ: o itself for the headlight
      const glm::dvec3 d = cone_ray(axis, e1, e2, cone.tan_theta, o.x, -static_cast<double>(o.y));
      const glm::dvec2 w = glm::dvec2(d.x, -d.y) / (d.z * cone.tan_theta);
      cone.taps.emplace_back(static_cast<float>(w.x), static_cast<float>(w.y));
    }
  return cone;
}

} // namespace focal

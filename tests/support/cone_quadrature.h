#pragma once
// Means over the rays of an occlusion cone (docs/design.md §2.1), by quadrature, for the
// known answers of the occlusion tests: the rays d = axis + ρ(cos φ e1 + sin φ e2), ρ ≤ t,
// spread uniformly over the disk perpendicular to the unit `axis` at unit distance, in a basis
// of the tests' own (cross products, not the renderer's cone_basis).
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace focal::test {

/// The mean of f(d) over the cone's rays: a polar midpoint rule, n × n cells of equal area.
template <class F> double cone_mean(double t, glm::dvec3 axis, int n, F&& f) {
  constexpr double k_pi = 3.14159265358979323846;
  const glm::dvec3 e1 = glm::normalize(glm::cross(axis, glm::dvec3(0.0, 1.0, 0.0)));
  const glm::dvec3 e2 = glm::cross(axis, e1);
  double sum = 0.0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double rho = t * std::sqrt((i + 0.5) / n), phi = 2.0 * k_pi * (j + 0.37) / n;
      sum += f(axis + rho * (std::cos(phi) * e1 + std::sin(phi) * e2));
    }
  return sum / (n * n);
}

/// The transmittance of a homogeneous slab parallel to the slices (normal +z), optical
/// thickness τ along its normal, averaged over the cone's rays: the mean of e^(−τ|d|/d_z).
inline double tilted_slab_transmittance(double tau, double t, glm::dvec3 axis) {
  return cone_mean(t, axis, 200, [&](glm::dvec3 d) { return std::exp(-tau * glm::length(d) / d.z); });
}

} // namespace focal::test

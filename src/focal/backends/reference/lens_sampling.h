#pragma once
// Stratified samples on the thin lens (docs/design.md §6).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <focal/core/rng.h>

namespace focal::reference {

/// Shirley–Chiu concentric map of the unit square onto the unit disk (area-preserving, so
/// strata of the square stay strata of the disk).
inline glm::dvec2 concentric_disk(double u, double v) {
  const double a = 2.0 * u - 1.0, b = 2.0 * v - 1.0;
  if (a == 0.0 && b == 0.0) return {0.0, 0.0};
  double r, phi;
  if (std::abs(a) > std::abs(b)) {
    r = a;
    phi = (std::numbers::pi / 4.0) * (b / a);
  } else {
    r = b;
    phi = (std::numbers::pi / 2.0) - (std::numbers::pi / 4.0) * (a / b);
  }
  return {r * std::cos(phi), r * std::sin(phi)};
}

/// Polar map of the unit square onto the plane with a Gaussian density of per-axis standard
/// deviation 1/2, the unit disk's (an apodized aperture, docs/design.md §6): the radius from
/// the inverse of the Rayleigh distribution, so strata of the square stay equal-mass regions.
inline glm::dvec2 gaussian_disk(double u, double v) {
  const double r = 0.5 * std::sqrt(-2.0 * std::log1p(-std::min(u, 1.0 - 1e-16)));
  const double phi = 2.0 * std::numbers::pi * v;
  return {r * std::cos(phi), r * std::sin(phi)};
}

/// The stratified grid used for K requested samples: ceil(√K) × ceil(K / ceil(√K)) strata,
/// so at least K samples are taken and each stratum gets exactly one.
struct LensGrid {
  int nx = 1, ny = 1;
  explicit LensGrid(int samples) {
    nx = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(samples < 1 ? 1 : samples))));
    ny = (samples + nx - 1) / nx;
    if (ny < 1) ny = 1;
  }
  int count() const { return nx * ny; }
  /// Lens sample `s` of pixel `pixel` on the unit disk (or the Gaussian of its variance), jittered in its stratum from
  /// a hash of (seed, pixel, s): independent of threads.
  glm::dvec2 sample(std::uint64_t seed, std::uint64_t pixel, int s, bool gaussian = false) const {
    const double jx = hash_to_unit(seed, pixel, static_cast<std::uint64_t>(s), 0);
    const double jy = hash_to_unit(seed, pixel, static_cast<std::uint64_t>(s), 1);
    const double u = ((s % nx) + jx) / nx, v = ((s / nx) + jy) / ny;
    return gaussian ? gaussian_disk(u, v) : concentric_disk(u, v);
  }
};

/// A progressive sequence on the lens for adaptive sampling: the first two dimensions of
/// Sobol's sequence, a (0, 2)-sequence in base 2, so every prefix of 2^m points has exactly one
/// point in each of the 2^m elementary intervals of area 2^−m (strata of any aspect): a pixel
/// that stops after any power of two has stratified samples. Each pixel's points get their own
/// random digital shift (XOR of the 32-bit coordinates), which keeps that property, leaves each
/// point uniform on the square and decorrelates neighbouring pixels. Written
/// here rather than taken from a library: the per-pixel shift needs point i directly, which the
/// sequential Sobol engines (Boost.Random's sobol) do not give.
struct ProgressiveLens {
  /// Point i of the unshifted sequence, as 32-bit fractions: the van der Corput radical
  /// inverse, and Sobol's second dimension (direction numbers v_{k+1} = v_k ^ (v_k >> 1)).
  static constexpr std::uint32_t radical_inverse(std::uint32_t i) {
    i = (i << 16) | (i >> 16);
    i = ((i & 0x00ff00ffU) << 8) | ((i & 0xff00ff00U) >> 8);
    i = ((i & 0x0f0f0f0fU) << 4) | ((i & 0xf0f0f0f0U) >> 4);
    i = ((i & 0x33333333U) << 2) | ((i & 0xccccccccU) >> 2);
    return ((i & 0x55555555U) << 1) | ((i & 0xaaaaaaaaU) >> 1);
  }
  static constexpr std::uint32_t sobol_second(std::uint32_t i) {
    std::uint32_t r = 0;
    for (std::uint32_t v = 1U << 31; i != 0; i >>= 1, v ^= v >> 1)
      if ((i & 1U) != 0) r ^= v;
    return r;
  }
  /// Lens sample `s` of pixel `pixel` on the unit disk (or the Gaussian of its variance).
  static glm::dvec2 sample(std::uint64_t seed, std::uint64_t pixel, int s, bool gaussian = false) {
    const std::uint64_t shift = mix64(seed ^ mix64(pixel ^ 0x5851F42D4C957F2Dull));
    const auto i = static_cast<std::uint32_t>(s);
    constexpr double k_unit = 1.0 / 4294967296.0;
    const double u = ((radical_inverse(i) ^ static_cast<std::uint32_t>(shift)) + 0.5) * k_unit;
    const double v = ((sobol_second(i) ^ static_cast<std::uint32_t>(shift >> 32)) + 0.5) * k_unit;
    return gaussian ? gaussian_disk(u, v) : concentric_disk(u, v);
  }
};

/// A thin-lens ray in view space (docs/design.md §6): from lens point l (plane z = 0) through the
/// pixel's focal point q = z_f·dir_p; `at(z)` is its point at view depth z.
struct LensRay {
  glm::dvec3 lens{0.0};
  glm::dvec3 step{0.0}; ///< (q − l) / z_f: the change per unit of view depth

  LensRay(glm::dvec3 focal_point, double focus_depth, glm::dvec2 lens_point)
      : lens(lens_point.x, lens_point.y, 0.0), step((focal_point - lens) / focus_depth) {}
  glm::dvec3 at(double depth) const { return lens + depth * step; }
};

} // namespace focal::reference

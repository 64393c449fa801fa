// Camera keys move on an orbit about the target.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <focal/animation/camera_orbit.h>

namespace focal {

namespace {
constexpr Interpolation k_modes[] = {Interpolation::step, Interpolation::linear, Interpolation::smooth,
                                     Interpolation::catmull_rom};
const glm::dvec3 k_up{0.0, 0.0, 1.0};
} // namespace

TEST(CameraOrbit, KeepsTheDistanceToTheTarget) {
  const std::vector<double> times{0.0, 1.0, 2.5, 3.0};
  const double r = 300.0;
  const std::vector<glm::dvec3> offsets{{r, 0, 0}, {0, r, 0}, {-r * 0.6, 0, r * 0.8}, {0, -r * 0.8, -r * 0.6}};
  for (Interpolation mode : k_modes)
    for (double t = 0.0; t <= 3.0; t += 0.05)
      EXPECT_NEAR(glm::length(orbit_offset(times, offsets, k_up, mode, t)), r, 1e-9) << to_string(mode) << " t " << t;
}

TEST(CameraOrbit, PassesThroughItsKeys) {
  const std::vector<double> times{0.0, 1.0, 2.0};
  const std::vector<glm::dvec3> offsets{{100, 0, 20}, {0, 50, -10}, {-30, -30, 5}};
  for (Interpolation mode : k_modes)
    for (std::size_t i = 0; i < times.size(); ++i) {
      const glm::dvec3 o = orbit_offset(times, offsets, k_up, mode, times[i]);
      EXPECT_NEAR(glm::length(o - offsets[i]), 0.0, 1e-9) << to_string(mode) << " key " << i;
    }
}

TEST(CameraOrbit, LinearQuarterTurnIsHalfWayRoundNotThroughTheMiddle) {
  const std::vector<double> times{0.0, 1.0};
  const std::vector<glm::dvec3> offsets{{200, 0, 0}, {0, 200, 0}};
  const glm::dvec3 mid = orbit_offset(times, offsets, k_up, Interpolation::linear, 0.5);
  const double s = 200.0 / std::sqrt(2.0);
  EXPECT_NEAR(mid.x, s, 1e-9);
  EXPECT_NEAR(mid.y, s, 1e-9);
  EXPECT_NEAR(mid.z, 0.0, 1e-9);
}

TEST(CameraOrbit, TurnsTheShorterWayRound) {
  // from 170° to −170° about the pole: through 180°, not back through 0°
  const double a = 170.0 * std::numbers::pi / 180.0;
  const std::vector<double> times{0.0, 1.0};
  const std::vector<glm::dvec3> offsets{{std::cos(a), std::sin(a), 0}, {std::cos(a), -std::sin(a), 0}};
  const glm::dvec3 mid = orbit_offset(times, offsets, k_up, Interpolation::linear, 0.5);
  EXPECT_NEAR(mid.x, -1.0, 1e-9);
  EXPECT_NEAR(mid.y, 0.0, 1e-9);
}

TEST(CameraOrbit, ChangesDistanceAlongTheWayWhenTheKeysDo) {
  const std::vector<double> times{0.0, 1.0};
  const std::vector<glm::dvec3> offsets{{100, 0, 0}, {0, 0, 300}};
  EXPECT_NEAR(glm::length(orbit_offset(times, offsets, k_up, Interpolation::linear, 0.5)), 200.0, 1e-9);
}

} // namespace focal

#include <focal/animation/camera_orbit.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include <focal/core/check.h>

namespace focal {

namespace {

// An orthonormal frame (a, b, pole): azimuth is measured from a towards b.
struct PoleFrame {
  glm::dvec3 a, b, n;
  explicit PoleFrame(glm::dvec3 pole) : n(glm::normalize(pole)) {
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    a = glm::normalize(glm::cross(helper, n));
    b = glm::cross(n, a);
  }
};

} // namespace

glm::dvec3 orbit_offset(std::span<const double> times, std::span<const glm::dvec3> offsets, glm::dvec3 pole,
                        Interpolation mode, double t) {
  FOCAL_CHECK(!offsets.empty() && offsets.size() == times.size());
  FOCAL_CHECK(glm::length(pole) > 0.0);
  const PoleFrame frame(pole);
  std::vector<double> distance, azimuth, elevation;
  for (const glm::dvec3& o : offsets) {
    const double r = glm::length(o);
    FOCAL_CHECK(r > 0.0);
    const double x = glm::dot(o, frame.a), y = glm::dot(o, frame.b), z = glm::dot(o, frame.n);
    double az = std::atan2(y, x);
    if (!azimuth.empty()) { // unwrap: the shorter way round from the previous key
      const double prev = azimuth.back();
      az = prev + std::remainder(az - prev, 2.0 * std::numbers::pi);
    }
    distance.push_back(r);
    azimuth.push_back(az);
    elevation.push_back(std::asin(std::clamp(z / r, -1.0, 1.0)));
  }
  const double r = interpolate(times, distance, mode, t);
  const double az = interpolate(times, azimuth, mode, t);
  const double el = interpolate(times, elevation, mode, t);
  return r * (std::cos(el) * (std::cos(az) * frame.a + std::sin(az) * frame.b) + std::sin(el) * frame.n);
}

} // namespace focal

// The occlusion cone (docs/design.md §2.1): the headlight's taps and path factor, where the
// taps go under a light off the view axis, and the light's validation.
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <focal/core/error.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/occlusion_cone.h>

#include "support/cone_quadrature.h"
#include "support/test_volumes.h"

namespace focal {

namespace {

constexpr double k_pi = 3.14159265358979323846;

ShadingSettings directional(float angle, glm::dvec3 light, int grid = 4) {
  ShadingSettings s;
  s.occlusion = OcclusionModel::directional;
  s.occlusion_angle = angle;
  s.occlusion_light = light;
  s.occlusion_grid = grid;
  return s;
}

// The mean of |d| / d_z over the cone's rays (support/cone_quadrature.h).
double cone_mean_path(double t, glm::dvec3 axis, int n) {
  return test::cone_mean(t, axis, n, [](glm::dvec3 d) { return glm::length(d) / d.z; });
}

} // namespace

TEST(OcclusionCone, HeadlightTapsAreTheDisksGridPoints) {
  const OcclusionCone cone = occlusion_cone(directional(45.0f, {0.0, 0.0, 1.0}));
  ASSERT_EQ(cone.taps.size(), 12u); // the 4 × 4 grid's cells inside the unit disk
  for (const glm::vec2 t : cone.taps) {
    EXPECT_LE(glm::dot(t, t), 1.0f);
    EXPECT_FLOAT_EQ(std::abs(t.x) * 4.0f, std::round(std::abs(t.x) * 4.0f)); // ±1/4, ±3/4
  }
  EXPECT_EQ(cone.shear, glm::dvec2(0.0));
  EXPECT_DOUBLE_EQ(cone.path_factor, cone_path_factor(1.0));
  EXPECT_NEAR(cone_path_factor(1.0), cone_mean_path(1.0, {0.0, 0.0, 1.0}, 400), 1e-4);
}

TEST(OcclusionCone, OneTapFollowsTheLightInPixelAxes) {
  // one tap: the cone's axis, which crosses the slice one unit nearer at (x/z, y/z) view
  // units from the pixel's ray; pixel y grows downwards
  const glm::dvec3 light(0.5, -0.25, 1.0);
  const OcclusionCone cone = occlusion_cone(directional(20.0f, light, 1));
  ASSERT_EQ(cone.taps.size(), 1u);
  const double t = std::tan(20.0 * k_pi / 180.0);
  EXPECT_NEAR(cone.taps[0].x, 0.5 / t, 1e-5);
  EXPECT_NEAR(cone.taps[0].y, 0.25 / t, 1e-5);
  EXPECT_EQ(cone.shear, glm::dvec2(0.5, -0.25));
}

TEST(OcclusionCone, TiltedConeIsStretchedAwayFromTheAxis) {
  // light 40° to the right, θ = 30°: the rays on the far side cross the nearer slice at
  // tan 70°, those on the near side at tan 10°: the disk's image is offset and stretched
  const OcclusionCone cone = occlusion_cone(directional(30.0f, {std::sin(0.698132), 0.0, std::cos(0.698132)}, 8));
  const double t = std::tan(30.0 * k_pi / 180.0);
  double lo = 1e9, hi = -1e9, y_lo = 1e9, y_hi = -1e9;
  for (const glm::vec2 w : cone.taps)
    lo = std::min(lo, w.x * t), hi = std::max(hi, w.x * t), y_lo = std::min(y_lo, w.y * t),
    y_hi = std::max(y_hi, w.y * t);
  EXPECT_GT(lo, std::tan(10.0 * k_pi / 180.0) - 0.01); // the grid's outer cells are inside the rim
  EXPECT_LT(hi, std::tan(70.0 * k_pi / 180.0));
  EXPECT_GT(hi - std::tan(40.0 * k_pi / 180.0), std::tan(40.0 * k_pi / 180.0) - lo); // stretched outwards
  EXPECT_NEAR(y_hi, -y_lo, 1e-5); // symmetric about the plane of the tilt
  EXPECT_NEAR(cone.path_factor, cone_mean_path(t, glm::normalize(glm::dvec3(0.642788, 0.0, 0.766044)), 400), 1e-3);
  EXPECT_GT(cone.path_factor, cone_path_factor(t)); // longer paths than the headlight's
}

TEST(OcclusionCone, LightIsValidatedNamingTheKey) {
  const Volume volume = test::make_volume({8, 8, 8}, glm::dvec3(1.0), [](int, int, int) { return 1.0f; });
  Scene scene = test::axis_scene(volume, 40.0, 16, test::step_tf(0.0, 0.5, {1, 1, 1, 0.1f}));
  const auto location = [&](const Scene& s) -> std::string {
    try {
      prepare_frame(s, volume);
    } catch (const InputError& e) {
      return e.location();
    }
    return "";
  };
  scene.shading.occlusion_light = {1.0, 0.0, 0.0}; // not on the viewer's side
  EXPECT_EQ(location(scene), "shading.occlusion_light");
  scene.shading.occlusion_light = {1.0, 0.0, 1.0}; // 45° off the axis: fine while occlusion is off
  EXPECT_EQ(location(scene), "");
  scene.shading.occlusion = OcclusionModel::directional;
  scene.shading.occlusion_angle = 40.0f;
  EXPECT_EQ(location(scene), "");
  scene.shading.occlusion_angle = 45.0f; // 45° + 45°: the cone reaches the image plane
  EXPECT_EQ(location(scene), "shading.occlusion_light");
}

} // namespace focal

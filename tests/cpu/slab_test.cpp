// Analytic oracles for the slice renderer without depth of field (docs/design.md §2–3).
#include <algorithm>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/frame/frame_setup.h>

#include "support/test_volumes.h"

namespace focal {

namespace {
// A homogeneous slab: 5×5×21 voxels of value 1, seen along −z through its 20-unit depth.
struct Slab {
  Volume volume = test::make_volume({5, 5, 21}, glm::dvec3(1.0), [](int, int, int) { return 1.0f; });
  glm::vec4 rgba{0.8f, 0.4f, 0.2f, 0.05f};
  Scene scene = test::axis_scene(volume, 80.0, 33, test::step_tf(0.0, 0.5, rgba));
};
} // namespace

TEST(SliceRenderer, HomogeneousSlabGivesAnalyticTransmittanceAndColour) {
  Slab slab;
  const Image image = cpu::make_cpu_renderer()->render(slab.scene, slab.volume).image;
  const FrameSetup frame = prepare_frame(slab.scene, slab.volume);
  // the centre pixel (16,16) looks straight down the optical axis: |dir| = 1, and every
  // slice of the plan lies inside the slab
  const int slices = frame.plan.slice_count();
  ASSERT_EQ(slices, 41); // depths 60..80 at Δ = 0.5, anchored on the centre (z_f = 70)
  const double transmittance = std::pow(1.0 - slab.rgba.a, slices * frame.plan.delta / frame.shading.reference_length);
  const glm::vec4 p = image.at(16, 16);
  EXPECT_NEAR(p.a, 1.0 - transmittance, 1e-5);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], slab.rgba[c] * (1.0 - transmittance), 1e-5);
  // the continuous answer for the 20-unit slab, within one slice of discretisation
  EXPECT_NEAR(p.a, 1.0 - std::pow(1.0 - slab.rgba.a, 20.0), slab.rgba.a * 1.5);
}

TEST(SliceRenderer, OpacityCorrectionKeepsSlabTransmittanceWhenSlicesHalve) {
  Slab slab;
  auto renderer = cpu::make_cpu_renderer();
  const Image coarse = renderer->render(slab.scene, slab.volume).image;
  slab.scene.render.slice_distance = 0.25;
  const Image fine = renderer->render(slab.scene, slab.volume).image;
  // 41 vs 81 slices: total path 20.5 vs 20.25 units
  const double expected = std::pow(1.0 - slab.rgba.a, 20.25) - std::pow(1.0 - slab.rgba.a, 20.5);
  EXPECT_NEAR(coarse.at(16, 16).a - fine.at(16, 16).a, expected, 1e-5);
}

TEST(SliceRenderer, OutsideTheVolumeIsTransparent) {
  Slab slab;
  const Image image = cpu::make_cpu_renderer()->render(slab.scene, slab.volume).image;
  EXPECT_EQ(image.at(0, 0).a, 0.0f);
  EXPECT_EQ(image.at(32, 32).a, 0.0f);
}

TEST(SliceRenderer, EarlyTerminationStopsAtOpaque) {
  Slab slab;
  slab.rgba.a = 0.9f;
  slab.scene.transfer_function = test::step_tf(0.0, 0.5, slab.rgba);
  const Image image = cpu::make_cpu_renderer()->render(slab.scene, slab.volume).image;
  EXPECT_GE(image.at(16, 16).a, 0.99f);
  EXPECT_LE(image.at(16, 16).a, 1.0f);
}

TEST(SliceRenderer, NanVoxelsAreTransparent) {
  Volume v = test::make_volume({5, 5, 21}, glm::dvec3(1.0),
                               [](int, int, int k) { return k < 10 ? std::numeric_limits<float>::quiet_NaN() : 1.0f; });
  EXPECT_EQ(v.range.min, 1.0);
  Scene scene = test::axis_scene(v, 80.0, 33, test::step_tf(0.0, 0.5, {1, 1, 1, 0.05f}));
  const Image image = cpu::make_cpu_renderer()->render(scene, v).image;
  for (const auto& p : image.pixels) {
    ASSERT_TRUE(std::isfinite(p.a) && std::isfinite(p.r));
    ASSERT_LE(p.a, 1.0f);
  }
  EXPECT_GT(image.at(16, 16).a, 0.0f);
}

TEST(SliceRenderer, PhongLightsSurfacesFacingTheEye) {
  // a sphere: its centre faces the eye (n·l = 1), its rim is grazing (n·l → 0)
  Volume v = test::make_volume({41, 41, 41}, glm::dvec3(1.0), [](int i, int j, int k) {
    const double r = std::sqrt((i - 20.0) * (i - 20.0) + (j - 20.0) * (j - 20.0) + (k - 20.0) * (k - 20.0));
    return static_cast<float>(std::clamp(15.0 - r, 0.0, 1.0));
  });
  Scene scene = test::axis_scene(v, 120.0, 65, test::step_tf(0.4, 0.1, {1, 1, 1, 1}));
  scene.shading.model = ShadingModel::phong;
  scene.shading.ambient = 0.1f, scene.shading.diffuse = 0.9f, scene.shading.specular = 0.0f;
  const Image image = cpu::make_cpu_renderer()->render(scene, v).image;
  const glm::vec4 centre = image.at(32, 32);
  EXPECT_NEAR(centre.r, 1.0f, 0.03f); // k_a + k_d·1
  // halfway to the rim the normal tilts by ~30° or more: darker
  int rim_x = 32;
  while (rim_x < 64 && image.at(rim_x + 1, 32).a > 0.99f) ++rim_x;
  EXPECT_LT(image.at(rim_x, 32).r, 0.6f);
  EXPECT_GT(rim_x, 40);
}

} // namespace focal

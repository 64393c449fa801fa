// Precomputed gradients (the paper measures both options).
#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/backends/cpu/volume_sampler.h>
#include <focal/volume/procedural.h>

#include "support/test_volumes.h"

namespace focal {

TEST(GradientField, EqualsOnTheFlyGradientsAtVoxelCentres) {
  const Volume v = test::make_volume({9, 7, 5}, {0.5, 1.0, 2.0},
                                     [](int i, int j, int k) { return static_cast<float>(i * i + 3 * j - k * j); });
  const cpu::GradientField field(v);
  const cpu::VolumeSampler sampler(v);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 9; ++i) {
        const glm::vec3 u(i, j, static_cast<float>(k));
        const glm::vec3 a = field.gradient(u), b = sampler.gradient(u);
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(a[c], b[c], 1e-4f * (1.0f + std::abs(b[c]))) << i << j << k;
      }
  // interior: the analytic derivative of i² in index units, divided by spacing 0.5
  EXPECT_NEAR(field.gradient({4, 3, 2}).x, 2.0f * 4.0f / 0.5f, 1e-4f);
}

TEST(GradientField, PrecomputedAndOnTheFlyRenderTheSameImage) {
  const Volume v = make_demo_volume(48);
  Scene scene = make_demo_scene();
  scene.render.width = scene.render.height = 48;
  scene.dof.focus = v.geometry.world_center();
  auto renderer = cpu::make_cpu_renderer();
  const Image fly = renderer->render(scene, v);
  scene.shading.gradients = GradientMode::precomputed;
  const Image pre = renderer->render(scene, v);
  double max_diff = 0.0;
  for (std::size_t i = 0; i < fly.pixels.size(); ++i)
    for (int c = 0; c < 4; ++c)
      max_diff = std::max(max_diff, static_cast<double>(std::abs(fly.pixels[i][c] - pre.pixels[i][c])));
  // a one-voxel central difference of the trilinear field is the trilinear interpolation of the
  // voxel-centre differences, up to float rounding
  EXPECT_LT(max_diff, 1e-4);
}

} // namespace focal

// Precomputed gradients (the paper measures both options).
#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/frame/demo_scene.h>
#include <focal/volume/gradient_field.h>
#include <focal/volume/volume_sampler.h>

#include "support/test_volumes.h"

namespace focal {

TEST(GradientField, MatchesOnTheFlyGradientsAtVoxelCentresWithinHalfAStep) {
  const Volume v = test::make_volume({9, 7, 5}, {0.5, 1.0, 2.0},
                                     [](int i, int j, int k) { return static_cast<float>(i * i + 3 * j - k * j); });
  const GradientField field(v);
  const VolumeSampler sampler(v);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 7; ++j)
      for (int i = 0; i < 9; ++i) {
        const glm::vec3 u(i, j, static_cast<float>(k));
        const glm::vec3 a = field.gradient(u), b = sampler.gradient(u);
        for (int c = 0; c < 3; ++c)
          ASSERT_NEAR(a[c], b[c], 0.5f * field.step()[c] + 1e-4f * (1.0f + std::abs(b[c]))) << i << j << k;
      }
  // float data: 10-bit levels over the largest component (x: (8² − 6²) / (2·0.5) = 28)
  EXPECT_NEAR(field.step().x, 28.0f / GradientField::k_max_level, 1e-6f);
  // interior: the analytic derivative of i² in index units, divided by spacing 0.5
  EXPECT_NEAR(field.gradient({4, 3, 2}).x, 2.0f * 4.0f / 0.5f, 0.5f * field.step().x);
}

TEST(GradientField, EightBitDifferencesAreExact) {
  Volume v = test::make_volume({11, 6, 5}, {0.7, 1.0, 2.5}, [](int, int, int) { return 0.0f; });
  v.voxels = VoxelBuffer(VoxelType::uint8, v.geometry.voxel_count());
  std::uint8_t* p = v.voxels.data<std::uint8_t>();
  for (std::size_t i = 0; i < v.voxels.size(); ++i) p[i] = static_cast<std::uint8_t>((i * 97 + (i >> 3) * 31) & 0xFF);
  v.voxels.set_mapping(2.0f, -100.0f); // a rescale: still one level per stored unit
  v.update_range();
  const GradientField field(v);
  const VolumeSampler sampler(v);
  for (int k = 0; k < 5; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 11; ++i) {
        const glm::vec3 u(i, j, static_cast<float>(k));
        const glm::vec3 a = field.gradient(u), b = sampler.gradient(u);
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(a[c], b[c], 1e-5f * (1.0f + std::abs(b[c]))) << i << j << k;
      }
}

TEST(GradientField, PrecomputedAndOnTheFlyRenderTheSameImage) {
  const Volume v = make_demo_volume(48);
  Scene scene = make_demo_scene();
  scene.render.width = scene.render.height = 48;
  scene.dof.focus = v.geometry.world_center();
  auto renderer = cpu::make_cpu_renderer();
  const Image fly = renderer->render(scene, v).image;
  scene.shading.gradients = GradientMode::precomputed;
  const Image pre = renderer->render(scene, v).image;
  double max_diff = 0.0;
  for (std::size_t i = 0; i < fly.pixels.size(); ++i)
    for (int c = 0; c < 4; ++c)
      max_diff = std::max(max_diff, static_cast<double>(std::abs(fly.pixels[i][c] - pre.pixels[i][c])));
  // a one-voxel central difference of the trilinear field is the trilinear interpolation of the
  // voxel-centre differences; the demo is float data, so the stored differences carry the
  // 10-bit quantisation (≤ 0.1 % of the largest gradient): 8-bit images cannot tell
  EXPECT_LT(max_diff, 2e-3);
}

} // namespace focal

// The reference's Monte Carlo occlusion (docs/design.md §2.1, §6) against the closed form of
// a homogeneous slab, and the reference image against the slice renderer's.
#include <cmath>

#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/backends/reference/cone_occlusion.h>
#include <focal/backends/reference/reference_renderer.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/metrics.h>
#include <focal/frame/occlusion_cone.h>
#include <focal/frame/sample_shader.h>

#include "support/cone_quadrature.h"
#include "support/image_asserts.h"
#include "support/sample_scenes.h"
#include "support/test_volumes.h"

namespace focal {

TEST(ConeOcclusion, SlabGivesTheConeAveragedTransmittance) {
  // a homogeneous volume: from a sample 15 units under its top face every cone ray leaves
  // through that face (the sides are 32 units away, the cone's radius there 15·tan θ)
  const Volume volume = test::make_volume({65, 65, 21}, glm::dvec3(1.0), [](int, int, int) { return 1.0f; });
  const float alpha = 0.05f;
  Scene scene = test::axis_scene(volume, 80.0, 33, test::step_tf(0.0, 0.5, {1, 1, 1, alpha}));
  scene.shading.occlusion = OcclusionModel::directional;
  scene.render.slice_distance = 0.05; // the march's step: its last partial step is the error
  for (const float angle : {20.0f, 45.0f, 70.0f}) {
    scene.shading.occlusion_angle = angle;
    const FrameSetup frame = prepare_frame(scene, volume);
    const SampleShader shader(frame, volume, nullptr, nullptr);
    const reference::ConeOcclusion occlusion(frame, volume, shader, reference::ConeOcclusion::k_max_rays);
    const double depth = angle > 60.0f ? 5.0 : 15.0; // at 70° the cone is 2.7× as wide as deep
    const glm::vec3 sample(32.0f, 32.0f, static_cast<float>(20.0 - depth));
    double mean = 0.0;
    constexpr int k_keys = 16;
    for (int key = 0; key < k_keys; ++key) mean += occlusion(sample, {0.0f, 0.0f, -1.0f}, key) / k_keys;
    const double sigma = -std::log(1.0 - alpha) / frame.shading.reference_length;
    const double expected = slab_cone_transmittance(sigma * depth, occlusion.cone().tan_theta);
    EXPECT_NEAR(mean, expected, 0.004) << angle;
    // and not the transmittance straight up, which it exceeds by the cone's longer paths
    EXPECT_LT(mean, std::exp(-sigma * depth)) << angle;
  }
}

TEST(ConeOcclusion, SlabUnderATiltedLightGivesItsConeAverage) {
  // the light 30° to the right of the view axis, θ = 40°: every ray from 5 units under the
  // top leaves through it (5 · tan 70° = 13.7 units sideways)
  const Volume volume = test::make_volume({65, 65, 21}, glm::dvec3(1.0), [](int, int, int) { return 1.0f; });
  const float alpha = 0.05f;
  Scene scene = test::axis_scene(volume, 80.0, 33, test::step_tf(0.0, 0.5, {1, 1, 1, alpha}));
  scene.shading.occlusion = OcclusionModel::directional;
  scene.shading.occlusion_angle = 40.0f;
  scene.shading.occlusion_light = {std::sin(0.5235988), 0.0, std::cos(0.5235988)};
  scene.render.slice_distance = 0.05;
  const FrameSetup frame = prepare_frame(scene, volume);
  const SampleShader shader(frame, volume, nullptr, nullptr);
  const reference::ConeOcclusion occlusion(frame, volume, shader, reference::ConeOcclusion::k_max_rays);
  const double depth = 5.0, sigma = -std::log(1.0 - alpha) / frame.shading.reference_length;
  const glm::vec3 sample(32.0f, 32.0f, static_cast<float>(20.0 - depth));
  double mean = 0.0;
  constexpr int k_keys = 16;
  for (int key = 0; key < k_keys; ++key) mean += occlusion(sample, {0.0f, 0.0f, -1.0f}, key) / k_keys;
  const double tilted =
      test::tilted_slab_transmittance(sigma * depth, occlusion.cone().tan_theta, scene.shading.occlusion_light);
  EXPECT_NEAR(mean, tilted, 0.004);
  // the headlight's cone gives more light: its paths through the slab are shorter
  EXPECT_GT(slab_cone_transmittance(sigma * depth, occlusion.cone().tan_theta), tilted + 0.01);
}

TEST(ConeOcclusion, ReferenceImageIsCloseToTheSliceRenderers) {
  const test::TestCase c = test::demo_case(64, 48);
  Scene scene = c.scene;
  scene.shading.occlusion = OcclusionModel::directional;
  scene.dof.enabled = false;
  const Image slices = cpu::make_cpu_renderer()->render(scene, *c.volume).image;
  const Image reference = reference::make_reference_renderer()->render(scene, *c.volume).image;
  Scene plain = scene;
  plain.shading.occlusion = OcclusionModel::none;
  const Image none = cpu::make_cpu_renderer()->render(plain, *c.volume).image;
  // closer to the Monte Carlo occlusion than the image without occlusion is (the rest is the
  // slice model's: a disk mean per slice spreads the shadow as √n slices, the cone as n;
  // docs/design.md §2.1)
  const double with = psnr_db(slices, reference), without = psnr_db(none, reference);
  EXPECT_GT(with, without + 4.0) << with << " dB against " << without << " dB"; // 24.4 and 18.7 dB
  EXPECT_GT(with, 23.0);
  // one buffer per cone ray spreads the shadow as the cone does: closer still
  Scene rays = scene;
  rays.shading.occlusion_gather = OcclusionGather::rays;
  const double along_rays = psnr_db(cpu::make_cpu_renderer()->render(rays, *c.volume).image, reference);
  EXPECT_GT(along_rays, with + 1.0) << along_rays << " dB against the disk's " << with << " dB"; // 25.9, 24.4
  // under a light 25° to the left and up the shadows move, and they move alike: the change
  // the light makes to the slice image follows the change it makes to the reference's
  // (correlation 0.66 on the demo at 128²; the slices' change is 1.6× as large there: their
  // shadows are sharper, a disk mean per slice spreading them as √n slices)
  Scene lit = scene;
  lit.shading.occlusion_light = glm::normalize(glm::dvec3(-0.5, 0.5, 1.0));
  const Image lit_slices = cpu::make_cpu_renderer()->render(lit, *c.volume).image;
  const Image lit_reference = reference::make_reference_renderer()->render(lit, *c.volume).image;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < slices.pixels.size(); ++i)
    for (int ch = 0; ch < 3; ++ch) {
      const double x = lit_slices.pixels[i][ch] - slices.pixels[i][ch];
      const double y = lit_reference.pixels[i][ch] - reference.pixels[i][ch];
      sxy += x * y, sxx += x * x, syy += y * y;
    }
  ASSERT_GT(syy, 0.0);
  const double correlation = sxy / std::sqrt(sxx * syy);
  EXPECT_GT(correlation, 0.25); // 0.36 here (64 × 48, the reference's 64 rays per sample)
  EXPECT_GT(psnr_db(lit_slices, lit_reference), psnr_db(none, lit_reference) + 2.0);
}

} // namespace focal

// Multidirectional occlusion in the slice renderer (shading.occlusion_light, docs/design.md
// §2.1): a slab under a tilted cone, and a shadow that moves away from the light by the
// distance its rays travel sideways.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/backends/cpu/occlusion_field.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/occlusion_cone.h>
#include <focal/frame/sample_shader.h>

#include "support/cone_quadrature.h"
#include "support/test_volumes.h"

namespace focal {

namespace {

constexpr double k_pi = 3.14159265358979323846;

glm::dvec3 light_at(double degrees_right, double degrees_up) {
  const double x = std::tan(degrees_right * k_pi / 180.0), y = std::tan(degrees_up * k_pi / 180.0);
  return glm::normalize(glm::dvec3(x, y, 1.0));
}

cpu::OcclusionField sweep(const Scene& scene, const Volume& volume, FrameSetup& frame) {
  frame = prepare_frame(scene, volume);
  const SampleShader shader(frame, volume, nullptr, nullptr);
  cpu::OcclusionField field;
  field.compute(frame, shader, volume.geometry);
  return field;
}

} // namespace

TEST(OcclusionLight, SlabUnderATiltedConeGivesItsMeanPath) {
  // a homogeneous 65 × 65 × 21 volume seen down −z from 80 units above its centre, its top
  // face at depth 70; the light 25° to the right and 10° up, θ = 30°: from 12 units under
  // the top every ray leaves through it (12 · tan 57° = 18.5 units sideways, the sides 32 away)
  const Volume volume = test::make_volume({65, 65, 21}, glm::dvec3(1.0), [](int, int, int) { return 1.0f; });
  const float alpha = 0.05f;
  Scene scene = test::axis_scene(volume, 80.0, 65, test::step_tf(0.0, 0.5, {1, 1, 1, alpha}));
  scene.shading.occlusion = OcclusionModel::directional;
  scene.shading.occlusion_angle = 30.0f;
  scene.shading.occlusion_light = light_at(25.0, 10.0);
  scene.render.slice_distance = 0.25;
  FrameSetup frame;
  const cpu::OcclusionField field = sweep(scene, volume, frame);
  const OcclusionCone cone = occlusion_cone(scene.shading);
  EXPECT_GT(cone.path_factor, cone_path_factor(cone.tan_theta) + 0.05); // tilted: longer paths
  const double top = 70.0, sigma = -std::log(1.0 - alpha) / frame.shading.reference_length;
  for (const double below : {4.0, 8.0, 12.0}) {
    int k = 0;
    while (frame.plan.depths[k] < top + below - 1e-9) ++k;
    int inside = 0;
    for (int j = 0; j < k; ++j) inside += frame.plan.depths[j] >= top - 1e-9 ? 1 : 0;
    const double o = field.at(k, 32.0, 32.0);
    EXPECT_NEAR(o, std::exp(-sigma * inside * frame.plan.delta * cone.path_factor), 3e-3) << below;
    const double continuous =
        test::tilted_slab_transmittance(sigma * below, cone.tan_theta, glm::normalize(scene.shading.occlusion_light));
    EXPECT_NEAR(o, continuous, 0.01) << below;
  }
}

TEST(OcclusionLight, ShadowMovesAwayFromTheLight) {
  // an opaque plate (z ≤ 3) under a thin opaque tile (x, y in [28, 36], z in [14, 15]), seen
  // from 80 units above; a narrow cone (θ = 5°), so the tile's shadow on the plate is its
  // own outline, moved by where the light's rays cross the tile's depth
  const Volume volume = test::make_volume({65, 65, 21}, glm::dvec3(1.0), [](int i, int j, int k) {
    const bool tile = i >= 28 && i <= 36 && j >= 28 && j <= 36 && (k == 14 || k == 15);
    return k <= 3 || tile ? 1.0f : 0.0f;
  });
  Scene scene = test::axis_scene(volume, 80.0, 65, test::step_tf(0.0, 0.5, {1, 1, 1, 0.95f}));
  scene.shading.occlusion = OcclusionModel::directional;
  scene.shading.occlusion_angle = 5.0f;
  scene.render.slice_distance = 0.25;
  // the shadow's centroid on the plate's first slice: the weight 1 − O over the image
  const auto shadow = [&](glm::dvec3 light, double& depth) {
    scene.shading.occlusion_light = light;
    FrameSetup frame;
    const cpu::OcclusionField field = sweep(scene, volume, frame);
    int k = 0;
    while (frame.plan.depths[k] < 90.0 - 4.0 - 1e-9) ++k; // the plate's α starts under z = 4
    depth = frame.plan.depths[k];
    double mass = 0.0, x = 0.0, y = 0.0;
    for (int j = 0; j < 65; ++j)
      for (int i = 0; i < 65; ++i) {
        const double w = 1.0 - field.at(k, i, j);
        mass += w, x += w * i, y += w * j;
      }
    EXPECT_GT(mass, 30.0);
    return glm::dvec2(x / mass, y / mass);
  };
  for (const OcclusionGather gather : {OcclusionGather::disk, OcclusionGather::rays}) {
    SCOPED_TRACE(std::string(to_string(gather)));
    scene.shading.occlusion_gather = gather;
    double depth = 0.0;
    const glm::dvec2 head = shadow({0.0, 0.0, 1.0}, depth);
    EXPECT_NEAR(head.x, 32.0, 0.5);
    EXPECT_NEAR(head.y, 32.0, 0.5);
    const FrameSetup frame = prepare_frame(scene, volume);
    const double tile = 90.0 - 14.5; // the tile's mid-depth
    for (const glm::dvec2 angles : {glm::dvec2(20.0, 0.0), glm::dvec2(0.0, 30.0), glm::dvec2(-15.0, -15.0)}) {
      const glm::dvec3 light = light_at(angles.x, angles.y);
      const glm::dvec2 moved = shadow(light, depth);
      // a plate point at depth z is in shadow where its ray toward the light meets the tile: h
      // nearer, ppu·h·(l_x/l_z, l_y/l_z)/(z − h) pixels from its own ray, y down
      const double h = depth - tile, scale = frame.view.pixels_per_unit * h / tile;
      const glm::dvec2 expected = head - scale * glm::dvec2(light.x / light.z, -light.y / light.z);
      EXPECT_NEAR(moved.x, expected.x, 0.75) << angles.x << ", " << angles.y;
      EXPECT_NEAR(moved.y, expected.y, 0.75) << angles.x << ", " << angles.y;
    }
  }
}

TEST(OcclusionLight, HeadlightDirectionIsTheDefault) {
  const Volume volume = test::make_volume({16, 16, 16}, glm::dvec3(1.0),
                                          [](int i, int j, int k) { return (i + j + k) % 5 == 0 ? 1.0f : 0.2f; });
  Scene scene = test::axis_scene(volume, 50.0, 32, test::step_tf(0.0, 0.5, {1, 0.8f, 0.6f, 0.3f}));
  scene.shading.occlusion = OcclusionModel::directional;
  auto renderer = cpu::make_cpu_renderer();
  const Image headlight = renderer->render(scene, volume).image;
  scene.shading.occlusion_light = {0.0, 0.0, 3.0}; // the same direction, longer
  EXPECT_EQ(renderer->render(scene, volume).image.pixels, headlight.pixels);
  scene.shading.occlusion_light = light_at(20.0, 0.0);
  EXPECT_NE(renderer->render(scene, volume).image.pixels, headlight.pixels);
}

} // namespace focal

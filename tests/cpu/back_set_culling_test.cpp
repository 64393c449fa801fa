// Occlusion culling of the DOF back set (kernels/back_set_culling.h): what it skips lies
// behind an opaque layer, and the image moves by no more than the bound it documents.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include <focal/backends/cpu/slice_compositor.h>
#include <focal/frame/demo_scene.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/metrics.h>
#include <focal/frame/post_process.h>
#include <focal/frame/sample_shader.h>
#include <focal/frame/segment_lengths.h>
#include <focal/kernels/back_set_culling.h>

#include "support/image_asserts.h"
#include "support/test_volumes.h"

namespace focal {

namespace {

// A 65×65×41 volume seen down −z from z = 90 (test::axis_scene): index z = k is at view depth
// 90 − k and the focus (the centre, z = 20) at depth 70, so z < 20 is the back set. A bright
// green layer at z = 4..6 lies behind a dark opaque plate at z = 17..19 covering
// |i − 32|, |j − 32| ≤ half.
struct Occluded {
  Volume volume;
  Scene scene;

  Occluded(int half, DofMode mode, double rate)
      : volume(test::make_volume({65, 65, 41}, glm::dvec3(1.0), [half](int i, int j, int k) {
          if (k >= 17 && k <= 19 && std::abs(i - 32) <= half && std::abs(j - 32) <= half) return 1.0f;
          if (k >= 4 && k <= 6) return 0.4f;
          return 0.0f;
        })) {
    TransferFunction tf;
    tf.tf1d.points = {{0.30, {0, 1, 0, 0}},   {0.35, {0, 1, 0, 0.6}}, {0.45, {0, 1, 0, 0.6}},
                      {0.50, {0.2, 0, 0, 0}}, {0.90, {0.2, 0, 0, 0}}, {0.95, {0.2, 0, 0, 1}}};
    scene = test::axis_scene(volume, 70.0, 129, tf);
    scene.dof.enabled = true;
    scene.dof.mode = mode;
    scene.dof.rate = rate;
    scene.dof.grid = 2;
  }

  Image render(bool cull) const {
    FrameSetup frame = prepare_frame(scene, volume);
    frame.cull_occluded = cull;
    const SampleShader shader(frame, volume, nullptr, nullptr);
    return cpu::composite_dof(frame, shader, volume.geometry);
  }
};

float max_difference(const Image& a, const Image& b) {
  float d = 0.0f;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(a.pixels[i][c] - b.pixels[i][c]));
  return d;
}

// What culling may take from the image (back_set_culling.h) is at most k_cull_transmittance +
// k_cull_leak of each culled sample's light, summed over the image; one pixel beside a culled
// region can lose more than that share of its own light, but not much more.
constexpr float k_max_difference = 2.0f * (k_cull_transmittance + k_cull_leak);

} // namespace

TEST(BlurSpreadVariance, ZeroWithoutBlur) {
  EXPECT_EQ(blur_spread_variance(0.0, 2), 0.0);
  EXPECT_EQ(blur_spread_variance(3.0, 1), 0.0) << "one tap at offset 0";
}

TEST(BlurSpreadVariance, MatchesTheGridFilterVariance) {
  // n = 2, r = 2: taps at ±1, whole pixels: variance 1 (docs/design.md §5: v(o) = o² for whole o)
  EXPECT_NEAR(blur_spread_variance(2.0, 2), 1.0, 1e-12);
  // r = 1: taps at ±0.5, each split half and half over two pixels: offsets −1, 0, 0, 1
  EXPECT_NEAR(blur_spread_variance(1.0, 2), 0.5, 1e-12);
  EXPECT_GT(blur_spread_variance(6.0, 4), blur_spread_variance(3.0, 4));
}

class CullingModes : public ::testing::TestWithParam<DofMode> {};

TEST_P(CullingModes, SkipsTheLayerBehindAWideOccluder) {
  const Occluded o(16, GetParam(), 0.1);
  const FrameSetup frame = prepare_frame(o.scene, o.volume);
  const SampleShader shader(frame, o.volume, nullptr, nullptr);
  std::vector<float> seg_storage;
  const std::vector<float>& seg = segment_lengths(frame, seg_storage);
  const SpanShader span(shader);
  BackSetCulling culling(frame, span, o.volume.geometry, seg);
  // the slice through the green layer's middle (z = 5, depth 85)
  const auto& depths = frame.plan.depths;
  const int k =
      static_cast<int>(std::min_element(depths.begin(), depths.end(),
                                        [](double a, double b) { return std::abs(a - 85.0) < std::abs(b - 85.0); }) -
                       depths.begin());
  ASSERT_GE(k, frame.plan.first_back);
  ASSERT_TRUE(culling.enabled());
  ASSERT_TRUE(culling.prepare(k)) << "the plate hides the layer's centre";
  culling.write_mask();
  const SkipTest centre = culling.skip(64, 64), edge = culling.skip(64, 2);
  EXPECT_GE(centre.values[0], centre.threshold) << "behind the plate's centre: culled";
  EXPECT_LT(edge.values[0], edge.threshold) << "beside the plate: kept";

  const Image on = o.render(true), off = o.render(false);
  EXPECT_LE(max_difference(on, off), k_max_difference);
  EXPECT_PSNR_AT_LEAST(on, off, 50.0);
  std::printf("culling on vs off: %.1f dB\n", psnr_db(on, off));
}

TEST_P(CullingModes, KeepsLightThatTheBlurSpreadsAroundASmallOccluder) {
  // a 9×9 plate: the blurred layer behind it reaches around its silhouette and under its
  // edge; culling the layer behind the plate without the blur's reach darkens that halo
  for (const double rate : {0.05, 0.2}) {
    const Occluded o(4, GetParam(), rate);
    const Image on = o.render(true), off = o.render(false);
    EXPECT_LE(max_difference(on, off), k_max_difference) << "rate " << rate;
    EXPECT_PSNR_AT_LEAST(on, off, 50.0);
    std::printf("rate %.2f: culling on vs off %.1f dB\n", rate, psnr_db(on, off));
  }
}

TEST_P(CullingModes, ZeroRateCullsLikeEarlyTermination) {
  const Occluded o(16, GetParam(), 0.0);
  const Image on = o.render(true), off = o.render(false);
  EXPECT_LE(max_difference(on, off), k_max_difference);
}

TEST_P(CullingModes, KeepsTheFarFacesOfAReliefFinerThanACell) {
  // The demo's back plate has a 4 mm checker relief, 8 px a period at 128²: the centres of
  // whole runs of 8×8 cells fall on its near faces. A cell counts as opaque only behind the
  // latest of its pixels, so the far faces between the centres stay (with the centres alone
  // they went missing in rectangular blocks at Δ/2 and Δ/4: 27 dB from the unculled image).
  const Volume v = make_demo_volume();
  Scene scene = make_demo_scene();
  scene.render.width = scene.render.height = 128;
  scene.dof.mode = GetParam();
  scene.dof.rate = 1e-4;
  const FrameSetup coarse = prepare_frame(scene, v);
  for (const double fraction : {0.5, 0.25}) {
    scene.render.slice_distance = coarse.plan.delta * fraction;
    FrameSetup frame = prepare_frame(scene, v);
    const SampleShader shader(frame, v, nullptr, nullptr);
    frame.cull_occluded = true;
    const Image on = finish_image(cpu::composite_dof(frame, shader, v.geometry), scene.render);
    frame.cull_occluded = false;
    const Image off = finish_image(cpu::composite_dof(frame, shader, v.geometry), scene.render);
    EXPECT_PSNR_AT_LEAST(on, off, 50.0) << "Δ × " << fraction;
    std::printf("Δ × %.2f: culling on vs off %.1f dB\n", fraction, psnr_db(on, off));
  }
}

INSTANTIATE_TEST_SUITE_P(BothModes, CullingModes, ::testing::Values(DofMode::paper, DofMode::calibrated),
                         [](const auto& mode) { return std::string(to_string(mode.param)); });

} // namespace focal

// The GL backend's speed-ups of the DOF frame that must not move the image: the separable
// grid filter (the same sum as the one-pass filter) and back-set occlusion culling by tiles
// (kernels/back_set_culling.h, backends/gl/culled_tiles.h: within the CPU's bound).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/backends/gl/culled_tiles.h>
#include <focal/backends/gl/gl_renderer.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/sample_shader.h>
#include <focal/frame/segment_lengths.h>

#include "gl_test_scenes.h"
#include "gl_test_support.h"
#include "support/test_volumes.h"

namespace focal::test {
namespace {

// As tests/cpu/back_set_culling_test.cpp: a 65×65×41 volume seen down −z, focus at its
// centre (z = 20); a bright green layer at z = 4..6 (back set) behind a dark opaque plate at
// z = 17..19 covering |i − 32|, |j − 32| ≤ half.
struct Occluded {
  Volume volume;
  Scene scene;

  Occluded(int half, DofMode mode, double rate)
      : volume(make_volume({65, 65, 41}, glm::dvec3(1.0), [half](int i, int j, int k) {
          if (k >= 17 && k <= 19 && std::abs(i - 32) <= half && std::abs(j - 32) <= half) return 1.0f;
          if (k >= 4 && k <= 6) return 0.4f;
          return 0.0f;
        })) {
    TransferFunction tf;
    tf.tf1d.points = {{0.30, {0, 1, 0, 0}},   {0.35, {0, 1, 0, 0.6}}, {0.45, {0, 1, 0, 0.6}},
                      {0.50, {0.2, 0, 0, 0}}, {0.90, {0.2, 0, 0, 0}}, {0.95, {0.2, 0, 0, 1}}};
    scene = axis_scene(volume, 70.0, 129, tf);
    scene.dof.enabled = true;
    scene.dof.mode = mode;
    scene.dof.rate = rate;
    scene.dof.grid = 2;
  }
};

float max_difference(const Image& a, const Image& b) {
  float d = 0.0f;
  for (std::size_t i = 0; i < a.pixels.size(); ++i)
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(a.pixels[i][c] - b.pixels[i][c]));
  return d;
}

// back_set_culling_test.cpp's bound on what culling may take from a pixel
constexpr float k_max_difference = 2.0f * (k_cull_transmittance + k_cull_leak);

class GlDofSpeedups : public ::testing::Test {
protected:
  void SetUp() override { FOCAL_REQUIRE_GL(); }
};

TEST_F(GlDofSpeedups, SeparableBlurEqualsTheOnePassFilter) {
  // paper mode: radii of several pixels (the separable filter's range), n = 2 and n = 3
  for (const int grid : {2, 3}) {
    TestCase c = demo_case(48, 96);
    c.scene.dof.mode = DofMode::paper;
    c.scene.dof.rate = 0.08;
    c.scene.dof.grid = grid;
    const auto renderer = gl::make_gl_renderer();
    const Image a = renderer->render(c.scene, *c.volume).image;
    c.scene.render.gl_separable_blur = false;
    const Image b = renderer->render(c.scene, *c.volume).image;
    const float d = max_difference(a, b);
    std::printf("n = %d: separable vs one-pass filter: max difference %.2g\n", grid, d);
    EXPECT_LE(d, 1e-4f) << "n = " << grid << ": the same sum up to float rounding";
    EXPECT_GE(finished_psnr(a, b, c.scene.render), 60.0);
  }
}

TEST_F(GlDofSpeedups, TilesBehindAWideOccluderAreCulled) {
  const Occluded o(16, DofMode::calibrated, 0.1);
  const FrameSetup frame = prepare_frame(o.scene, o.volume);
  const SampleShader shader(frame, o.volume, nullptr, nullptr);
  std::vector<float> seg;
  BackSetCulling culling(frame, SpanShader(shader), o.volume.geometry, segment_lengths(frame, seg));
  const auto& depths = frame.plan.depths; // the slice through the green layer (depth 85)
  const int k =
      static_cast<int>(std::min_element(depths.begin(), depths.end(),
                                        [](double a, double b) { return std::abs(a - 85.0) < std::abs(b - 85.0); }) -
                       depths.begin());
  ASSERT_TRUE(culling.enabled());
  ASSERT_TRUE(culling.prepare(k));
  EXPECT_TRUE(gl::tile_culled(culling, {48, 48, 64, 64})) << "behind the plate's centre";
  EXPECT_FALSE(gl::tile_culled(culling, {0, 48, 16, 64})) << "beside the plate";
  EXPECT_FALSE(gl::tile_culled(culling, {48, 48, 64, 64 + 2 * k_cull_cell * 8})) << "reaching beside it";
}

TEST_F(GlDofSpeedups, CullingStaysWithinTheCpuBound) {
  // a wide plate (culls most of the layer) and a small one (the layer's blurred light reaches
  // around it and must stay), both modes
  const auto gl = gl::make_gl_renderer();
  const auto cpu = cpu::make_cpu_renderer();
  for (const int half : {16, 4})
    for (const DofMode mode : {DofMode::paper, DofMode::calibrated}) {
      const Occluded o(half, mode, 0.1);
      Scene culled = o.scene;
      culled.render.cull_occluded = true;
      const Image on = gl->render(culled, o.volume).image, off = gl->render(o.scene, o.volume).image;
      const Image reference = cpu->render(culled, o.volume).image; // culls per pixel
      const double psnr = finished_psnr(on, off, o.scene.render), vs_cpu = finished_psnr(on, reference, o.scene.render);
      std::printf("plate %d, %s: GL culling on vs off %.1f dB, vs CPU %.1f dB\n", half, to_string(mode).data(), psnr,
                  vs_cpu);
      EXPECT_LE(max_difference(on, off), k_max_difference);
      EXPECT_GE(psnr, 50.0);
      EXPECT_GE(vs_cpu, 40.0);
    }
}

} // namespace
} // namespace focal::test

// Depth of field in the slice renderer (docs/design.md §4–5): invariants and measured blur.
#include <cmath>

#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/core/parallel.h>
#include <focal/frame/demo_scene.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/metrics.h>
#include <focal/frame/post_process.h>

#include "support/image_asserts.h"
#include "support/test_volumes.h"
#include "support/thread_count_guard.h"

namespace focal {

namespace {

Scene small_demo_scene(int size) {
  Scene s = make_demo_scene();
  s.render.width = s.render.height = size;
  return s;
}

const Volume& demo_volume() {
  static const Volume v = make_demo_volume(96);
  return v;
}

Scene demo_scene_for(const Volume& v, int size) {
  Scene s = small_demo_scene(size);
  s.dof.focus = v.geometry.world_center();
  return s;
}

// One opaque voxel at index z = 30 in a 65×65×41 volume, seen down −z from z = 90: its view
// depth is 60 and the focus (the centre, z = 20) is at depth 70, 20 slices of Δ = 0.5 away.
struct Dot {
  Volume volume = test::make_volume({65, 65, 41}, glm::dvec3(1.0),
                                    [](int i, int j, int k) { return (i == 32 && j == 32 && k == 30) ? 1.0f : 0.0f; });
  Scene scene;
  Dot(DofMode mode, double rate) {
    scene = test::axis_scene(volume, 70.0, 129, test::step_tf(0.9, 0.01, {1, 1, 1, 1}));
    scene.dof.enabled = true;
    // a one-voxel layer: post-classified, it is one slice's sample (pre-integrated, the segments
    // on both sides of the voxel take its peak), which the blur's moments assume
    scene.render.classification = Classification::post;
    // coarser levels average full-resolution samples: a dot narrower than their pixels keeps
    // its opacity (shaded at their resolution, it would alias)
    scene.render.coarse_shading = false;
    scene.dof.mode = mode;
    scene.dof.rate = rate;
  }
  double rho() const { // CoC of the dot's slice in pixels
    const FrameSetup f = prepare_frame(scene, volume);
    return scene.dof.rate * 10.0 * f.view.pixels_per_unit / 60.0;
  }
};

double blur_variance(Dot& dot) {
  auto renderer = cpu::make_cpu_renderer();
  Scene sharp = dot.scene;
  sharp.dof.enabled = false;
  const auto m0 = test::alpha_moments(renderer->render(sharp, dot.volume).image);
  const auto m1 = test::alpha_moments(renderer->render(dot.scene, dot.volume).image);
  EXPECT_NEAR(m1.mass, m0.mass, 1e-3 * m0.mass) << "blur must conserve the dot's opacity";
  return 0.5 * ((m1.var_x - m0.var_x) + (m1.var_y - m0.var_y));
}

} // namespace

class DofModes : public ::testing::TestWithParam<DofMode> {};

TEST_P(DofModes, ZeroRateEqualsNoDof) {
  const Volume& v = demo_volume();
  Scene scene = demo_scene_for(v, 96);
  auto renderer = cpu::make_cpu_renderer();
  scene.dof.enabled = false;
  const Image sharp = finish_image(renderer->render(scene, v).image, scene.render);
  scene.dof.enabled = true;
  scene.dof.mode = GetParam();
  scene.dof.rate = 0.0;
  const Image zero = finish_image(renderer->render(scene, v).image, scene.render);
  EXPECT_PSNR_AT_LEAST(zero, sharp, 60.0);
}

TEST_P(DofModes, OutputDoesNotDependOnThreadCount) {
  const Volume& v = demo_volume();
  Scene scene = demo_scene_for(v, 64);
  scene.dof.mode = GetParam();
  auto renderer = cpu::make_cpu_renderer();
  const test::ThreadCountGuard guard;
  set_thread_count(1);
  const Image one = renderer->render(scene, v).image;
  // 2 and 3: both sets on one thread each, then on two each (an odd count splits unevenly);
  // 0: all hardware threads
  for (const int threads : {2, 3, 0}) {
    set_thread_count(threads);
    const Image many = renderer->render(scene, v).image;
    ASSERT_EQ(one.pixels.size(), many.pixels.size());
    for (std::size_t i = 0; i < one.pixels.size(); ++i)
      ASSERT_EQ(one.pixels[i], many.pixels[i]) << thread_count() << " threads, pixel " << i;
  }
}

TEST_P(DofModes, ForegroundBlurSpreadsOverInFocusBackground) {
  // a red 9×9 plate at depth 60 in front of a green plate in the focal plane (depth 70)
  Volume v = test::make_volume({65, 65, 41}, glm::dvec3(1.0), [](int i, int j, int k) {
    if (k == 30 && std::abs(i - 32) <= 4 && std::abs(j - 32) <= 4) return 1.0f;
    if (k == 20) return 0.4f;
    return 0.0f;
  });
  TransferFunction tf;
  tf.tf1d.points = {{0.30, {0, 1, 0, 0}}, {0.35, {0, 1, 0, 1}}, {0.45, {0, 1, 0, 1}},
                    {0.50, {1, 0, 0, 0}}, {0.90, {1, 0, 0, 0}}, {0.95, {1, 0, 0, 1}}};
  Scene scene = test::axis_scene(v, 70.0, 129, tf);
  scene.render.classification = Classification::post; // one-voxel plates: one slice's sample each
  auto renderer = cpu::make_cpu_renderer();
  const Image sharp = renderer->render(scene, v).image;
  scene.dof.enabled = true;
  scene.dof.mode = GetParam();
  scene.dof.rate = 0.1; // ρ ≈ 6.7 px at the plate
  const Image blurred = renderer->render(scene, v).image;
  // the plate's silhouette in the sharp image
  int edge = 64;
  while (edge < 128 && sharp.at(edge + 1, 64).r > 0.5f) ++edge;
  ASSERT_GT(edge, 70);
  const int outside = edge + 3; // half a CoC outside the silhouette
  EXPECT_LT(sharp.at(outside, 64).r, 0.01f);
  EXPECT_GT(sharp.at(outside, 64).g, 0.9f);
  EXPECT_GT(blurred.at(outside, 64).r, 0.05f) << "the foreground's blur must cover the background";
  EXPECT_LT(blurred.at(64, 64).g, 0.05f) << "the plate's centre still hides the background";
}

INSTANTIATE_TEST_SUITE_P(BothModes, DofModes, ::testing::Values(DofMode::paper, DofMode::calibrated),
                         [](const auto& mode) { return std::string(to_string(mode.param)); });

TEST(CalibratedDof, BlurSecondMomentMatchesCircleOfConfusion) {
  for (double rate : {0.1, 0.2}) {
    Dot dot(DofMode::calibrated, rate);
    const double rho = dot.rho();
    const double measured = blur_variance(dot);
    // ρ_T of the last front slice (depth 69.5) is subtracted by construction (docs/design.md §5)
    const FrameSetup f = prepare_frame(dot.scene, dot.volume);
    const double rho_last = f.untilted_filters().dilation[f.plan.first_back - 1];
    const double expected = (rho * rho - rho_last * rho_last) / 4.0;
    EXPECT_NEAR(measured, rho * rho / 4.0, 0.05 * rho * rho / 4.0) << "rate " << rate << " rho " << rho;
    EXPECT_NEAR(measured, expected, 0.02 * expected) << "rate " << rate;
  }
}

TEST(CalibratedDof, BlurDoesNotDependOnSliceDistance) {
  Dot dot(DofMode::calibrated, 0.15);
  const double coarse = blur_variance(dot);
  dot.scene.render.slice_distance = 0.25;
  const double fine = blur_variance(dot);
  EXPECT_NEAR(fine, coarse, 0.05 * coarse);
}

TEST(PaperDof, BlurGrowsWhenSliceDistanceShrinks) {
  Dot dot(DofMode::paper, 0.05);
  const double coarse = blur_variance(dot);
  dot.scene.render.slice_distance = 0.25;
  const double fine = blur_variance(dot);
  EXPECT_GT(fine, 1.5 * coarse) << "the paper blurs once per slice: twice the slices, about twice the variance";
}

TEST(CalibratedDof, HalvingSliceDistanceBarelyChangesTheDemo) {
  const Volume& v = demo_volume();
  Scene scene = demo_scene_for(v, 96);
  scene.dof.mode = DofMode::calibrated;
  auto renderer = cpu::make_cpu_renderer();
  const Image coarse = finish_image(renderer->render(scene, v).image, scene.render);
  scene.render.slice_distance = 0.25;
  const Image fine = finish_image(renderer->render(scene, v).image, scene.render);
  EXPECT_PSNR_AT_LEAST(fine, coarse, 35.0);
  scene.dof.mode = DofMode::paper;
  scene.render.slice_distance = 0.0;
  const Image paper_coarse = finish_image(renderer->render(scene, v).image, scene.render);
  scene.render.slice_distance = 0.25;
  const Image paper_fine = finish_image(renderer->render(scene, v).image, scene.render);
  const double calibrated_db = psnr_db(fine, coarse), paper_db = psnr_db(paper_fine, paper_coarse);
  std::printf("Δ vs Δ/2 on the demo: calibrated %.2f dB, paper %.2f dB\n", calibrated_db, paper_db);
  EXPECT_GT(calibrated_db, paper_db + 5.0);
}

TEST(SliceRenderer, HalvingSliceDistanceWithoutDofBarelyChangesTheDemo) {
  // The demo's TF is steep (opaque over 0.45–0.6), so Δ = ½ voxel under-resolves the
  // surfaces a little; the image converges as Δ halves (measured: 34.5, 44.8, 49.4 dB).
  const Volume& v = demo_volume();
  Scene scene = demo_scene_for(v, 96);
  scene.dof.enabled = false;
  auto renderer = cpu::make_cpu_renderer();
  const auto at = [&](double delta) {
    scene.render.slice_distance = delta;
    return finish_image(renderer->render(scene, v).image, scene.render);
  };
  const Image d1 = at(0.5), d2 = at(0.25), d4 = at(0.125);
  EXPECT_PSNR_AT_LEAST(d2, d1, 33.0);
  EXPECT_PSNR_AT_LEAST(d4, d2, 40.0);
  EXPECT_GT(psnr_db(d4, d2), psnr_db(d2, d1) + 5.0) << "the image must converge as Δ shrinks";
}

} // namespace focal

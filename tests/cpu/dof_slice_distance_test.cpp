// Depth of field away from the default slice distance (docs/design.md §4–5, §7), on the demo
// and both real scenes: R → 0 is no DOF at Δ, Δ/2 and Δ/4, and calibrated DOF converges as Δ
// shrinks no slower than the image without DOF does.
#include <cstdio>
#include <optional>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/frame/circle_of_confusion.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/metrics.h>
#include <focal/frame/post_process.h>

#include "support/image_asserts.h"
#include "support/sample_sources.h"

namespace focal::test {
namespace {

// The finished CPU image of c at `fraction` of the default slice distance; dof: nullopt for none.
Image render(const TestCase& c, std::optional<DofMode> dof, double rate, double fraction) {
  static const std::unique_ptr<Renderer> cpu = cpu::make_cpu_renderer();
  return render_at(*cpu, c, dof, rate, fraction);
}

// Paper mode's grid of radius ρ_k blurs with per-axis variance ρ_k/2 for n = 2 while ρ_k < 2
// (design.md §5: a bilinear tap at offset o < 1 has variance o, not o²), once per slice: what a
// feature far behind the focal plane accumulates, px².
double paper_blur_variance(const TestCase& c, double rate, double fraction) {
  Scene scene = c.scene;
  scene.dof.enabled = true, scene.dof.mode = DofMode::paper, scene.dof.rate = rate;
  scene.render.slice_distance = slice_distance_at(*c.volume, fraction);
  const FrameSetup frame = prepare_frame(scene, *c.volume);
  double back = 0.0, front = 0.0;
  for (int k = 0; k < frame.plan.slice_count(); ++k)
    (k < frame.plan.first_back ? front : back) += grid_filter_variance(frame.untilted_filters().radius[k], frame.grid);
  return std::max(back, front);
}

class ZeroRate : public ::testing::TestWithParam<std::tuple<SampleSource, int>> {};

// Calibrated mode at R = 10⁻⁴ owes variances of ~10⁻⁵ px²: no DOF at every Δ (design.md §7 asks
// ≥ 60 dB at R = 0 with the same early termination; ≥ 50 dB here, as the DOF traversal does not
// stop early). Paper mode blurs by ~ρ/2 px² per slice, linear in R and in the slice count, so at
// R = 10⁻⁴ it is a blur that doubles with each halving of Δ (on the demo at 256², 0.44 px² at Δ,
// 1.8 px² at Δ/4; 42.6 → 34.2 dB from no DOF, on both the plain and the tilted traversal):
// the paper's rule, not a defect. Its limit R → 0 is checked at R = 10⁻⁶ (100× less variance,
// ≤ 0.054 px² here).
TEST_P(ZeroRate, EqualsNoDofAtEverySliceDistance) {
  const auto [source, image] = GetParam();
  const std::optional<TestCase> c = source_case(source, image);
  ASSERT_TRUE(c) << "data/" << source.data_file << " is missing from the source tree";
  for (const double fraction : {1.0, 0.5, 0.25}) {
    const Image sharp = render(*c, std::nullopt, 0.0, fraction);
    const Image calibrated = render(*c, DofMode::calibrated, 1e-4, fraction);
    const Image paper = render(*c, DofMode::paper, 1e-6, fraction);
    std::printf("%s %d², Δ × %.2f: calibrated R 1e-4 %.1f dB, paper R 1e-6 %.1f dB (%.4f px²)\n", source.name, image,
                fraction, psnr_db(calibrated, sharp), psnr_db(paper, sharp), paper_blur_variance(*c, 1e-6, fraction));
    EXPECT_PSNR_AT_LEAST(calibrated, sharp, 50.0) << "calibrated, Δ × " << fraction;
    EXPECT_PSNR_AT_LEAST(paper, sharp, 50.0) << "paper, Δ × " << fraction;
    EXPECT_LT(paper_blur_variance(*c, 1e-6, fraction), 0.1) << "paper mode's sub-pixel blur at R = 1e-6, px²";
  }
}

std::string zero_rate_name(const ::testing::TestParamInfo<std::tuple<SampleSource, int>>& param) {
  return param_name(std::get<0>(param.param)) + "_" + std::to_string(std::get<1>(param.param));
}

INSTANTIATE_TEST_SUITE_P(Scenes, ZeroRate,
                         ::testing::Combine(::testing::ValuesIn(k_sample_sources), ::testing::Values(128, 256)),
                         zero_rate_name);

class SliceDistance : public ::testing::TestWithParam<SampleSource> {};

// At Δ and Δ/2 calibrated DOF is as close to itself at Δ/8 as the image without DOF is to its
// own: the DOF adds no dependence on Δ of its own (1 dB to spare; measured 128², CPU: demo
// 35.1 / 45.1 dB against 34.4 / 44.5 without DOF, chest CT 42.7 / 50.8 against 39.5 / 49.3, MRI
// 36.2 / 42.2 against 34.6 / 40.7).
TEST_P(SliceDistance, CalibratedConvergesLikeNoDof) {
  const std::optional<TestCase> c = source_case(GetParam(), 128);
  ASSERT_TRUE(c) << "data/" << GetParam().data_file << " is missing from the source tree";
  const double rate = c->scene.dof.rate;
  const Image calibrated8 = render(*c, DofMode::calibrated, rate, 0.125), sharp8 = render(*c, std::nullopt, 0, 0.125);
  for (const double fraction : {1.0, 0.5}) {
    const double dof_db = psnr_db(render(*c, DofMode::calibrated, rate, fraction), calibrated8);
    const double plain_db = psnr_db(render(*c, std::nullopt, 0, fraction), sharp8);
    std::printf("%s, Δ × %.2f vs Δ/8: calibrated %.1f dB, no DOF %.1f dB\n", GetParam().name, fraction, dof_db,
                plain_db);
    EXPECT_GE(dof_db, plain_db - 1.0) << "Δ × " << fraction;
  }
}

// Issue 31's target: within 45 dB of Δ/8 at Δ and Δ/2. Not met by post-classification, which
// under-resolves the TFs' steep ramps at Δ (the numbers above); pre-integration meets it (below).
TEST_P(SliceDistance, DISABLED_CalibratedWithin45DbOfConverged) {
  const std::optional<TestCase> c = source_case(GetParam(), 128);
  ASSERT_TRUE(c);
  const double rate = c->scene.dof.rate;
  const Image calibrated8 = render(*c, DofMode::calibrated, rate, 0.125);
  for (const double fraction : {1.0, 0.5})
    EXPECT_PSNR_AT_LEAST(render(*c, DofMode::calibrated, rate, fraction), calibrated8, 45.0) << "Δ × " << fraction;
}

INSTANTIATE_TEST_SUITE_P(Scenes, SliceDistance, ::testing::ValuesIn(k_sample_sources),
                         [](const auto& info) { return param_name(info.param); });

// The same target pre-integrated, on the three scenes without DOF and calibrated, at the
// issue's 256² (docs/depth-of-field.md "Against the converged integral": the closest are the
// chest CT and the MRI without DOF at Δ, 45.9 and 45.8 dB).
class PreintegratedSliceDistance : public ::testing::TestWithParam<SampleSource> {};

TEST_P(PreintegratedSliceDistance, Within45DbOfConverged) {
  std::optional<TestCase> c = source_case(GetParam(), 256);
  ASSERT_TRUE(c);
  c->scene.render.classification = Classification::preintegrated;
  const double rate = c->scene.dof.rate;
  const Image calibrated8 = render(*c, DofMode::calibrated, rate, 0.125), sharp8 = render(*c, std::nullopt, 0, 0.125);
  for (const double fraction : {1.0, 0.5}) {
    EXPECT_PSNR_AT_LEAST(render(*c, DofMode::calibrated, rate, fraction), calibrated8, 45.0) << "Δ × " << fraction;
    EXPECT_PSNR_AT_LEAST(render(*c, std::nullopt, 0, fraction), sharp8, 45.0) << "no DOF, Δ × " << fraction;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, PreintegratedSliceDistance, ::testing::ValuesIn(k_sample_sources),
                         [](const auto& info) { return param_name(info.param); });

} // namespace
} // namespace focal::test

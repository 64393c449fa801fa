// Depth of field away from the default slice distance on the GL backend, as
// tests/cpu/dof_slice_distance_test.cpp checks the CPU: R → 0 is no DOF at Δ, Δ/2 and Δ/4, and
// calibrated DOF converges as Δ shrinks no slower than the image without DOF does.
#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "gl_test_scenes.h"
#include "gl_test_support.h"
#include "support/sample_sources.h"

namespace focal::test {
namespace {

constexpr int k_image = 128; // llvmpipe pays per fragment: 128² keeps Δ/8 affordable

// The finished GL image of c at `fraction` of the default slice distance; dof: nullopt for none.
Image render(const TestCase& c, std::optional<DofMode> dof, double rate, double fraction) {
  static const std::unique_ptr<Renderer> gl = gl::make_gl_renderer();
  return render_at(*gl, c, dof, rate, fraction);
}

class GlSliceDistance : public ::testing::TestWithParam<SampleSource> {};

// Calibrated at R = 10⁻⁴, paper at R = 10⁻⁶ (paper mode's sub-pixel blur is linear in R and in
// the slice count: tests/cpu/dof_slice_distance_test.cpp).
TEST_P(GlSliceDistance, ZeroRateEqualsNoDofAtEverySliceDistance) {
  FOCAL_REQUIRE_GL();
  const std::optional<TestCase> c = source_case(GetParam(), k_image);
  ASSERT_TRUE(c) << "data/" << GetParam().data_file << " is missing from the source tree";
  for (const double fraction : {1.0, 0.5, 0.25}) {
    const Image sharp = render(*c, std::nullopt, 0.0, fraction);
    const double calibrated = psnr_db(render(*c, DofMode::calibrated, 1e-4, fraction), sharp);
    const double paper = psnr_db(render(*c, DofMode::paper, 1e-6, fraction), sharp);
    std::printf("GL %s, Δ × %.2f: calibrated R 1e-4 %.1f dB, paper R 1e-6 %.1f dB\n", GetParam().name, fraction,
                calibrated, paper);
    EXPECT_GE(calibrated, 50.0) << "calibrated, Δ × " << fraction;
    EXPECT_GE(paper, 50.0) << "paper, Δ × " << fraction;
  }
}

// At Δ and Δ/2 calibrated DOF is as close to itself at Δ/8 as the image without DOF is to its
// own, 1 dB to spare (issue 31's 45 dB from Δ/8 waits for pre-integrated classification: the
// CPU test's numbers).
TEST_P(GlSliceDistance, CalibratedConvergesLikeNoDof) {
  FOCAL_REQUIRE_GL();
  const std::optional<TestCase> c = source_case(GetParam(), k_image);
  ASSERT_TRUE(c) << "data/" << GetParam().data_file << " is missing from the source tree";
  const double rate = c->scene.dof.rate;
  const Image calibrated8 = render(*c, DofMode::calibrated, rate, 0.125), sharp8 = render(*c, std::nullopt, 0, 0.125);
  for (const double fraction : {1.0, 0.5}) {
    const double dof_db = psnr_db(render(*c, DofMode::calibrated, rate, fraction), calibrated8);
    const double plain_db = psnr_db(render(*c, std::nullopt, 0, fraction), sharp8);
    std::printf("GL %s, Δ × %.2f vs Δ/8: calibrated %.1f dB, no DOF %.1f dB\n", GetParam().name, fraction, dof_db,
                plain_db);
    EXPECT_GE(dof_db, plain_db - 1.0) << "Δ × " << fraction;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, GlSliceDistance, ::testing::ValuesIn(k_sample_sources),
                         [](const auto& info) { return param_name(info.param); });

} // namespace
} // namespace focal::test

// The GL backend renders the CPU backend's images (docs/design.md §7: GPU vs CPU ≥ 40 dB), on the
// demo and on both real scenes, without DOF and in both DOF modes, through every lens, in both
// classifications (design.md §2).
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/backends/gl/gl_renderer.h>

#include "gl_test_scenes.h"
#include "gl_test_support.h"
#include "support/sample_sources.h"

namespace focal::test {
namespace {

enum class Dof { none, paper, calibrated };

constexpr int k_image = 128;

const char* class_name(Classification c) { return c == Classification::post ? "post" : "preintegrated"; }

class GlVsCpu : public ::testing::TestWithParam<std::tuple<SampleSource, Dof, Classification>> {};

TEST_P(GlVsCpu, MatchesTheCpuBackend) {
  FOCAL_REQUIRE_GL();
  const auto [source, dof, classification] = GetParam();
  std::optional<TestCase> c = source_case(source, k_image, 64);
  ASSERT_TRUE(c) << "data/" << source.data_file << " is missing from the source tree";
  c->scene.render.classification = classification;
  c->scene.dof.enabled = dof != Dof::none;
  if (dof != Dof::none) c->scene.dof.mode = dof == Dof::paper ? DofMode::paper : DofMode::calibrated;

  static std::unique_ptr<Renderer> gl = gl::make_gl_renderer(); // reused: also exercises the caches
  static std::unique_ptr<Renderer> cpu = cpu::make_cpu_renderer();
  const Image gpu_image = gl->render(c->scene, *c->volume).image;
  const Image cpu_image = cpu->render(c->scene, *c->volume).image;
  const ImageMetrics m =
      compare_images(finish_image(gpu_image, c->scene.render), finish_image(cpu_image, c->scene.render));
  std::printf("GL vs CPU, %s, %s, %s: PSNR %.1f dB, SSIM %.5f\n", source.name,
              dof == Dof::none ? "no DOF" : (dof == Dof::paper ? "paper" : "calibrated"), class_name(classification),
              m.psnr_db, m.ssim);
  RecordProperty("psnr_db", std::to_string(m.psnr_db));
  EXPECT_GE(m.psnr_db, 40.0);
}

std::string case_name(const ::testing::TestParamInfo<std::tuple<SampleSource, Dof, Classification>>& info) {
  const std::string name = param_name(std::get<0>(info.param));
  const Dof dof = std::get<1>(info.param);
  return name + (dof == Dof::none ? "_no_dof" : (dof == Dof::paper ? "_paper" : "_calibrated")) + "_" +
         class_name(std::get<2>(info.param));
}

INSTANTIATE_TEST_SUITE_P(Scenes, GlVsCpu,
                         ::testing::Combine(::testing::ValuesIn(k_sample_sources),
                                            ::testing::Values(Dof::none, Dof::paper, Dof::calibrated),
                                            ::testing::Values(Classification::post, Classification::preintegrated)),
                         case_name);

// The lens of docs/design.md §1 and §4.6–4.7: a tilted plane (both modes), a shifted and
// tilted view, axial and lateral chromatic aberration.
struct LensCase {
  const char* name;
  DofMode mode;
  double tilt_x, tilt_y, shift_x, shift_y, axial_ca, lateral_ca;
};

constexpr LensCase k_lens_cases[] = {
    {"tilt_paper", DofMode::paper, 30.0, -15.0, 0.0, 0.0, 0.0, 0.0},
    {"tilt_calibrated", DofMode::calibrated, 30.0, -15.0, 0.0, 0.0, 0.0, 0.0},
    {"shift_tilt", DofMode::calibrated, -20.0, 0.0, 0.1, -0.15, 0.0, 0.0},
    {"axial_ca", DofMode::calibrated, 0.0, 0.0, 0.0, 0.0, 0.04, 0.0},
    {"lateral_ca", DofMode::calibrated, 0.0, 0.0, 0.0, 0.0, 0.0, 0.01},
};

class GlLensVsCpu : public ::testing::TestWithParam<std::tuple<SampleSource, LensCase, Classification>> {};

TEST_P(GlLensVsCpu, MatchesTheCpuBackend) {
  FOCAL_REQUIRE_GL();
  const auto [source, lens, classification] = GetParam();
  std::optional<TestCase> c = source_case(source, k_image, 64);
  ASSERT_TRUE(c) << "data/" << source.data_file << " is missing from the source tree";
  c->scene.render.classification = classification;
  DofSettings& dof = c->scene.dof;
  dof.enabled = true;
  dof.mode = lens.mode;
  dof.tilt_x = lens.tilt_x, dof.tilt_y = lens.tilt_y;
  dof.axial_ca = lens.axial_ca, dof.lateral_ca = lens.lateral_ca;
  c->scene.camera.shift_x = lens.shift_x, c->scene.camera.shift_y = lens.shift_y;
  static std::unique_ptr<Renderer> gl = gl::make_gl_renderer();
  static std::unique_ptr<Renderer> cpu = cpu::make_cpu_renderer();
  const ImageMetrics m = compare_images(finish_image(gl->render(c->scene, *c->volume).image, c->scene.render),
                                        finish_image(cpu->render(c->scene, *c->volume).image, c->scene.render));
  std::printf("GL vs CPU, %s, %s, %s: PSNR %.1f dB, SSIM %.5f\n", source.name, lens.name, class_name(classification),
              m.psnr_db, m.ssim);
  RecordProperty("psnr_db", std::to_string(m.psnr_db));
  EXPECT_GE(m.psnr_db, 40.0);
}

INSTANTIATE_TEST_SUITE_P(Lens, GlLensVsCpu,
                         ::testing::Combine(::testing::ValuesIn(k_sample_sources), ::testing::ValuesIn(k_lens_cases),
                                            ::testing::Values(Classification::post, Classification::preintegrated)),
                         [](const ::testing::TestParamInfo<std::tuple<SampleSource, LensCase, Classification>>& info) {
                           return param_name(std::get<0>(info.param)) + "_" + std::get<1>(info.param).name + "_" +
                                  class_name(std::get<2>(info.param));
                         });

} // namespace
} // namespace focal::test

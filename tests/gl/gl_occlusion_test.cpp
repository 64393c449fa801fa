// Directional occlusion in the GL renderer (docs/design.md §2.1): the CPU's sweep on the GPU,
// with either gather (shading.occlusion_gather: the disk, or one buffer per cone ray).
// GL vs CPU ≥ 40 dB on the three sample scenes without DOF, in both DOF modes and under a
// tilted plane, under a light off the axis, and with chromatic aberration; R = 0 against no
// DOF (≥ 50 dB); zero strength is no occlusion; occlusion darkens the image; a stencil longer
// than one pass's uniforms, more rays than one pass's draw buffers and planes coarser than the
// pixels give the CPU's image too.
#include <algorithm>
#include <cstdio>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/backends/gl/gl_renderer.h>
#include <focal/backends/gl/shader_shared.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/occlusion_cone.h>
#include <focal/frame/occlusion_planes.h>
#include <focal/kernels/occlusion_gather.h>

#include "gl_test_support.h"
#include "support/sample_sources.h"

namespace focal::test {
namespace {

constexpr int k_image = 64;

enum class Lens { none, paper, calibrated, tilt, preintegrated, light };

const char* lens_name(Lens l) {
  switch (l) {
  case Lens::none: return "no_dof";
  case Lens::paper: return "paper";
  case Lens::calibrated: return "calibrated";
  case Lens::tilt: return "tilt";
  case Lens::preintegrated: return "calibrated_preintegrated";
  case Lens::light: return "calibrated_light";
  }
  return "";
}

const char* gather_name(OcclusionGather g) { return g == OcclusionGather::rays ? "rays" : "disk"; }

Scene occluded(Scene scene, Lens lens, OcclusionGather gather = OcclusionGather::disk) {
  scene.shading.occlusion = OcclusionModel::directional;
  scene.shading.occlusion_gather = gather;
  scene.dof.enabled = lens != Lens::none;
  scene.dof.mode = lens == Lens::paper ? DofMode::paper : DofMode::calibrated;
  if (lens == Lens::tilt) scene.dof.tilt_x = 30.0, scene.dof.tilt_y = -15.0;
  if (lens == Lens::preintegrated) scene.render.classification = Classification::preintegrated;
  if (lens == Lens::light) scene.shading.occlusion_light = {-0.3, 0.4, 1.0}; // multidirectional
  return scene;
}

// the CPU at full resolution throughout, as the GL renderer draws a frame with occlusion
// (Renderer::draws_blur_levels; design.md §4, "Levels")
double gl_vs_cpu_psnr(const Scene& scene, const Volume& volume) {
  Scene full = scene;
  full.render.blur_levels = 0;
  return finished_psnr(shared_gl_renderer().render(scene, volume).image,
                       shared_cpu_renderer().render(full, volume).image, scene.render);
}

class GlOcclusionVsCpu : public ::testing::TestWithParam<std::tuple<SampleSource, Lens>> {};

TEST_P(GlOcclusionVsCpu, MatchesTheCpuBackend) {
  FOCAL_REQUIRE_GL();
  const auto [source, lens] = GetParam();
  const std::optional<TestCase> c = source_case(source, k_image, 64);
  ASSERT_TRUE(c) << "data/" << source.data_file << " is missing from the source tree";
  const double psnr = gl_vs_cpu_psnr(occluded(c->scene, lens), *c->volume);
  std::printf("GL vs CPU with occlusion, %s, %s: PSNR %.1f dB\n", source.name, lens_name(lens), psnr);
  RecordProperty("psnr_db", std::to_string(psnr));
  EXPECT_GE(psnr, 40.0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, GlOcclusionVsCpu,
                         ::testing::Combine(::testing::ValuesIn(k_sample_sources),
                                            ::testing::Values(Lens::none, Lens::paper, Lens::calibrated, Lens::tilt,
                                                              Lens::preintegrated, Lens::light)),
                         [](const ::testing::TestParamInfo<std::tuple<SampleSource, Lens>>& param) {
                           return param_name(std::get<0>(param.param)) + "_" + lens_name(std::get<1>(param.param));
                         });

// The render.gl_* options (half-float buffers, hardware filtering, the one-pass blur; 3: the
// defaults, a separable blur) change how the traversal filters and stores its buffers, not the
// sweep.
TEST(GlOcclusion, MatchesTheCpuWithEveryGlOption) {
  FOCAL_REQUIRE_GL();
  const TestCase c = demo_case(64, 64);
  for (const int option : {0, 1, 2, 3}) {
    Scene scene = occluded(c.scene, Lens::calibrated);
    scene.render.gl_half_float = option == 0;
    scene.render.gl_hardware_filter = option == 1;
    scene.render.gl_separable_blur = option != 2;
    scene.dof.rate *= 20.0; // radii of several pixels: the separable and hardware-filtered paths run
    const FrameSetup frame = prepare_frame(scene, *c.volume);
    const std::vector<double>& radius = frame.untilted_filters().radius;
    ASSERT_GT(*std::max_element(radius.begin(), radius.end()), 3.0);
    const double psnr = gl_vs_cpu_psnr(scene, *c.volume);
    std::printf("GL vs CPU with occlusion, demo, option %d: PSNR %.1f dB\n", option, psnr);
    EXPECT_GE(psnr, 40.0) << "option " << option;
  }
}

// The rays gather: one R32F buffer per cone ray (12 at G = 4: two passes of draw buffers).
class GlRaysOcclusionVsCpu : public ::testing::TestWithParam<std::tuple<SampleSource, Lens>> {};

TEST_P(GlRaysOcclusionVsCpu, MatchesTheCpuBackend) {
  FOCAL_REQUIRE_GL();
  const auto [source, lens] = GetParam();
  const std::optional<TestCase> c = source_case(source, k_image, 64);
  ASSERT_TRUE(c) << "data/" << source.data_file << " is missing from the source tree";
  const double psnr = gl_vs_cpu_psnr(occluded(c->scene, lens, OcclusionGather::rays), *c->volume);
  std::printf("GL vs CPU with occlusion along the rays, %s, %s: PSNR %.1f dB\n", source.name, lens_name(lens), psnr);
  RecordProperty("psnr_db", std::to_string(psnr));
  EXPECT_GE(psnr, 40.0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, GlRaysOcclusionVsCpu,
                         ::testing::Combine(::testing::ValuesIn(k_sample_sources),
                                            ::testing::Values(Lens::none, Lens::paper, Lens::calibrated, Lens::tilt,
                                                              Lens::light)),
                         [](const ::testing::TestParamInfo<std::tuple<SampleSource, Lens>>& param) {
                           return param_name(std::get<0>(param.param)) + "_" + lens_name(std::get<1>(param.param));
                         });

// G = 8 clips to 52 rays (7 passes, the last one with 4), under a wide cone toward a light off
// the axis: shifts of several texels.
TEST(GlOcclusion, ManyRaysMatchTheCpu) {
  FOCAL_REQUIRE_GL();
  const TestCase c = demo_case(64, 64);
  Scene scene = occluded(c.scene, Lens::calibrated, OcclusionGather::rays);
  scene.shading.occlusion_grid = k_max_occlusion_grid;
  scene.shading.occlusion_angle = 60.0f;
  scene.shading.occlusion_light = {0.2, -0.3, 1.0};
  scene.render.slice_distance = 4.0 * slice_distance_at(*c.volume, 1.0);
  const std::size_t rays = occlusion_cone(scene.shading).taps.size();
  ASSERT_GT(rays, static_cast<std::size_t>(FOCAL_MAX_RAY_TARGETS)) << "the case must need more than one pass";
  const double psnr = gl_vs_cpu_psnr(scene, *c.volume);
  std::printf("GL vs CPU with occlusion along %zu rays, demo, θ = 60°: PSNR %.1f dB\n", rays, psnr);
  EXPECT_GE(psnr, 40.0);
}

TEST(GlOcclusion, ZeroApertureEqualsNoDof) {
  FOCAL_REQUIRE_GL();
  const TestCase c = demo_case(64, 64);
  for (const OcclusionGather gather : {OcclusionGather::disk, OcclusionGather::rays}) {
    const Image reference = shared_gl_renderer().render(occluded(c.scene, Lens::none, gather), *c.volume).image;
    for (const Lens lens : {Lens::paper, Lens::calibrated, Lens::tilt}) {
      Scene scene = occluded(c.scene, lens, gather);
      scene.dof.rate = 0.0;
      const double psnr = finished_psnr(shared_gl_renderer().render(scene, *c.volume).image, reference, scene.render);
      std::printf("GL with occlusion (%s), R = 0, %s vs no DOF: PSNR %.1f dB\n", gather_name(gather), lens_name(lens),
                  psnr);
      EXPECT_GE(psnr, 50.0) << gather_name(gather) << ", " << lens_name(lens);
    }
  }
}

TEST(GlOcclusion, ZeroStrengthIsNoOcclusionAndOcclusionDarkens) {
  FOCAL_REQUIRE_GL();
  const TestCase c = demo_case(64, 64);
  for (const Lens lens : {Lens::none, Lens::calibrated}) {
    Scene none = occluded(c.scene, lens);
    none.shading.occlusion = OcclusionModel::none;
    Scene weak = occluded(c.scene, lens);
    weak.shading.occlusion_strength = 0.0f;
    const Image plain = shared_gl_renderer().render(none, *c.volume).image;
    EXPECT_EQ(shared_gl_renderer().render(weak, *c.volume).image.pixels, plain.pixels) << lens_name(lens);
    // on, α stays and colour only darkens, by enough to see
    const Image dark = shared_gl_renderer().render(occluded(c.scene, lens), *c.volume).image;
    double darker = 0.0;
    for (std::size_t i = 0; i < plain.pixels.size(); ++i) {
      EXPECT_NEAR(dark.pixels[i].a, plain.pixels[i].a, lens == Lens::none ? 0.0f : 1e-6f);
      EXPECT_LE(dark.pixels[i].g, plain.pixels[i].g + 1e-5f);
      darker += plain.pixels[i].g - dark.pixels[i].g;
    }
    const double psnr = finished_psnr(dark, plain, none.render);
    std::printf("GL, %s: occlusion darkens green by %.1f (sum over pixels), %.1f dB from none\n", lens_name(lens),
                darker, psnr);
    EXPECT_GT(darker, 10.0) << lens_name(lens);
    EXPECT_LT(psnr, 30.0) << lens_name(lens);
  }
}

// The most entries any slice's stencil has in `scene` (the sweep's gather, per slice).
std::size_t longest_stencil(const Scene& scene, const Volume& volume) {
  const FrameSetup frame = prepare_frame(scene, volume);
  const OcclusionCone cone = occlusion_cone(scene.shading);
  const int f = occlusion_planes(frame.view.width, frame.view.height, frame.plan.slice_count()).factor;
  std::size_t longest = 0;
  for (const double depth : frame.plan.depths) {
    const double radius = frame.plan.delta * cone.tan_theta * frame.view.pixels_per_unit / depth / f;
    longest = std::max(longest, gather_stencil(static_cast<float>(radius), cone.taps).entries.size());
  }
  return longest;
}

TEST(GlOcclusion, LongStencilsTakeSeveralPassesAndMatchTheCpu) {
  FOCAL_REQUIRE_GL();
  const TestCase c = demo_case(64, 64);
  Scene scene = occluded(c.scene, Lens::calibrated);
  scene.shading.occlusion_angle = 80.0f;
  scene.shading.occlusion_grid = k_max_occlusion_grid;
  scene.render.slice_distance = 4.0 * slice_distance_at(*c.volume, 1.0);
  const std::size_t entries = longest_stencil(scene, *c.volume);
  ASSERT_GT(entries, static_cast<std::size_t>(FOCAL_MAX_STENCIL)) << "the case must need more than one pass";
  const double psnr = gl_vs_cpu_psnr(scene, *c.volume);
  std::printf("GL vs CPU with occlusion, demo, θ = 80°, %zu stencil entries: PSNR %.1f dB\n", entries, psnr);
  EXPECT_GE(psnr, 40.0);
}

// Chromatic aberration draws a frame per channel, each with its own sweep.
TEST(GlOcclusion, ChromaticAberrationMatchesTheCpu) {
  FOCAL_REQUIRE_GL();
  const TestCase c = demo_case(64, 64);
  for (const bool axial : {true, false}) {
    Scene scene = occluded(c.scene, Lens::calibrated);
    (axial ? scene.dof.axial_ca : scene.dof.lateral_ca) = axial ? 0.04 : 0.01;
    const double psnr = gl_vs_cpu_psnr(scene, *c.volume);
    std::printf("GL vs CPU with occlusion, demo, %s CA: PSNR %.1f dB\n", axial ? "axial" : "lateral", psnr);
    EXPECT_GE(psnr, 40.0) << (axial ? "axial" : "lateral");
  }
}

// The planes' factor f for `scene`, with the rays gather's buffers (two floats a ray a texel)
// counted against the budget as on the CPU (cpu::OcclusionField::compute).
int planes_factor(const Scene& scene, const Volume& volume) {
  const FrameSetup frame = prepare_frame(scene, volume);
  const OcclusionCone cone = occlusion_cone(scene.shading);
  const std::size_t extra = cone.rays ? 2 * cone.taps.size() * sizeof(float) : 0;
  return occlusion_planes(frame.view.width, frame.view.height, frame.plan.slice_count(), 1, extra).factor;
}

// Where the planes do not fit the budget at one texel per pixel, both backends store them at
// the same coarser factor and read them bilinearly. The rays' buffers count against the same
// budget: with G = 8 (52 rays) the rays gather is at f = 2 where the disk is still at f = 1.
TEST(GlOcclusion, CoarserPlanesMatchTheCpu) {
  FOCAL_REQUIRE_GL();
  const TestCase c = demo_case(64, 256);
  for (const OcclusionGather gather : {OcclusionGather::disk, OcclusionGather::rays}) {
    Scene scene = occluded(c.scene, Lens::none, gather);
    if (gather == OcclusionGather::rays) scene.shading.occlusion_grid = k_max_occlusion_grid;
    scene.render.slice_distance = slice_distance_at(*c.volume, 1.0);
    int factor = 1;
    while (factor == 1) {
      scene.render.slice_distance *= 0.8;
      factor = planes_factor(scene, *c.volume);
    }
    if (gather == OcclusionGather::rays) {
      Scene disk = scene;
      disk.shading.occlusion_gather = OcclusionGather::disk;
      ASSERT_EQ(planes_factor(disk, *c.volume), 1) << "the rays' buffers must be what moves f";
    }
    const double psnr = gl_vs_cpu_psnr(scene, *c.volume);
    std::printf("GL vs CPU with occlusion (%s), demo 256², planes at f = %d: PSNR %.1f dB\n", gather_name(gather),
                factor, psnr);
    EXPECT_GE(psnr, 40.0) << gather_name(gather);
  }
}

} // namespace
} // namespace focal::test

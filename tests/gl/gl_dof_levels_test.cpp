// DOF sets at coarser resolution levels on the GL backend (docs/design.md §4, "Levels"): with
// the levels in use (ρ reaching 12 px, so levels 1 and 2), at odd image sizes and in both modes,
// the GL image matches the CPU's and stays close to its own at full resolution; a CoC that never
// spans three pixels uses no level and stays the image without DOF; the frames whose levels
// the GL renderer draws at full resolution (averaged samples, directional occlusion) match the
// CPU drawing them at full resolution too.
#include <algorithm>
#include <cstdio>
#include <string>
#include <tuple>

#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/backends/gl/gl_renderer.h>
#include <focal/frame/frame_setup.h>

#include "gl_test_scenes.h"
#include "gl_test_support.h"
#include "support/sample_sources.h"

namespace focal::test {
namespace {

struct Size {
  int width, height;
};
constexpr Size k_sizes[] = {{97, 97}, {161, 127}};

// The source's scene at `size` in `mode`, its rate scaled so the CoCs in pixels are about what
// the scene has at 512 rows (the demo's: focused on its centre, 0.2 at 128 rows, as
// tests/cpu/dof_levels_test.cpp).
std::optional<TestCase> level_case(const SampleSource& source, Size size, DofMode mode) {
  std::optional<TestCase> c = source_case(source, size.height, 96);
  if (!c) return c;
  c->scene.render.width = size.width;
  c->scene.dof.enabled = true;
  c->scene.dof.mode = mode;
  if (source.data_file) {
    c->scene.dof.rate *= 512.0 / size.height;
  } else {
    c->scene.dof.focus = c->volume->geometry.world_center();
    c->scene.dof.rate = 0.2 * 128.0 / size.height;
  }
  return c;
}

int coarsest_level(const TestCase& c) {
  const FrameSetup frame = prepare_frame(c.scene, *c.volume);
  const std::vector<int>& level = frame.untilted_filters().level;
  return *std::max_element(level.begin(), level.end());
}

Image render(Renderer& renderer, const TestCase& c) { return renderer.render(c.scene, *c.volume).image; }

Image without_levels(Renderer& renderer, TestCase c) {
  c.scene.render.blur_levels = 0;
  return render(renderer, c);
}

class GlDofLevels : public ::testing::TestWithParam<std::tuple<SampleSource, DofMode, Size>> {};

TEST_P(GlDofLevels, MatchTheCpuAndStayCloseToFullResolution) {
  FOCAL_REQUIRE_GL();
  const auto [source, mode, size] = GetParam();
  const std::optional<TestCase> c = level_case(source, size, mode);
  ASSERT_TRUE(c) << "data/" << source.data_file << " is missing from the source tree";
  ASSERT_EQ(coarsest_level(*c), 2) << "the CoC reaches 12 px: levels 1 and 2 are used";
  const Image gl_levels = render(shared_gl_renderer(), *c);
  const double vs_cpu = finished_psnr(gl_levels, render(shared_cpu_renderer(), *c), c->scene.render);
  const double vs_full = finished_psnr(gl_levels, without_levels(shared_gl_renderer(), *c), c->scene.render);
  std::printf("GL levels, %s, %s, %d×%d: vs CPU levels %.1f dB, vs GL blur_levels 0 %.1f dB\n", source.name,
              std::string(to_string(mode)).c_str(), size.width, size.height, vs_cpu, vs_full);
  RecordProperty("psnr_vs_cpu_db", std::to_string(vs_cpu));
  RecordProperty("psnr_vs_full_db", std::to_string(vs_full));
  EXPECT_GE(vs_cpu, 40.0);
  EXPECT_GE(vs_full, 40.0);
}

// R → 0: no slice's CoC spans three pixels, so no level is used, and DOF is the image without.
TEST_P(GlDofLevels, NarrowCocsUseNoLevelAndEqualNoDof) {
  FOCAL_REQUIRE_GL();
  const auto [source, mode, size] = GetParam();
  std::optional<TestCase> c = level_case(source, size, mode);
  ASSERT_TRUE(c) << "data/" << source.data_file << " is missing from the source tree";
  c->scene.dof.rate = mode == DofMode::calibrated ? 1e-4 : 1e-6; // as gl_dof_slice_distance_test.cpp
  EXPECT_EQ(coarsest_level(*c), 0);
  const Image levels = render(shared_gl_renderer(), *c);
  EXPECT_EQ(levels.pixels, without_levels(shared_gl_renderer(), *c).pixels) << "no level: the same passes";
  TestCase sharp = *c;
  sharp.scene.dof.enabled = false;
  const double db = finished_psnr(levels, render(shared_gl_renderer(), sharp), c->scene.render);
  std::printf("GL levels, %s, %s, %d×%d, R %g vs no DOF: %.1f dB\n", source.name, std::string(to_string(mode)).c_str(),
              size.width, size.height, c->scene.dof.rate, db);
  EXPECT_GE(db, 50.0);
}

INSTANTIATE_TEST_SUITE_P(Scenes, GlDofLevels,
                         ::testing::Combine(::testing::ValuesIn(k_sample_sources),
                                            ::testing::Values(DofMode::paper, DofMode::calibrated),
                                            ::testing::ValuesIn(k_sizes)),
                         [](const ::testing::TestParamInfo<std::tuple<SampleSource, DofMode, Size>>& param) {
                           const Size size = std::get<2>(param.param);
                           return param_name(std::get<0>(param.param)) + "_" +
                                  std::string(to_string(std::get<1>(param.param))) + "_" + std::to_string(size.width) +
                                  "x" + std::to_string(size.height);
                         });

// The render.gl_* options and chromatic aberration's channel frames with the levels in use: the
// CPU's levels within 40 dB still (half floats and the texture unit's 8-bit filter weights
// round; the others are the same sums).
TEST(GlDofLevels, MatchTheCpuWithEveryGlOption) {
  FOCAL_REQUIRE_GL();
  const std::optional<TestCase> base = level_case(k_sample_sources[1], k_sizes[0], DofMode::calibrated);
  ASSERT_TRUE(base) << "data/" << k_sample_sources[1].data_file << " is missing from the source tree";
  ASSERT_EQ(coarsest_level(*base), 2);
  for (int option = 0; option < 5; ++option) {
    TestCase c = *base;
    RenderSettings& r = c.scene.render;
    const char* name = "";
    switch (option) {
    case 0: r.gl_half_float = true, name = "half float"; break;
    case 1: r.gl_hardware_filter = true, name = "hardware filter"; break;
    case 2: r.gl_separable_blur = false, name = "one-pass blur"; break;
    case 3: c.scene.dof.axial_ca = 0.04, name = "axial CA"; break;
    default: c.scene.dof.grid = 3, c.scene.dof.mode = DofMode::paper, name = "paper, grid 3"; break;
    }
    const double db = finished_psnr(render(shared_gl_renderer(), c), render(shared_cpu_renderer(), c), r);
    std::printf("GL levels, chest-ct, 97×97, %s: vs CPU levels %.1f dB\n", name, db);
    EXPECT_GE(db, 40.0) << name;
  }
}

// Where the CPU averages a level's samples (coarse_shading off, or directional occlusion, whose
// planes are full-resolution), the GL renderer draws the frame at full resolution: the CPU
// drawing it so too is its like for like.
TEST(GlDofLevels, AveragedFramesAreDrawnAtFullResolution) {
  FOCAL_REQUIRE_GL();
  std::optional<TestCase> c = level_case(k_sample_sources[0], k_sizes[1], DofMode::calibrated);
  ASSERT_TRUE(c);
  c->scene.render.coarse_shading = false;
  ASSERT_EQ(coarsest_level(*c), 2);
  const Image gl_image = render(shared_gl_renderer(), *c);
  EXPECT_EQ(gl_image.pixels, without_levels(shared_gl_renderer(), *c).pixels);
  const double db = finished_psnr(gl_image, without_levels(shared_cpu_renderer(), *c), c->scene.render);
  std::printf("GL, coarse_shading off (full resolution) vs CPU blur_levels 0: %.1f dB\n", db);
  EXPECT_GE(db, 40.0);
}

} // namespace
} // namespace focal::test

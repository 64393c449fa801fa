// DOF sets at coarser resolution levels (docs/design.md §4, "Levels"): the levels are used
// where the CoC is wide, the images stay close to the full-resolution ones at every image size
// (odd sizes halve to ⌈·/2⌉) in both modes and both ways of shading a level, and R → 0 uses none.
#include <algorithm>

#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/frame/demo_scene.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/post_process.h>

#include "support/image_asserts.h"

namespace focal {

namespace {

const Volume& demo_volume() {
  static const Volume v = make_demo_volume(96);
  return v;
}

Scene wide_coc_scene(int size, DofMode mode, double rate) {
  Scene s = make_demo_scene();
  s.render.width = s.render.height = size;
  s.dof.focus = demo_volume().geometry.world_center();
  s.dof.mode = mode;
  s.dof.rate = rate;
  return s;
}

Image render(const Scene& scene) {
  auto renderer = cpu::make_cpu_renderer();
  return finish_image(renderer->render(scene, demo_volume()).image, scene.render);
}

int coarsest_level(const Scene& scene) {
  const FrameSetup frame = prepare_frame(scene, demo_volume());
  const std::vector<int>& level = frame.untilted_filters().level;
  return *std::max_element(level.begin(), level.end());
}

} // namespace

class DofLevels : public ::testing::TestWithParam<DofMode> {};

INSTANTIATE_TEST_SUITE_P(BothModes, DofLevels, ::testing::Values(DofMode::paper, DofMode::calibrated),
                         [](const auto& mode) { return std::string(to_string(mode.param)); });

TEST_P(DofLevels, StayCloseToFullResolutionAtEveryImageSize) {
  for (int size : {97, 128, 160}) {
    SCOPED_TRACE(size);
    Scene scene = wide_coc_scene(size, GetParam(), 0.2 * 128.0 / size); // the same CoCs in pixels
    scene.render.blur_levels = 0;
    const Image full = render(scene);
    scene.render.blur_levels = 2;
    ASSERT_EQ(coarsest_level(scene), 2) << "the CoC reaches 12 px";
    for (bool coarse : {true, false}) {
      SCOPED_TRACE(coarse ? "coarse shading" : "averaged samples");
      scene.render.coarse_shading = coarse;
      EXPECT_PSNR_AT_LEAST(render(scene), full, 40.0);
    }
    scene.render.blur_levels = 1;
    EXPECT_EQ(coarsest_level(scene), 1);
  }
}

TEST_P(DofLevels, NarrowCocsStayAtFullResolution) {
  Scene scene = wide_coc_scene(128, GetParam(), 1e-4);
  EXPECT_EQ(coarsest_level(scene), 0);
  const Image levels = render(scene);
  scene.render.blur_levels = 0;
  EXPECT_EQ(levels.pixels, render(scene).pixels) << "R → 0: no level is used";
}

TEST(DofLevels, RenderersWithoutLevelsGetFullResolutionFilters) {
  const Scene scene = wide_coc_scene(64, DofMode::calibrated, 0.2);
  const FrameSetup frame = prepare_frame(scene, demo_volume());
  Scene full_scene = scene;
  full_scene.render.blur_levels = 0;
  const FrameSetup full = prepare_frame(full_scene, demo_volume());
  const FrameSetup stripped = without_blur_levels(frame);
  EXPECT_EQ(stripped.blur_levels, 0);
  EXPECT_EQ(stripped.untilted_filters().radius, full.untilted_filters().radius);
  EXPECT_EQ(stripped.untilted_filters().level, full.untilted_filters().level);
  EXPECT_NE(frame.untilted_filters().radius, full.untilted_filters().radius) << "the levels change the radii";
}

} // namespace focal

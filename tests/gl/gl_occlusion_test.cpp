// The GL renderer has no directional occlusion yet (docs/design.md §2.1): it says so, naming
// the key, instead of drawing without it.
#include <string>

#include <gtest/gtest.h>

#include <focal/backends/gl/gl_renderer.h>
#include <focal/core/error.h>

#include "gl_test_support.h"
#include "support/test_volumes.h"

namespace focal {

TEST(GlOcclusion, IsRejectedNamingTheKey) {
  FOCAL_REQUIRE_GL();
  const Volume volume = test::make_volume({8, 8, 8}, glm::dvec3(1.0), [](int, int, int) { return 1.0f; });
  Scene scene = test::axis_scene(volume, 40.0, 16, test::step_tf(0.0, 0.5, {1, 1, 1, 0.1f}));
  auto renderer = gl::make_gl_renderer();
  EXPECT_NO_THROW(renderer->render(scene, volume));
  scene.shading.occlusion = OcclusionModel::directional;
  try {
    renderer->render(scene, volume);
    ADD_FAILURE() << "occlusion was drawn without it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.location(), "shading.occlusion");
  }
}

} // namespace focal

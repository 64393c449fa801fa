// The property test of tests/cpu/random_render_property_test.cpp on the GL backend: ≥ 1000 random valid
// volume/TF/shading/camera/DOF combinations at 8×8 (sometimes 5–9 px), every output pixel finite, in [0, 1] and
// premultiplied. One renderer for all cases, so its texture and buffer caches are exercised
// across changing volume sizes, TF kinds and image sizes too.
#include <random>

#include <gtest/gtest.h>

#include "gl_test_support.h"
#include "support/random_scenes.h"

namespace focal {

TEST(RandomRenderProperty, GlOutputsAreFinitePremultipliedAndInRange) {
  FOCAL_REQUIRE_GL();
  constexpr int k_cases = 1000;
  std::mt19937_64 rng(20261213);
  std::unique_ptr<Renderer> gl = gl::make_gl_renderer();
  int failures = 0, dof_cases = 0, inside_cases = 0, two_d = 0;
  for (int n = 0; n < k_cases && failures < 5; ++n) {
    const test::RandomCase c = test::random_case(rng);
    dof_cases += c.scene.dof.enabled;
    inside_cases += c.camera_inside;
    two_d += c.scene.transfer_function.kind == TfKind::two_d;
    Image image;
    try {
      image = gl->render(c.scene, c.volume).image;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "case " << n << " threw: " << e.what() << "\n" << c.description;
      ++failures;
      continue;
    }
    if (image.width != c.scene.render.width || image.height != c.scene.render.height) {
      ADD_FAILURE() << "case " << n << ": image size " << image.width << "x" << image.height << "\n" << c.description;
      ++failures;
      continue;
    }
    if (const std::string bad = test::check_pixels(image); !bad.empty()) {
      ADD_FAILURE() << "case " << n << " (gl): " << bad << "\n" << c.description;
      ++failures;
    }
  }
  EXPECT_GT(dof_cases, k_cases / 2);
  EXPECT_GT(inside_cases, k_cases / 20);
  EXPECT_GT(two_d, k_cases / 10);
}

} // namespace focal

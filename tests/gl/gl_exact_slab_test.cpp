// Analytic slabs against the closed form within 0.1 % on the GL renderer, in both
// classifications (tests/cpu/exact_slab_test.cpp for the CPU and the reference).
#include <gtest/gtest.h>

#include <focal/backends/gl/gl_renderer.h>

#include "gl_test_support.h"
#include "support/analytic_slabs.h"

namespace focal {

class GlExactSlabs : public ::testing::TestWithParam<Classification> {};

TEST_P(GlExactSlabs, CentrePixelMatchesTheClosedFormWithinATenthOfAPercent) {
  FOCAL_REQUIRE_GL();
  auto renderer = gl::make_gl_renderer();
  for (test::AnalyticSlab& slab : test::analytic_slabs()) {
    slab.scene.render.classification = GetParam();
    const double expected = test::closed_form_alpha(slab);
    const glm::vec4 p = renderer->render(slab.scene, slab.volume).image.at(16, 16);
    EXPECT_NEAR(p.a, expected, 1e-3 * expected + 1e-6) << slab.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Classifications, GlExactSlabs,
                         ::testing::Values(Classification::post, Classification::preintegrated),
                         [](const auto& info) { return std::string(to_string(info.param)); });

} // namespace focal

// Analytic slabs against the closed form 1 − (1 − α)^(L/ℓ_ref) within 0.1 %, on the CPU
// renderer (SIMD and scalar) and the reference, in both classifications (docs/design.md §2–3).
#include <gtest/gtest.h>

#include <focal/frame/renderer.h>

#include "support/analytic_slabs.h"
#include "support/simd_guard.h"

namespace focal {

namespace {
struct Case {
  std::string renderer;
  Classification classification;
  bool simd;
};

class ExactSlabs : public ::testing::TestWithParam<Case> {};
} // namespace

TEST_P(ExactSlabs, CentrePixelMatchesTheClosedFormWithinATenthOfAPercent) {
  const Case c = GetParam();
  const test::SimdGuard guard;
  set_simd_enabled(c.simd);
  auto renderer = make_renderer(c.renderer);
  for (test::AnalyticSlab& slab : test::analytic_slabs()) {
    slab.scene.render.classification = c.classification;
    const double expected = test::closed_form_alpha(slab);
    const glm::vec4 p = renderer->render(slab.scene, slab.volume).image.at(16, 16);
    EXPECT_NEAR(p.a, expected, 1e-3 * expected + 1e-6) << slab.name;
    if (slab.name == "homogeneous") // colour: the TF's, premultiplied
      EXPECT_NEAR(p.r, 0.8 * expected, 1e-3 * expected) << slab.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Renderers, ExactSlabs,
                         ::testing::Values(Case{"cpu", Classification::post, true},
                                           Case{"cpu", Classification::preintegrated, true},
                                           Case{"cpu", Classification::post, false},
                                           Case{"cpu", Classification::preintegrated, false},
                                           Case{"reference", Classification::post, true},
                                           Case{"reference", Classification::preintegrated, true}),
                         [](const auto& info) {
                           return info.param.renderer + "_" + std::string(to_string(info.param.classification)) +
                                  (info.param.simd ? "_simd" : "_scalar");
                         });

} // namespace focal

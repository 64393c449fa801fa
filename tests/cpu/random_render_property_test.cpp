// Property test: ≥ 1000 random valid combinations of volume (4–12³ voxels,
// random spacing, direction, origin, value scale, some NaN/Inf voxels), transfer function
// (1D or 2D), shading, camera (inside the volume too), focus and depth of field, rendered
// at 8×8 by the CPU slice renderer and, every fifth, by the thin-lens reference. Every
// output pixel must be finite, in [0, 1] and premultiplied (rgb ≤ α + ε).
//
// Shading is drawn with k_a + k_d + k_s ≤ 1: a sample's colour is then at most its TF
// colour, so compositing stays within [0, 1]. Larger sums (the defaults add up to 1.3)
// give HDR colour on purpose; the tone map brings it back (docs/scene-format.md).
#include <random>

#include <gtest/gtest.h>

#include <focal/frame/renderer.h>

#include "support/random_scenes.h"

namespace focal {

TEST(RandomRenderProperty, CpuAndReferenceOutputsAreFinitePremultipliedAndInRange) {
  constexpr int k_cases = 1000;
  std::mt19937_64 rng(20240601);
  auto slice = make_renderer("cpu");
  auto reference = make_renderer("reference");
  int failures = 0, dof_cases = 0, inside_cases = 0;
  for (int n = 0; n < k_cases && failures < 5; ++n) {
    const test::RandomCase c = test::random_case(rng);
    dof_cases += c.scene.dof.enabled;
    inside_cases += c.camera_inside;
    const bool use_reference = n % 5 == 0;
    Scene scene = c.scene;
    if (use_reference) {
      scene.render.renderer = "reference";
      scene.render.lens_samples = 3;
      scene.render.seed = static_cast<std::uint64_t>(n);
    }
    Image image;
    try {
      image = (use_reference ? reference : slice)->render(scene, c.volume).image;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "case " << n << " threw: " << e.what() << "\n" << c.description;
      ++failures;
      continue;
    }
    if (const std::string bad = test::check_pixels(image); !bad.empty()) {
      ADD_FAILURE() << "case " << n << (use_reference ? " (reference)" : " (slice)") << ": " << bad << "\n"
                    << c.description;
      ++failures;
    }
  }
  // The generator must cover what the test claims to cover.
  EXPECT_GT(dof_cases, k_cases / 2);
  EXPECT_GT(inside_cases, k_cases / 20);
}

} // namespace focal

// The CPU renderer's frames with the SIMD kernels against the same frames through the scalar
// shader (the kernel itself: tests/kernels/shade_span_test.cpp).
#include <gtest/gtest.h>

#include <random>

#include <focal/backends/cpu/cpu_renderer.h>

#include "support/random_scenes.h"
#include "support/simd_guard.h"

namespace focal {

TEST(SimdFrames, MatchScalarFrames) {
  test::SimdGuard guard;
  std::mt19937_64 rng(7);
  for (int c = 0; c < 100; ++c) {
    test::RandomCase rc = test::random_case(rng);
    rc.scene.render.width = rc.scene.render.height = 23;
    auto renderer = cpu::make_cpu_renderer();
    set_simd_enabled(true);
    const Image a = renderer->render(rc.scene, rc.volume).image;
    set_simd_enabled(false);
    const Image b = renderer->render(rc.scene, rc.volume).image;
    for (std::size_t i = 0; i < a.pixels.size(); ++i)
      ASSERT_TRUE(test::samples_close(a.pixels[i], b.pixels[i]) ||
                  glm::length(a.pixels[i] - b.pixels[i]) < 1e-4f) // compositing adds up rounding over slices
          << "case " << c << " pixel " << i << "\n"
          << rc.description;
  }
}

} // namespace focal

// The occlusion gather's stencil pass against its definition: the mean over the disk's taps of
// bilinear reads of the buffer, edges clamped, for radii within one texel (the nine-weight
// pass) and beyond it (the general one).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <focal/kernels/occlusion_gather.h>

namespace focal {

namespace {

float bilinear(const std::vector<float>& src, int w, int h, float x, float y) {
  const auto at = [&](int i, int j) {
    return src[static_cast<std::size_t>(std::clamp(j, 0, h - 1) * w + std::clamp(i, 0, w - 1))];
  };
  const float fx = std::floor(x), fy = std::floor(y);
  const int i = static_cast<int>(fx), j = static_cast<int>(fy);
  const float ax = x - fx, ay = y - fy;
  return (1 - ax) * (1 - ay) * at(i, j) + ax * (1 - ay) * at(i + 1, j) + (1 - ax) * ay * at(i, j + 1) +
         ax * ay * at(i + 1, j + 1);
}

class GatherRows : public ::testing::TestWithParam<float> {};

TEST_P(GatherRows, IsTheMeanOfTheTapsBilinearReads) {
  const float radius = GetParam();
  const std::vector<glm::vec2> taps = {{-0.5f, -0.5f}, {0.5f, -0.5f}, {-0.5f, 0.5f}, {0.5f, 0.5f},
                                       {0.0f, 0.8f},   {0.7f, 0.1f},  {-0.3f, 0.0f}};
  const int w = 37, h = 11;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> src(static_cast<std::size_t>(w * h)), dst(src.size(), -1.0f);
  for (float& v : src) v = u(rng);
  const GatherStencil stencil = gather_stencil(radius, taps);
  EXPECT_EQ(stencil.reach <= 1, radius < 1.0f / 0.8f) << "the nine-weight pass is the one under test";
  gather_rows(stencil, src.data(), dst.data(), w, h, 0, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double mean = 0.0;
      for (const glm::vec2& t : taps)
        mean += bilinear(src, w, h, static_cast<float>(x) + radius * t.x, static_cast<float>(y) + radius * t.y);
      mean /= static_cast<double>(taps.size());
      EXPECT_NEAR(dst[static_cast<std::size_t>(y * w + x)], mean, 2e-6) << x << ", " << y;
    }
}

INSTANTIATE_TEST_SUITE_P(Radii, GatherRows, ::testing::Values(0.0f, 0.3f, 0.9f, 1.2f, 2.6f));

} // namespace

} // namespace focal

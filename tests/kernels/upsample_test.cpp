// A DOF set's buffer from one level to the next finer (src/focal/kernels/upsample.h): the
// weights at the pixel centres, the content it reaches, and the variance it adds
// (upsample_variance, docs/design.md §4).
#include <algorithm>
#include <utility>

#include <gtest/gtest.h>

#include <focal/frame/circle_of_confusion.h>
#include <focal/kernels/upsample.h>

namespace focal::cpu {

TEST(Upsample, WeighsThreeQuartersOfTheNearerCoarsePixel) {
  // a row ramp and a column ramp: bilinear at the fine centres reproduces a linear function
  // (inside), clamps at the edges
  for (const auto [w, h] : {std::pair{9, 7}, std::pair{8, 6}}) {
    Image coarse((w + 1) / 2, (h + 1) / 2);
    for (int j = 0; j < coarse.height; ++j)
      for (int i = 0; i < coarse.width; ++i) coarse.at(i, j) = glm::vec4(i, j, 1.0f, 0.5f * i + j);
    Image fine(w, h);
    const PixelRect written = upsample_2x(coarse, {0, 0, coarse.width, coarse.height}, fine);
    EXPECT_EQ(written.x0, 0);
    EXPECT_EQ(written.y0, 0);
    EXPECT_EQ(written.x1, w);
    EXPECT_EQ(written.y1, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        // fine centre x + 0.5 lies at coarse continuous (x + 0.5) / 2, coarse centre i at i + 0.5
        const auto expect = [](int p, int n) { return std::clamp((p + 0.5f) / 2.0f - 0.5f, 0.0f, n - 1.0f); };
        const glm::vec4 v = fine.at(x, y);
        EXPECT_FLOAT_EQ(v.x, expect(x, coarse.width)) << x << "," << y;
        EXPECT_FLOAT_EQ(v.y, expect(y, coarse.height)) << x << "," << y;
        EXPECT_FLOAT_EQ(v.z, 1.0f) << "a constant stays constant";
      }
  }
}

TEST(Upsample, ReachesOnePixelAroundTheContentAndAddsItsVariance) {
  Image coarse(10, 10), fine(20, 20);
  coarse.at(4, 5) = glm::vec4(1.0f);
  const PixelRect written = upsample_2x(coarse, {4, 5, 5, 6}, fine);
  EXPECT_EQ(written.x0, 7);
  EXPECT_EQ(written.x1, 11);
  EXPECT_EQ(written.y0, 9);
  EXPECT_EQ(written.y1, 13);
  double mass = 0.0, mx = 0.0, mxx = 0.0;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) {
      const double a = fine.at(x, y).a;
      if (x < written.x0 || x >= written.x1 || y < written.y0 || y >= written.y1) EXPECT_EQ(a, 0.0) << x << "," << y;
      mass += a, mx += a * (x + 0.5), mxx += a * (x + 0.5) * (x + 0.5);
    }
  EXPECT_NEAR(mass, 4.0, 1e-6) << "a coarse pixel covers four fine ones";
  EXPECT_NEAR(mx / mass, 9.0, 1e-6) << "its centre, 2 · 4.5";
  EXPECT_NEAR(mxx / mass - 81.0, upsample_variance(1), 1e-5);
}

TEST(Upsample, EmptyContentWritesNothing) {
  Image coarse(4, 4, glm::vec4(1.0f)), fine(8, 8);
  EXPECT_TRUE(upsample_2x(coarse, {}, fine).empty());
  for (const glm::vec4& p : fine.pixels) EXPECT_EQ(p, glm::vec4(0.0f));
}

} // namespace focal::cpu

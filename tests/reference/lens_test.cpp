// Thin-lens geometry of the reference renderer (docs/design.md §6).
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include <focal/backends/reference/lens_sampling.h>
#include <focal/camera/camera.h>
#include <focal/frame/circle_of_confusion.h>
#include <focal/frame/focal_plane.h>

namespace focal {

TEST(LensRay, RaysOfOnePixelMeetOnTheFocalPlane) {
  const View view = View::make(Camera{{0, 0, 100}, {0, 0, 0}, {0, 1, 0}, 40.0}, 64, 48);
  const double zf = 80.0, rate = 0.3, aperture = rate * zf;
  const glm::dvec3 q = zf * view.pixel_dir(10, 37);
  const reference::LensGrid grid(64);
  for (int s = 0; s < grid.count(); ++s) {
    const reference::LensRay ray(q, zf, grid.sample(7, 123, s) * aperture);
    const glm::dvec3 p = ray.at(zf);
    EXPECT_NEAR(glm::length(p - q), 0.0, 1e-9);
  }
}

TEST(LensRay, SpreadAtDepthIsTheCircleOfConfusion) {
  const View view = View::make(Camera{{0, 0, 100}, {0, 0, 0}, {0, 1, 0}, 40.0}, 64, 64);
  const double zf = 80.0, rate = 0.3, aperture = rate * zf;
  const glm::dvec3 q = zf * view.pixel_dir(32, 32);
  for (double z : {40.0, 70.0, 120.0}) {
    // a ray from the lens rim lands R·|z − z_f| from the pinhole ray (docs/design.md §6)
    const reference::LensRay rim(q, zf, {aperture, 0.0});
    const reference::LensRay centre(q, zf, {0.0, 0.0});
    const double spread = glm::length(rim.at(z) - centre.at(z));
    EXPECT_NEAR(spread, rate * std::abs(z - zf), 1e-9);
    // in pixels it is the slice renderer's ρ
    EXPECT_NEAR(spread * view.pixels_per_unit / z, coc_pixels(z, zf, rate, view.pixels_per_unit), 1e-9);
  }
}

// docs/design.md §4.6: the reference aims pixel p's rays at its point on the tilted plane,
// q = z_f(p)·dir_p; at depth z they spread over a disk of radius a·|z − z_f(p)| / z_f(p).
TEST(LensRay, RaysMeetOnTheTiltedPlaneAndSpreadByThePixelsOwnFocus) {
  const View view = View::make(Camera{{0, 0, 100}, {0, 0, 0}, {0, 1, 0}, 40.0}, 64, 48);
  const FocalPlane plane{90.0, 0.6, -0.25};
  const double aperture = 5.0;
  const reference::LensGrid grid(64);
  for (const auto& [x, y] : {std::pair{3, 40}, {60, 2}, {32, 24}}) {
    const glm::dvec3 dir = view.pixel_dir(x, y);
    const double zp = plane.depth_along(dir);
    const glm::dvec3 q = zp * dir;
    EXPECT_NEAR(zp, 90.0 + q.y * 0.6 - q.x * 0.25, 1e-9) << "q lies on the plane";
    for (int s = 0; s < grid.count(); ++s) {
      const reference::LensRay ray(q, zp, grid.sample(3, 77, s) * aperture);
      EXPECT_NEAR(glm::length(ray.at(zp) - q), 0.0, 1e-9);
    }
    for (const double z : {50.0, 85.0, 140.0}) {
      const reference::LensRay rim(q, zp, {0.0, aperture});
      EXPECT_NEAR(glm::length(rim.at(z) - z / zp * q), aperture * std::abs(z - zp) / zp, 1e-9);
    }
  }
}

TEST(LensGrid, StratifiedSamplesCoverTheDiskOncePerStratum) {
  const reference::LensGrid grid(50);
  EXPECT_EQ(grid.nx, 8);
  EXPECT_EQ(grid.ny, 7);
  EXPECT_GE(grid.count(), 50);
  glm::dvec2 mean(0.0);
  for (int s = 0; s < grid.count(); ++s) {
    const glm::dvec2 p = grid.sample(1, 5, s);
    EXPECT_LE(glm::length(p), 1.0 + 1e-12);
    mean += p / static_cast<double>(grid.count());
  }
  EXPECT_LT(glm::length(mean), 0.05) << "stratified samples are balanced about the lens centre";
  // fixed seed: the same samples every time, different for another pixel
  EXPECT_EQ(grid.sample(1, 5, 3), grid.sample(1, 5, 3));
  EXPECT_NE(grid.sample(1, 5, 3), grid.sample(1, 6, 3));
}

TEST(LensGrid, ConcentricMapIsAreaPreserving) {
  // the quarter of the square u, v < 0.5 maps to a quarter of the disk's area
  int inside = 0, total = 0;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 200; ++j) {
      const glm::dvec2 p = reference::concentric_disk((i + 0.5) / 200.0, (j + 0.5) / 200.0);
      inside += glm::length(p) <= std::sqrt(0.5) ? 1 : 0;
      ++total;
    }
  EXPECT_NEAR(static_cast<double>(inside) / total, 0.5, 0.01);
}

// The progressive sequence is a (0, 2)-sequence in base 2 under any digital shift: the first
// 2^m points put exactly one point in each elementary interval [a/2^j, (a+1)/2^j) ×
// [b/2^(m−j), (b+1)/2^(m−j)), for every j, so a pixel stopped after any power of two is
// stratified in every aspect ratio.
TEST(ProgressiveLens, EveryPowerOfTwoPrefixIsANet) {
  using reference::ProgressiveLens;
  for (const std::uint32_t shift_u : {0U, 0x9E3779B9U}) {
    const std::uint32_t shift_v = shift_u * 3U + 12345U;
    for (int m = 0; m <= 10; ++m) {
      const std::uint32_t count = 1U << m;
      for (int j = 0; j <= m; ++j) {
        std::vector<int> hits(count, 0);
        for (std::uint32_t i = 0; i < count; ++i) {
          const std::uint32_t u = ProgressiveLens::radical_inverse(i) ^ shift_u;
          const std::uint32_t v = ProgressiveLens::sobol_second(i) ^ shift_v;
          const std::uint32_t a = j == 0 ? 0U : u >> (32 - j), b = m - j == 0 ? 0U : v >> (32 - (m - j));
          ++hits[(a << (m - j)) | b];
        }
        for (std::uint32_t c = 0; c < count; ++c)
          ASSERT_EQ(hits[c], 1) << "m=" << m << " j=" << j << " interval " << c << " shift " << shift_u;
      }
    }
  }
}

TEST(ProgressiveLens, SamplesLieOnTheDiskBalancedAndDifferPerPixel) {
  using reference::ProgressiveLens;
  for (const int count : {8, 64}) {
    glm::dvec2 mean(0.0);
    double radius2 = 0.0;
    for (int s = 0; s < count; ++s) {
      const glm::dvec2 p = ProgressiveLens::sample(1, 77, s);
      EXPECT_LE(glm::length(p), 1.0 + 1e-12);
      mean += p / static_cast<double>(count), radius2 += glm::dot(p, p) / count;
    }
    EXPECT_LT(glm::length(mean), count == 8 ? 0.2 : 0.05) << count << " samples are balanced about the centre";
    EXPECT_NEAR(radius2, 0.5, count == 8 ? 0.1 : 0.03) << "E|l|² = 1/2 on the unit disk";
  }
  EXPECT_EQ(ProgressiveLens::sample(1, 5, 3), ProgressiveLens::sample(1, 5, 3));
  EXPECT_NE(ProgressiveLens::sample(1, 5, 3), ProgressiveLens::sample(1, 6, 3));
  EXPECT_NE(ProgressiveLens::sample(1, 5, 3), ProgressiveLens::sample(2, 5, 3));
}

} // namespace focal

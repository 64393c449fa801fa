#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <focal/core/error.h>
#include <focal/frame/metrics.h>

#include "support/image_asserts.h"

namespace focal {
namespace {

using test::image_from_srgb8;

Image gradient(int w, int h) {
  return image_from_srgb8(w, h, [](int x, int y, int c) { return (x * 7 + y * 3 + c * 40) % 200 + 20; });
}

Image with_noise(const Image& image, int amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> noise(-amplitude, amplitude);
  const Image8 codes = to_srgb8_rgb(image);
  return image_from_srgb8(image.width, image.height, [&](int x, int y, int c) {
    const int v = codes.data[3 * (static_cast<std::size_t>(y) * image.width + x) + c] + noise(rng);
    return std::clamp(v, 0, 255);
  });
}

/// SSIM straight from the definition, one window at a time (oracle for the sliding sums).
double brute_force_ssim(const Image& a, const Image& b) {
  const Image8 qa = to_srgb8_rgb(a), qb = to_srgb8_rgb(b);
  const auto lum = [](const Image8& q, std::size_t i) {
    return 0.2126 * q.data[3 * i] + 0.7152 * q.data[3 * i + 1] + 0.0722 * q.data[3 * i + 2];
  };
  const int ww = std::min(8, a.width), wh = std::min(8, a.height);
  const double n = ww * wh, c1 = std::pow(0.01 * 255, 2), c2 = std::pow(0.03 * 255, 2);
  double total = 0;
  int count = 0;
  for (int y0 = 0; y0 + wh <= a.height; ++y0)
    for (int x0 = 0; x0 + ww <= a.width; ++x0) {
      double mx = 0, my = 0;
      for (int y = y0; y < y0 + wh; ++y)
        for (int x = x0; x < x0 + ww; ++x) {
          const std::size_t i = static_cast<std::size_t>(y) * a.width + x;
          mx += lum(qa, i) / n, my += lum(qb, i) / n;
        }
      double vx = 0, vy = 0, cxy = 0;
      for (int y = y0; y < y0 + wh; ++y)
        for (int x = x0; x < x0 + ww; ++x) {
          const std::size_t i = static_cast<std::size_t>(y) * a.width + x;
          const double dx = lum(qa, i) - mx, dy = lum(qb, i) - my;
          vx += dx * dx / (n - 1), vy += dy * dy / (n - 1), cxy += dx * dy / (n - 1);
        }
      total += (2 * mx * my + c1) * (2 * cxy + c2) / ((mx * mx + my * my + c1) * (vx + vy + c2));
      ++count;
    }
  return total / count;
}

TEST(Psnr, IdenticalImagesAreInfinite) {
  const Image a = gradient(16, 12);
  EXPECT_EQ(psnr_db(a, a), std::numeric_limits<double>::infinity());
}

TEST(Psnr, UniformOffsetMatchesClosedForm) {
  for (int d : {1, 5, 17}) {
    const Image a = image_from_srgb8(10, 7, [](int x, int y, int c) { return (x + y + c) % 3 + 100; });
    const Image b = image_from_srgb8(10, 7, [d](int x, int y, int c) { return (x + y + c) % 3 + 100 + d; });
    EXPECT_NEAR(psnr_db(a, b), 20.0 * std::log10(255.0 / d), 1e-9) << "offset " << d;
  }
}

TEST(Psnr, OffsetInOneChannelAveragesOverRgb) {
  const Image a = image_from_srgb8(4, 4, [](int, int, int) { return 50; });
  const Image b = image_from_srgb8(4, 4, [](int, int, int c) { return c == 1 ? 60 : 50; });
  EXPECT_NEAR(psnr_db(a, b), 10.0 * std::log10(255.0 * 255.0 / (100.0 / 3.0)), 1e-9);
}

TEST(Psnr, TransparencyCountsAsOverBlack) {
  Image a(3, 3, glm::vec4(0.2f, 0.1f, 0.05f, 0.5f)); // premultiplied
  const Image over_black = composite_over(a, {0, 0, 0, 1});
  EXPECT_EQ(psnr_db(a, over_black), std::numeric_limits<double>::infinity());
}

TEST(Psnr, RejectsDifferentSizes) {
  EXPECT_THROW(psnr_db(Image(4, 4), Image(4, 5)), InputError);
  EXPECT_THROW(ssim(Image(4, 4), Image(5, 4)), InputError);
  EXPECT_THROW(difference_image(Image(4, 4), Image(5, 4)), InputError);
}

TEST(Ssim, IdenticalImagesAreExactlyOne) {
  const Image a = with_noise(gradient(33, 21), 30, 1);
  EXPECT_EQ(ssim(a, a), 1.0);
}

TEST(Ssim, DropsWithNoiseAmplitude) {
  const Image a = gradient(48, 40);
  const double low = ssim(a, with_noise(a, 4, 2));
  const double high = ssim(a, with_noise(a, 40, 3));
  EXPECT_LT(low, 1.0);
  EXPECT_LT(high, low);
  EXPECT_LT(high, 0.8);
}

TEST(Ssim, IsSymmetric) {
  const Image a = gradient(30, 20), b = with_noise(a, 25, 4);
  EXPECT_EQ(ssim(a, b), ssim(b, a));
}

TEST(Ssim, MatchesPerWindowDefinition) {
  const Image a = with_noise(gradient(23, 17), 20, 5), b = with_noise(a, 15, 6);
  EXPECT_NEAR(ssim(a, b), brute_force_ssim(a, b), 1e-12);
  const Image small_a = with_noise(gradient(5, 3), 20, 7), small_b = with_noise(small_a, 30, 8);
  EXPECT_NEAR(ssim(small_a, small_b), brute_force_ssim(small_a, small_b), 1e-12);
}

TEST(Ssim, UniformImagesGiveLuminanceTermClosedForm) {
  const Image a = image_from_srgb8(12, 12, [](int, int, int) { return 100; });
  const Image b = image_from_srgb8(12, 12, [](int, int, int) { return 140; });
  const double c1 = std::pow(0.01 * 255, 2);
  EXPECT_NEAR(ssim(a, b), (2.0 * 100 * 140 + c1) / (100.0 * 100 + 140.0 * 140 + c1), 1e-12);
}

TEST(DifferenceImage, IsAmplifiedAbsoluteDifferenceOfSrgbCodes) {
  const Image a = image_from_srgb8(3, 1, [](int x, int, int c) { return 100 + x * 10 + c; });
  const Image b = image_from_srgb8(3, 1, [](int x, int, int c) { return 100 - x * 10 + c; });
  const Image8 diff = to_srgb8_rgb(difference_image(a, b, 8.0f));
  EXPECT_EQ(diff.data[0], 0);
  EXPECT_EQ(diff.data[3], 160); // |20| × 8
  EXPECT_EQ(diff.data[6], 255); // |40| × 8 clamped
  EXPECT_EQ(difference_image(a, b).at(1, 0).a, 1.0f);
}

TEST(ImageAsserts, PassAndFailAtThresholds) {
  const Image a = gradient(16, 16), b = with_noise(a, 3, 9);
  EXPECT_PSNR_AT_LEAST(a, a, 1000.0);
  EXPECT_PSNR_AT_LEAST(a, b, 30.0);
  EXPECT_SSIM_AT_LEAST(a, b, 0.5);
  EXPECT_FALSE(test::psnr_at_least("a", "b", "60", a, b, 60.0));
  EXPECT_FALSE(test::psnr_at_least("a", "c", "0", a, Image(2, 2), 0.0));
}

} // namespace
} // namespace focal

#pragma once
// Image comparisons by PSNR/SSIM thresholds (docs/conventions.md "Tests"), printing the value.
#include <gtest/gtest.h>

#include <focal/core/image.h>

namespace focal::test {

/// gtest predicate-formatter: PSNR(a, b) ≥ min_db (docs/design.md §7, 8-bit sRGB).
::testing::AssertionResult psnr_at_least(const char* a_expr, const char* b_expr, const char* min_expr, const Image& a,
                                         const Image& b, double min_db);
/// gtest predicate-formatter: SSIM(a, b) ≥ min_ssim.
::testing::AssertionResult ssim_at_least(const char* a_expr, const char* b_expr, const char* min_expr, const Image& a,
                                         const Image& b, double min_ssim);

/// An image of 8-bit sRGB codes given as a function (x, y, channel) → code, opaque; it
/// quantises back to exactly those codes.
template <class Codes> Image image_from_srgb8(int width, int height, Codes&& codes) {
  Image image(width, height, glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 3; ++c) image.at(x, y)[c] = srgb8_to_linear(static_cast<std::uint8_t>(codes(x, y, c)));
  return image;
}

} // namespace focal::test

#define EXPECT_PSNR_AT_LEAST(a, b, min_db) EXPECT_PRED_FORMAT3(::focal::test::psnr_at_least, a, b, min_db)
#define ASSERT_PSNR_AT_LEAST(a, b, min_db) ASSERT_PRED_FORMAT3(::focal::test::psnr_at_least, a, b, min_db)
#define EXPECT_SSIM_AT_LEAST(a, b, min_ssim) EXPECT_PRED_FORMAT3(::focal::test::ssim_at_least, a, b, min_ssim)

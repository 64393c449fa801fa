#include <gtest/gtest.h>

#include <limits>

#include <focal/core/image.h>

namespace focal {

TEST(Srgb8, EveryCodeRoundTripsExactly) {
  for (int c = 0; c <= 255; ++c) EXPECT_EQ(linear_to_srgb8(srgb8_to_linear(static_cast<std::uint8_t>(c))), c);
}

TEST(Srgb8, ClampsOutOfRangeAndNan) {
  EXPECT_EQ(linear_to_srgb8(-1.0f), 0);
  EXPECT_EQ(linear_to_srgb8(2.0f), 255);
  EXPECT_EQ(linear_to_srgb8(std::numeric_limits<float>::quiet_NaN()), 0);
}

TEST(Srgb8, RgbaUnpremultipliesAndRgbIsOverBlack) {
  Image img(2, 1);
  const float half = srgb8_to_linear(128);
  img.at(0, 0) = {half * 0.5f, 0.0f, 0.0f, 0.5f};
  const Image8 rgba = to_srgb8_rgba(img);
  EXPECT_EQ(rgba.data[0], 128);
  EXPECT_EQ(rgba.data[3], 128); // round(0.5 · 255)
  EXPECT_EQ(rgba.data[7], 0);   // fully transparent pixel
  const Image8 rgb = to_srgb8_rgb(img);
  EXPECT_EQ(rgb.channels, 3);
  EXPECT_EQ(rgb.data[0], linear_to_srgb8(half * 0.5f));
}

} // namespace focal

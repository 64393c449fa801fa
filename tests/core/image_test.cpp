#include <gtest/gtest.h>

#include <focal/core/image.h>

namespace focal {

TEST(Image, SrgbRoundTripsWithinOneCode) {
  for (int i = 0; i <= 255; ++i) {
    const float enc = i / 255.0f;
    EXPECT_NEAR(linear_to_srgb(srgb_to_linear(enc)), enc, 1e-5f);
  }
}

TEST(Image, CompositeOverOpaqueBackgroundIsOpaque) {
  Image img(2, 1);
  img.at(0, 0) = {0.25f, 0.0f, 0.0f, 0.5f}; // premultiplied half-transparent red
  const Image out = composite_over(img, {0.0f, 0.0f, 1.0f, 1.0f});
  EXPECT_FLOAT_EQ(out.at(0, 0).r, 0.25f);
  EXPECT_FLOAT_EQ(out.at(0, 0).b, 0.5f);
  EXPECT_FLOAT_EQ(out.at(0, 0).a, 1.0f);
  EXPECT_FLOAT_EQ(out.at(1, 0).b, 1.0f);
}

} // namespace focal

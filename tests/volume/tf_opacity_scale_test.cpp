// transfer_function.opacity_scale: every opacity of the rasterised TF scaled, clamped at 1.
#include <gtest/gtest.h>

#include <focal/volume/transfer_function.h>

namespace focal {

namespace {
TransferFunction ramp() {
  TransferFunction tf;
  tf.tf1d.points = {{0.0, {1, 0, 0, 0.0f}}, {1.0, {0, 1, 0, 0.8f}}};
  return tf;
}
} // namespace

TEST(TfOpacityScale, ScalesEveryOpacityAndKeepsColour) {
  const TfLut base = make_tf_lut(ramp(), 0.0, 1.0, 1.0, 64, 1);
  TransferFunction half = ramp();
  half.opacity_scale = 0.5;
  const TfLut scaled = make_tf_lut(half, 0.0, 1.0, 1.0, 64, 1);
  ASSERT_EQ(base.table.size(), scaled.table.size());
  for (std::size_t i = 0; i < base.table.size(); ++i) {
    EXPECT_FLOAT_EQ(scaled.table[i].a, 0.5f * base.table[i].a) << i;
    EXPECT_EQ(glm::vec3(scaled.table[i]), glm::vec3(base.table[i])) << i;
  }
}

TEST(TfOpacityScale, ClampsAtOneAndZeroHidesEverything) {
  TransferFunction tf = ramp();
  tf.opacity_scale = 10.0;
  for (const glm::vec4& e : make_tf_lut(tf, 0.0, 1.0, 1.0, 64, 1).table) EXPECT_LE(e.a, 1.0f);
  EXPECT_EQ(make_tf_lut(tf, 0.0, 1.0, 1.0, 64, 1).table.back().a, 1.0f);
  tf.opacity_scale = 0.0;
  const TfLut hidden = make_tf_lut(tf, 0.0, 1.0, 1.0, 64, 1);
  EXPECT_LT(hidden.last_visible, hidden.first_visible) << "no visible bin";
}

} // namespace focal

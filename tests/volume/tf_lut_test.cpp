// TfLut's visible range: every value the lookup makes visible lies inside it (the SIMD
// kernel skips the lookup outside), and it is no wider than the visible bins plus two.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <focal/volume/transfer_function.h>

namespace focal {
namespace {

TransferFunction one_d(std::vector<TfPoint> points) {
  TransferFunction tf;
  tf.tf1d.points = std::move(points);
  return tf;
}

// Sweeps values over and beyond the LUT's range (steps far finer than a bin, bin edges
// included) and checks that each one with non-zero opacity lies in visible_coords.
void expect_visible_inside(const TfLut& lut, float gradient) {
  float lo, hi;
  lut.visible_coords(lo, hi);
  const double range = lut.value_max - lut.value_min;
  for (int i = -2000; i <= 12000; ++i) {
    const auto value = static_cast<float>(lut.value_min + range * i / 10000.0);
    const float coord = static_cast<float>(value - lut.value_min) * lut.value_scale;
    if (lut.lookup(value, gradient).a > 0.0f) {
      ASSERT_GE(coord, lo) << "value " << value;
      ASSERT_LE(coord, hi) << "value " << value;
    }
  }
}

TEST(TfLut, VisibleRangeIsTheVisibleBinsGrownByOne) {
  // opaque only around 0.5: bins ~[40, 59] of 100 visible, transparent edges
  const TfLut lut = make_tf_lut(
      one_d({{0.0, {1, 1, 1, 0}}, {0.4, {1, 1, 1, 0}}, {0.5, {1, 1, 1, 1}}, {0.6, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 0}}}),
      0.0, 1.0, 1.0, 100);
  EXPECT_EQ(lut.first_visible, 40);
  EXPECT_EQ(lut.last_visible, 59);
  float lo, hi;
  lut.visible_coords(lo, hi);
  EXPECT_FLOAT_EQ(lo, 39.25f);
  EXPECT_FLOAT_EQ(hi, 60.75f);
  expect_visible_inside(lut, 0.0f);
  // a value two bins outside on either side looks up zero opacity
  EXPECT_EQ(lut.lookup(0.38f).a, 0.0f);
  EXPECT_EQ(lut.lookup(0.62f).a, 0.0f);
}

TEST(TfLut, VisibleEdgeBinLeavesThatSideUnbounded) {
  // the first bin is visible: every value below the range clamps to it
  const TfLut low = make_tf_lut(one_d({{0.0, {1, 1, 1, 0.5f}}, {0.3, {1, 1, 1, 0}}}), 0.0, 1.0, 1.0, 64);
  float lo, hi;
  low.visible_coords(lo, hi);
  EXPECT_TRUE(std::isinf(lo) && lo < 0.0f);
  EXPECT_TRUE(std::isfinite(hi));
  expect_visible_inside(low, 0.0f);
  const TfLut high = make_tf_lut(one_d({{0.7, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 0.5f}}}), 0.0, 1.0, 1.0, 64);
  high.visible_coords(lo, hi);
  EXPECT_TRUE(std::isfinite(lo));
  EXPECT_TRUE(std::isinf(hi) && hi > 0.0f);
  expect_visible_inside(high, 0.0f);
}

TEST(TfLut, TransparentTfHasAnEmptyVisibleRange) {
  const TfLut lut = make_tf_lut(one_d({{0.0, {1, 1, 1, 0}}, {1.0, {1, 1, 1, 0}}}), 0.0, 1.0, 1.0, 32);
  float lo, hi;
  lut.visible_coords(lo, hi);
  EXPECT_GT(lo, hi);
}

TEST(TfLut, RandomTfsKeepEveryVisibleValueInside) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    // a few knots, most of them transparent, over a random data range and bin count
    std::vector<TfPoint> points;
    double value = -1.0 + unit(rng);
    for (int k = 0; k < 6; ++k, value += 0.05 + unit(rng))
      points.push_back({value, {1, 1, 1, unit(rng) < 0.3 ? static_cast<float>(unit(rng)) : 0.0f}});
    const double lo = -1.0 + 2.0 * unit(rng), hi = lo + 0.5 + 4.0 * unit(rng);
    const TfLut lut = make_tf_lut(one_d(points), lo, hi, 1.0, 8 + static_cast<int>(unit(rng) * 300));
    expect_visible_inside(lut, 0.0f);
  }
}

TEST(TfLut, TwoDimensionalVisibleRangeCoversEveryGradient) {
  TransferFunction tf;
  tf.kind = TfKind::two_d;
  // visible at value 0.3 only for large gradients, at 0.8 only for small ones
  tf.tf2d.primitives = {{Tf2DShape::box, {0.3, 0.9}, {0.05, 0.1}, {1, 1, 1, 1}},
                        {Tf2DShape::box, {0.8, 0.1}, {0.05, 0.1}, {1, 1, 1, 1}}};
  const TfLut lut = make_tf_lut(tf, 0.0, 1.0, 1.0, 100, 20);
  EXPECT_EQ(lut.first_visible, 25);
  EXPECT_EQ(lut.last_visible, 84);
  for (float gradient : {0.0f, 0.05f, 0.5f, 0.9f, 1.0f, 2.0f}) expect_visible_inside(lut, gradient);
}

} // namespace
} // namespace focal

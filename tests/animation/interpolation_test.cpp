// Keyframe interpolation: known answers for each mode.
#include <vector>

#include <gtest/gtest.h>

#include <focal/animation/interpolation.h>

namespace focal {

namespace {
const std::vector<double> k_times{0.0, 1.0, 3.0, 4.0};
const std::vector<double> k_values{2.0, 6.0, -1.0, 5.0};
constexpr Interpolation k_modes[] = {Interpolation::step, Interpolation::linear, Interpolation::smooth,
                                     Interpolation::catmull_rom};
} // namespace

TEST(Interpolation, EveryModeIsExactAtItsKeys) {
  for (Interpolation mode : k_modes)
    for (std::size_t i = 0; i < k_times.size(); ++i)
      EXPECT_EQ(interpolate(k_times, k_values, mode, k_times[i]), k_values[i]) << to_string(mode) << " key " << i;
}

TEST(Interpolation, LinearMidpointIsTheMean) {
  EXPECT_DOUBLE_EQ(interpolate(k_times, k_values, Interpolation::linear, 0.5), 4.0);
  EXPECT_DOUBLE_EQ(interpolate(k_times, k_values, Interpolation::linear, 2.0), 2.5);
}

TEST(Interpolation, StepHoldsThePreviousKeyUntilTheNext) {
  EXPECT_EQ(interpolate(k_times, k_values, Interpolation::step, 0.999), 2.0);
  EXPECT_EQ(interpolate(k_times, k_values, Interpolation::step, 2.9), 6.0);
  EXPECT_EQ(interpolate(k_times, k_values, Interpolation::step, 3.0), -1.0);
}

TEST(Interpolation, EndValuesHoldOutsideTheKeys) {
  for (Interpolation mode : k_modes) {
    EXPECT_EQ(interpolate(k_times, k_values, mode, -1.0), 2.0) << to_string(mode);
    EXPECT_EQ(interpolate(k_times, k_values, mode, 9.0), 5.0) << to_string(mode);
  }
}

TEST(Interpolation, SmoothEaseIsMonotoneWithRestingEnds) {
  EXPECT_EQ(smooth_ease(0.0), 0.0);
  EXPECT_EQ(smooth_ease(1.0), 1.0);
  EXPECT_DOUBLE_EQ(smooth_ease(0.5), 0.5);
  double previous = 0.0;
  for (int i = 1; i <= 1000; ++i) {
    const double e = smooth_ease(i / 1000.0);
    EXPECT_GT(e, previous) << i;
    previous = e;
  }
  // zero slope at both ends: the first and last steps are far smaller than the middle one
  const double h = 1e-4;
  EXPECT_LT(smooth_ease(h) / h, 1e-3);
  EXPECT_LT((1.0 - smooth_ease(1.0 - h)) / h, 1e-3);
  EXPECT_NEAR((smooth_ease(0.5 + h) - smooth_ease(0.5 - h)) / (2 * h), 1.5, 1e-6);
}

TEST(Interpolation, SmoothStaysBetweenNeighbouringKeys) {
  for (double t = 0.0; t <= 4.0; t += 0.01) {
    const double v = interpolate(k_times, k_values, Interpolation::smooth, t);
    EXPECT_GE(v, -1.0);
    EXPECT_LE(v, 6.0);
  }
}

TEST(Interpolation, CatmullRomReproducesAStraightLine) {
  const std::vector<double> times{0.0, 0.5, 2.0, 3.0}, line{1.0, 2.0, 5.0, 7.0}; // v = 1 + 2t
  for (double t = 0.0; t <= 3.0; t += 0.125)
    EXPECT_NEAR(interpolate(times, line, Interpolation::catmull_rom, t), 1.0 + 2.0 * t, 1e-12) << t;
}

TEST(Interpolation, ChannelsOfAVectorAreInterpolatedEachOnTheirOwn) {
  const std::vector<double> times{0.0, 2.0};
  const std::vector<std::vector<double>> values{{0.0, 10.0, -4.0}, {1.0, 20.0, 4.0}};
  const std::vector<double> mid = interpolate(times, values, Interpolation::linear, 1.0);
  EXPECT_EQ(mid, (std::vector<double>{0.5, 15.0, 0.0}));
}

TEST(Interpolation, OneKeyIsAConstant) {
  const std::vector<double> times{1.0}, values{3.5};
  for (Interpolation mode : k_modes) EXPECT_EQ(interpolate(times, values, mode, 7.0), 3.5);
}

} // namespace focal

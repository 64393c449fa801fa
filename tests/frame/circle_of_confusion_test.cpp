// Circle of confusion and the calibrated filter radii (docs/design.md §4–5).
#include <algorithm>
#include <cmath>
#include <tuple>

#include <gtest/gtest.h>

#include <focal/frame/circle_of_confusion.h>

namespace focal {

TEST(CircleOfConfusion, GrowsLinearlyWithDistanceFromTheFocalPlane) {
  EXPECT_DOUBLE_EQ(coc_pixels(50.0, 50.0, 0.3, 100.0), 0.0);
  EXPECT_DOUBLE_EQ(coc_pixels(60.0, 50.0, 0.3, 100.0), 0.3 * 10.0 * 100.0 / 60.0);
  EXPECT_DOUBLE_EQ(coc_pixels(40.0, 50.0, 0.3, 100.0), 0.3 * 10.0 * 100.0 / 40.0);
}

TEST(GridFilter, OffsetsAreSymmetric) {
  for (int n = 1; n <= 5; ++n) {
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += grid_factor(i, n);
    EXPECT_NEAR(sum, 0.0, 1e-12) << n;
  }
  EXPECT_DOUBLE_EQ(grid_factor(0, 2), -0.5);
  EXPECT_DOUBLE_EQ(grid_factor(1, 3), 0.0);
}

TEST(GridFilter, BilinearTapVarianceIsLinearBelowOnePixel) {
  EXPECT_DOUBLE_EQ(bilinear_tap_variance(0.0), 0.0);
  EXPECT_DOUBLE_EQ(bilinear_tap_variance(0.3), 0.3); // o, not o²
  EXPECT_DOUBLE_EQ(bilinear_tap_variance(1.0), 1.0);
  EXPECT_DOUBLE_EQ(bilinear_tap_variance(2.25), 4.0 + 5.0 * 0.25); // i² + (2i+1) f
  EXPECT_DOUBLE_EQ(bilinear_tap_variance(-2.25), bilinear_tap_variance(2.25));
  // integer offsets: exactly o²
  for (int o = 0; o < 6; ++o) EXPECT_DOUBLE_EQ(bilinear_tap_variance(o), o * o);
}

TEST(GridFilter, RadiusForVarianceInvertsTheVariance) {
  for (int n : {2, 3, 4})
    for (double v : {0.01, 0.2, 1.0, 7.5, 40.0}) {
      const double r = grid_radius_for_variance(v, n);
      EXPECT_NEAR(grid_filter_variance(r, n), v, 1e-9 * std::max(1.0, v)) << "n=" << n << " v=" << v;
    }
  EXPECT_EQ(grid_radius_for_variance(0.0, 2), 0.0);
}

TEST(SliceFilters, PaperModeUsesTheCircleOfConfusion) {
  SlicePlan plan;
  plan.focus_depth = 50.0;
  plan.delta = 1.0;
  plan.depths = {47, 48, 49, 50, 51, 52};
  plan.first_back = 3;
  DofSettings dof{true, DofMode::paper, std::nullopt, 0.2, 2};
  const SliceFilters f = slice_filters(plan, dof, 100.0);
  for (int k = 0; k < 6; ++k) {
    EXPECT_DOUBLE_EQ(f.dilation[k], coc_pixels(plan.depths[k], 50.0, 0.2, 100.0));
    EXPECT_DOUBLE_EQ(f.radius[k], f.dilation[k]);
  }
}

TEST(SliceFilters, CalibratedVariancesSumToTheThinLensCoc) {
  SlicePlan plan;
  plan.focus_depth = 50.0;
  plan.delta = 0.25;
  for (int k = -40; k <= 40; ++k) plan.depths.push_back(50.0 + 0.25 * k);
  plan.first_back = 40;
  DofSettings dof{true, DofMode::calibrated, std::nullopt, 0.2, 3};
  const SliceFilters f = slice_filters(plan, dof, 100.0, 0.0); // no merging: exact per slice
  // a feature on slice t of the front set is blurred by the filters of slices t+1 .. T
  for (int t : {0, 10, 30}) {
    double sum = 0.0;
    for (int u = t + 1; u < plan.first_back; ++u) sum += grid_filter_variance(f.radius[u], 3);
    const double rho_t = f.dilation[t], rho_last = f.dilation[plan.first_back - 1];
    EXPECT_NEAR(sum, (rho_t * rho_t - rho_last * rho_last) / 4.0, 1e-6) << t;
  }
  // back set, visited far → near
  const int last = plan.slice_count() - 1;
  double sum = 0.0;
  for (int u = last - 1; u >= plan.first_back; --u) sum += grid_filter_variance(f.radius[u], 3);
  EXPECT_NEAR(sum, f.dilation[last] * f.dilation[last] / 4.0, 1e-6); // ρ = 0 at the focal plane
  EXPECT_EQ(f.radius[0], 0.0);                                       // nothing to blur before the first slice
  EXPECT_EQ(f.radius[last], 0.0);
}

TEST(SliceFilters, MergedCalibratedBlursAreOffByAtMostHalfARun) {
  SlicePlan plan;
  plan.focus_depth = 50.0;
  plan.delta = 0.25;
  for (int k = -40; k <= 40; ++k) plan.depths.push_back(50.0 + 0.25 * k);
  plan.first_back = 40;
  DofSettings dof{true, DofMode::calibrated, std::nullopt, 0.2, 2};
  const SliceFilters exact = slice_filters(plan, dof, 100.0, 0.0);
  const SliceFilters merged = slice_filters(plan, dof, 100.0);
  int passes = 0, exact_passes = 0;
  for (int k = 0; k < plan.slice_count(); ++k) passes += merged.radius[k] > 0.0, exact_passes += exact.radius[k] > 0.0;
  EXPECT_LT(passes, exact_passes) << "merging saves blur passes";
  // every feature of the front set gets its thin-lens variance within half a run's bound
  // (a run may overshoot its bound by one slice's increment)
  double largest_step = 0.0;
  for (int u = 0; u < plan.first_back; ++u)
    largest_step = std::max(largest_step, grid_filter_variance(exact.radius[u], 2));
  for (int t = 0; t < plan.first_back; ++t) {
    double want = 0.0, got = 0.0;
    for (int u = t + 1; u < plan.first_back; ++u) {
      want += grid_filter_variance(exact.radius[u], 2);
      got += grid_filter_variance(merged.radius[u], 2);
    }
    const double rho = merged.dilation[t];
    const double bound = std::max(k_calibrated_merge_variance, k_calibrated_merge_fraction * rho * rho / 4.0);
    EXPECT_NEAR(got, want, 0.5 * (bound + largest_step) + 1e-9) << t;
  }
  // the total over a set is kept exactly
  double want = 0.0, got = 0.0;
  for (int u = 0; u < plan.first_back; ++u)
    want += grid_filter_variance(exact.radius[u], 2), got += grid_filter_variance(merged.radius[u], 2);
  EXPECT_NEAR(got, want, 1e-9);
}

} // namespace focal

namespace focal {

namespace {

// A plan whose CoC reaches 20 px in front and 13 px behind (rate 0.2, 400 px per unit).
SlicePlan wide_plan() {
  SlicePlan plan;
  plan.focus_depth = 50.0;
  plan.delta = 0.25;
  for (int k = -40; k <= 40; ++k) plan.depths.push_back(50.0 + 0.25 * k);
  plan.first_back = 40;
  return plan;
}

} // namespace

TEST(SliceFilters, LevelsFollowTheCocTowardsTheFocalPlane) {
  const SlicePlan plan = wide_plan();
  for (const DofMode mode : {DofMode::paper, DofMode::calibrated})
    for (int levels : {0, 1, 2, 3}) {
      const DofSettings dof{true, mode, std::nullopt, 0.2, 2};
      const SliceFilters f =
          slice_filters(plan, dof, 400.0, k_calibrated_merge_variance, k_calibrated_merge_fraction, levels);
      int used = 0;
      const auto check_set = [&](int begin, int end, int step) {
        int previous = levels;
        for (int k = begin; k != end; k += step) {
          const int l = f.level[k];
          EXPECT_LE(l, previous) << "a set's buffer only gets finer, slice " << k;
          if (l > 0) EXPECT_GE(f.dilation[k], k_level_coc * std::ldexp(1.0, l)) << k;
          if (l < previous) EXPECT_LT(f.dilation[k], k_level_coc * std::ldexp(1.0, l + 1)) << "the coarsest, " << k;
          previous = l, used = std::max(used, l);
        }
      };
      check_set(0, plan.first_back, 1);
      check_set(plan.slice_count() - 1, plan.first_back - 1, -1);
      EXPECT_EQ(used, std::min(levels, 2)) << "ρ reaches 20 px: levels 1 and 2 (3·2² = 12 ≤ 20 < 24)";
    }
  // no levels: the filters of the call without them
  const DofSettings dof{true, DofMode::calibrated, std::nullopt, 0.2, 2};
  EXPECT_EQ(slice_filters(plan, dof, 400.0).radius,
            slice_filters(plan, dof, 400.0, k_calibrated_merge_variance, k_calibrated_merge_fraction, 0).radius);
}

TEST(SliceFilters, LevelChangesArePaidOutOfTheCalibratedVariance) {
  const SlicePlan plan = wide_plan();
  for (int grid : {2, 3}) {
    const DofSettings dof{true, DofMode::calibrated, std::nullopt, 0.2, grid};
    const SliceFilters exact = slice_filters(plan, dof, 400.0, 0.0, 0.0);
    const SliceFilters f = slice_filters(plan, dof, 400.0, k_calibrated_merge_variance, k_calibrated_merge_fraction, 2);
    // what a feature on slice t receives: the box of its level, then each blur (in its
    // level's pixels) and each level change's upsample
    const auto received = [&](int t, int end, int step) {
      double sum = downsample_variance(f.level[t]);
      for (int u = t + step; u != end; u += step) {
        const double s = std::ldexp(1.0, f.level[u]);
        sum += s * s * grid_filter_variance(f.radius[u] / s, grid);
        for (int l = f.level[u - step]; l > f.level[u]; --l) sum += upsample_variance(l);
      }
      return sum;
    };
    double largest_step = 0.0;
    for (int u = 0; u < plan.slice_count(); ++u)
      largest_step = std::max(largest_step, grid_filter_variance(exact.radius[u], grid));
    for (auto [begin, end, step] :
         {std::tuple{0, plan.first_back, 1}, std::tuple{plan.slice_count() - 1, plan.first_back - 1, -1}}) {
      const double rho_end = f.dilation[end - step];
      for (int t = begin; t != end; t += step) {
        const double rho = f.dilation[t], want = (rho * rho - rho_end * rho_end) / 4.0;
        const double bound = std::max(k_calibrated_merge_variance, k_calibrated_merge_fraction * rho * rho / 4.0);
        // off by at most half a run, or by an upsample paid ahead of what the feature owes
        EXPECT_NEAR(received(t, end, step), want, 0.5 * (bound + largest_step) + level_change_variance(2) + 1e-9)
            << "grid " << grid << " slice " << t;
      }
      EXPECT_NEAR(received(begin, end, step), (f.dilation[begin] * f.dilation[begin] - rho_end * rho_end) / 4.0, 1e-9)
          << "the set's total is kept exactly";
    }
  }
}

TEST(SliceFilters, LevelVariances) {
  EXPECT_DOUBLE_EQ(upsample_variance(1), 0.75);   // 3/16 of (2 px)²
  EXPECT_DOUBLE_EQ(upsample_variance(2), 3.0);    // 3/16 of (4 px)²
  EXPECT_DOUBLE_EQ(downsample_variance(0), 0.0);  // full resolution: one sample
  EXPECT_DOUBLE_EQ(downsample_variance(1), 0.25); // offsets ±½
  EXPECT_DOUBLE_EQ(downsample_variance(2), 1.25); // ±½, ±1½
  EXPECT_DOUBLE_EQ(level_change_variance(1), 1.0);
  EXPECT_DOUBLE_EQ(level_change_variance(2), 4.0);
}

} // namespace focal

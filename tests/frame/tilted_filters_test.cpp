// The per-pixel split and blur schedule of a tilted plane (docs/design.md §4.6).
#include <cmath>

#include <gtest/gtest.h>

#include <focal/frame/circle_of_confusion.h>
#include <focal/frame/tilted_filters.h>

namespace focal {

namespace {
View test_view() {
  Camera c;
  c.eye = {0.0, 0.0, 400.0};
  c.fov_y = 30.0;
  return View::make(c, 96, 64);
}
// slices 0.5 apart from depth 300 to 500, the focus at 400
SlicePlan test_plan() {
  SlicePlan plan;
  plan.focus_depth = 400.0;
  plan.delta = 0.5;
  for (int k = 0; k <= 400; ++k) plan.depths.push_back(300.0 + 0.5 * k);
  plan.first_back = 200;
  return plan;
}
FocalPlane tilted_plane(double tan_x, double tan_y) { return {400.0, tan_x, tan_y}; }
} // namespace

TEST(TiltedFilters, EverySampleGoesToExactlyOneSet) {
  const View view = test_view();
  const SlicePlan plan = test_plan();
  const TiltedFilters f = tilted_filters(plan, view, tilted_plane(0.3, -0.2), 6.0, DofMode::paper, 2, 0.25);
  for (int k = 0; k < plan.slice_count(); k += 7)
    for (int y = 0; y < view.height; y += 5)
      for (int x = 0; x < view.width; x += 5) {
        const double l = f.field.at(x, y), inv = 1.0 / plan.depths[k];
        EXPECT_NE(f.back.takes(f.back.reach(l, inv)), f.front.takes(f.front.reach(l, inv)))
            << k << " " << x << " " << y;
      }
}

TEST(TiltedFilters, CocIsTheThinLensCocOfThePixelsFocus) {
  // ρ = a·s·|1/z − 1/z_f(p)| equals R·|z − z_f(p)|·s/z with a = R·z_f(p)... for the pixel's own z_f(p)
  const View view = test_view();
  const FocalPlane plane = tilted_plane(0.5, 0.1);
  const double aperture = 6.0;
  const TiltedFilters f = tilted_filters(test_plan(), view, plane, aperture, DofMode::paper, 2, 0.25);
  for (const auto& [x, y] : {std::pair{0, 0}, {95, 63}, {40, 12}}) {
    const double zf = plane.depth_along(view.pixel_dir(x, y));
    for (const double z : {310.0, 395.0, 480.0}) {
      const double want = aperture * std::abs(z - zf) / zf * view.pixels_per_unit / z;
      const TiltedSet& set = z > zf ? f.back : f.front;
      EXPECT_NEAR(f.coc(set, f.field.at(x, y), 1.0 / z), want, 1e-9 * want + 1e-12);
    }
  }
}

TEST(TiltedFilters, AlmostUntiltedMatchesThePapersRadii) {
  const View view = test_view();
  const SlicePlan plan = test_plan();
  const double rate = 0.02, aperture = rate * plan.focus_depth;
  const TiltedFilters f = tilted_filters(plan, view, tilted_plane(1e-12, 0.0), aperture, DofMode::paper, 2, 0.25);
  const int cx = view.width / 2, cy = view.height / 2;
  for (const TiltedSlice& s : f.back.slices) {
    const double want = coc_pixels(plan.depths[s.k], plan.focus_depth, rate, view.pixels_per_unit);
    EXPECT_NEAR(f.radius(f.back, s, f.field.at(cx, cy)), want, 1e-6 * (1.0 + want)) << s.k;
  }
  // every slice in one set, but the one at the focus, which the barely tilted plane crosses
  const std::size_t listed = f.back.slices.size() + f.front.slices.size();
  EXPECT_GE(listed, plan.depths.size());
  EXPECT_LE(listed, plan.depths.size() + 1);
}

// calibrated: what content composited at slice u of a set receives from the set's later blurs
// adds up to its own CoC's variance ρ_u(p)²/4, within the merge tolerance, at every pixel
TEST(TiltedFilters, CalibratedBlursAddUpToEachPixelsCoc) {
  const View view = test_view();
  const SlicePlan plan = test_plan();
  const TiltedFilters f = tilted_filters(plan, view, tilted_plane(0.6, -0.3), 8.0, DofMode::calibrated, 2);
  for (const TiltedSet* set : {&f.back, &f.front})
    for (const auto& [x, y] : {std::pair{0, 0}, {95, 0}, {0, 63}, {95, 63}, {48, 32}}) {
      const double l = f.field.at(x, y);
      for (std::size_t u = 0; u < set->slices.size(); u += 23) {
        const TiltedSlice& content = set->slices[u];
        if (!set->takes(set->reach(l, content.inv_depth))) continue;
        double received = 0.0;
        for (std::size_t w = u + 1; w < set->slices.size(); ++w)
          received += grid_filter_variance(f.radius(*set, set->slices[w], l), 2);
        const double rho = f.coc(*set, l, content.inv_depth);
        EXPECT_NEAR(received, rho * rho / 4.0,
                    0.5 * std::max(k_calibrated_merge_variance, k_calibrated_merge_fraction * rho * rho / 4.0) + 0.05 +
                        1e-6)
            << (set == &f.back ? "back" : "front") << " pixel " << x << "," << y << " slice " << content.k;
      }
    }
}

TEST(GridRadiusTable, InvertsTheGridVariance) {
  for (const int n : {2, 3, 4, 7})
    for (const double r : {0.0, 0.1, 0.5, 0.99, 1.0, 1.7, 3.2, 8.5, 40.0, 300.0}) {
      const GridRadiusTable table(n, 724.0);
      const double v = grid_filter_variance(r, n);
      EXPECT_NEAR(grid_filter_variance(table(v), n), v, 1e-9 * (1.0 + v)) << n << " " << r;
    }
}

} // namespace focal

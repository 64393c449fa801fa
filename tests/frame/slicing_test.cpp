// Slices anchored on the focal plane and their footprints (docs/design.md §3; §4, traversal step 5).
#include <cmath>

#include <gtest/gtest.h>

#include <focal/core/error.h>
#include <focal/frame/slicing.h>

namespace focal {

namespace {
VolumeGeometry cube(int n) {
  VolumeGeometry g;
  g.dims = glm::ivec3(n);
  return g;
}
View axis_view(double distance, int size) {
  return View::make(Camera{{5, 5, distance}, {5, 5, 5}, {0, 1, 0}, 30.0}, size, size);
}
} // namespace

TEST(SlicePlan, SlicesAreAnchoredOnTheFocalPlane) {
  const View view = axis_view(50.0, 64); // box depths 40..50
  const SlicePlan plan = plan_slices(view, cube(11), 43.3, 0.5, 10000);
  ASSERT_GT(plan.slice_count(), 0);
  for (double z : plan.depths) {
    const double k = (z - 43.3) / 0.5;
    EXPECT_NEAR(k, std::round(k), 1e-9);
    EXPECT_GE(z, 40.0 - 1e-9);
    EXPECT_LE(z, 50.0 + 1e-9);
  }
  EXPECT_EQ(plan.slice_count(), 20); // 40.3 .. 49.8
  // the front set is exactly the slices in front of the focal plane
  for (int k = 0; k < plan.slice_count(); ++k) EXPECT_EQ(k < plan.first_back, plan.depths[k] < 43.3);
  EXPECT_DOUBLE_EQ(plan.depths[plan.first_back], 43.3);
}

TEST(SlicePlan, FocusOutsideTheVolumeStillAnchorsTheSlices) {
  const SlicePlan plan = plan_slices(axis_view(50.0, 64), cube(11), 20.0, 0.5, 10000);
  EXPECT_EQ(plan.first_back, 0); // every slice is behind the focal plane
  EXPECT_NEAR(std::fmod(plan.depths[0] - 20.0, 0.5), 0.0, 1e-9);
}

TEST(SlicePlan, TooManySlicesIsAResourceLimit) {
  EXPECT_THROW(plan_slices(axis_view(50.0, 64), cube(11), 45.0, 1e-4, 10000), ResourceLimitError);
}

TEST(SlicePlan, CameraInsideTheVolumeDropsSlicesBehindIt) {
  const View view = axis_view(8.0, 64); // eye inside the box (z 0..10)
  const SlicePlan plan = plan_slices(view, cube(11), 4.0, 0.5, 10000);
  ASSERT_GT(plan.slice_count(), 0);
  EXPECT_GT(plan.depths.front(), 0.0);
  EXPECT_LE(plan.depths.back(), 8.0 + 1e-9);
}

TEST(SliceFootprint, AxisAlignedSliceIsTheProjectedSquare) {
  const View view = axis_view(50.0, 64);
  const SliceFootprint fp = slice_footprint(view, cube(11), 45.0); // world z = 5
  ASSERT_EQ(fp.vertices.size(), 4u);
  // the square [0,10]² at depth 45 spans 10 · s / 45 pixels about the centre
  const double half = 5.0 * view.pixels_per_unit / 45.0;
  EXPECT_TRUE(fp.contains(32.0, 32.0, 0.0));
  EXPECT_TRUE(fp.contains(32.0 + half - 0.01, 32.0, 0.0));
  EXPECT_FALSE(fp.contains(32.0 + half + 0.01, 32.0, 0.0));
  // dilation pushes every edge out by that many pixels
  EXPECT_TRUE(fp.contains(32.0 + half + 2.9, 32.0, 3.0));
  EXPECT_FALSE(fp.contains(32.0 + half + 3.1, 32.0, 3.0));
  int x0, x1;
  ASSERT_TRUE(fp.row_span(32.5, 0.0, 64, x0, x1));
  for (int x = 0; x < 64; ++x) EXPECT_EQ(x >= x0 && x < x1, fp.contains(x + 0.5, 32.5, 0.0)) << x;
  const PixelRect b = fp.bounds(3.0, 64, 64);
  const int bx0 = b.x0, by0 = b.y0, bx1 = b.x1, by1 = b.y1;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      if (fp.contains(x + 0.5, y + 0.5, 3.0)) {
        ASSERT_TRUE(x >= bx0 && x < bx1 && y >= by0 && y < by1);
      }
    }
  }
}

TEST(SliceFootprint, ObliqueSliceIsAHexagonInsideTheImage) {
  const View view = View::make(Camera{{30, 25, 40}, {5, 5, 5}, {0, 1, 0}, 40.0}, 64, 64);
  const double centre_depth = view.depth({5, 5, 5});
  const SliceFootprint fp = slice_footprint(view, cube(11), centre_depth);
  EXPECT_EQ(fp.vertices.size(), 6u); // a plane through the centre perpendicular to a diagonal
  EXPECT_TRUE(fp.contains(32.0, 32.0, 0.0));
}

TEST(SliceFootprint, PlaneMissingTheBoxIsEmpty) {
  const SliceFootprint fp = slice_footprint(axis_view(50.0, 64), cube(11), 60.0);
  EXPECT_TRUE(fp.empty());
  int x0, x1;
  EXPECT_FALSE(fp.row_span(32.5, 0.0, 64, x0, x1));
}

} // namespace focal

// ContentRows (backends/gl/content_rows.h): a conservative row-by-row bound of where a DOF
// buffer may be non-zero. It must never miss content (a blur-only tile left out there would
// drop blurred light), and should follow a footprint's outline closer than its bounding box.
#include <gtest/gtest.h>

#include <focal/backends/gl/content_rows.h>

namespace focal::gl {
namespace {

TEST(ContentRows, StartsEmptyAndHoldsWhatIsAdded) {
  ContentRows c(64);
  EXPECT_FALSE(c.meets({0, 0, 64, 64}));
  c.add({10, 20, 14, 22});
  EXPECT_TRUE(c.meets({13, 21, 30, 40}));
  EXPECT_FALSE(c.meets({14, 20, 30, 22})) << "right of the span";
  EXPECT_FALSE(c.meets({0, 22, 64, 64})) << "below the rows";
}

TEST(ContentRows, GrowsByTheBlurReachAlongBothAxes) {
  ContentRows c(64);
  c.add({30, 30, 31, 31}); // one pixel
  c.grow(3);
  for (int d = -3; d <= 3; ++d) {
    EXPECT_TRUE(c.meets({30 + d, 30, 31 + d, 31})) << "x offset " << d;
    EXPECT_TRUE(c.meets({30, 30 + d, 31, 31 + d})) << "y offset " << d;
  }
  EXPECT_FALSE(c.meets({34, 30, 35, 31}));
  EXPECT_FALSE(c.meets({30, 34, 31, 35}));
  EXPECT_FALSE(c.meets({30, 26, 31, 27}));
}

TEST(ContentRows, FollowsADiagonalTighterThanItsBoundingBox) {
  // a diagonal band of rows: its bounding box covers the far corners, the rows do not
  ContentRows c(64);
  for (int y = 0; y < 64; ++y) c.add({y, y, y + 4, y + 1});
  EXPECT_FALSE(c.meets({48, 0, 64, 16})) << "top-right corner";
  EXPECT_FALSE(c.meets({0, 48, 16, 64})) << "bottom-left corner";
  EXPECT_TRUE(c.meets({16, 16, 32, 32}));
}

TEST(ContentRows, UpsampledReachTheFinePixelsTheUpsampleWrites) {
  // coarse pixel (x, y) reaches fine pixels 2x − 1 … 2x + 2 of rows 2y − 1 … 2y + 2
  ContentRows c(8);
  c.add({3, 2, 4, 3});
  c.upsample(15);
  EXPECT_TRUE(c.meets({5, 3, 6, 4}));
  EXPECT_TRUE(c.meets({8, 6, 9, 7}));
  EXPECT_FALSE(c.meets({4, 3, 5, 7})) << "left of x = 2·3 − 1";
  EXPECT_FALSE(c.meets({9, 3, 12, 7})) << "right of x = 2·3 + 2";
  EXPECT_FALSE(c.meets({5, 0, 9, 3})) << "above row 2·2 − 1";
  EXPECT_FALSE(c.meets({5, 7, 9, 15})) << "below row 2·2 + 2";
  ContentRows edge(4);
  edge.add({0, 3, 1, 4}); // the last coarse row of an odd fine height: rows 5 and 6 only
  edge.upsample(7);
  EXPECT_TRUE(edge.meets({0, 6, 1, 7}));
  EXPECT_FALSE(edge.meets({0, 0, 8, 5}));
}

} // namespace
} // namespace focal::gl

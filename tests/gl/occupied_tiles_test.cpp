// The GL backend's empty-space skipping (occupied_tiles.h) leaves out only tiles where no
// sample is visible: every pixel whose sample lies in an occupied cell is in an occupied
// tile, tiles never overlap, and an empty volume gives no tiles. No GL context needed.
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <focal/backends/gl/occupied_tiles.h>
#include <focal/volume/occupancy_grid.h>
#include <focal/volume/transfer_function.h>

#include "support/test_volumes.h"

namespace focal::gl {
namespace {

// a ball of value 1 in a 70^3 volume of zeros: only the cells around it are occupied
struct Ball {
  Volume volume = test::make_volume({70, 70, 70}, {1.0, 1.0, 1.0}, [](int i, int j, int k) {
    const int dx = i - 40, dy = j - 30, dz = k - 35;
    return dx * dx + dy * dy + dz * dz <= 100 ? 1.0f : 0.0f;
  });
  TfLut lut = make_tf_lut(test::step_tf(0.5, 0.1, {1, 1, 1, 1}), 0.0, 1.0, 1.0);
  OccupancyGrid grid{MinMaxGrid(volume), lut};
};

TEST(OccupiedTiles, EveryOccupiedSampleIsInAnOccupiedTile) {
  const Ball ball;
  ASSERT_GT(ball.grid.occupied_fraction(), 0.0);
  ASSERT_LT(ball.grid.occupied_fraction(), 0.2);
  const OccupiedTiles tiles(ball.grid, glm::dvec3(69.0));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> any(-0.6, 0.6);
  for (int trial = 0; trial < 20; ++trial) {
    // an oblique slice through the box: index coordinates affine in the pixel
    const SliceAffine s{{5.0 + 10 * any(rng), 3.0 + 10 * any(rng), 35.0 + 30 * any(rng)},
                        {0.6 + 0.3 * any(rng), 0.2 * any(rng), 0.3 * any(rng)},
                        {0.2 * any(rng), 0.6 + 0.3 * any(rng), 0.3 * any(rng)}};
    const PixelRect bounds{3, 5, 121, 117};
    std::vector<PixelRect> occupied, empty;
    tiles.classify(s, bounds, {}, 0.0, occupied, &empty, [](PixelRect) { return true; });
    std::vector<int> cover(128 * 128, 0);
    for (const auto* list : {&occupied, &empty})
      for (const PixelRect& r : *list)
        for (int y = r.y0; y < r.y1; ++y)
          for (int x = r.x0; x < r.x1; ++x) cover[y * 128 + x] += list == &occupied ? 1 : 100;
    for (int y = bounds.y0; y < bounds.y1; ++y)
      for (int x = bounds.x0; x < bounds.x1; ++x) {
        const glm::dvec3 u = s.origin + (x + 0.5) * s.dx + (y + 0.5) * s.dy;
        const bool inside =
            glm::all(glm::greaterThanEqual(u, glm::dvec3(0.0))) && glm::all(glm::lessThanEqual(u, glm::dvec3(69.0)));
        const int c = cover[y * 128 + x];
        EXPECT_TRUE(c == 1 || c == 100) << "each pixel in exactly one tile: " << x << "," << y;
        if (inside && ball.grid.occupied(glm::vec3(u))) {
          EXPECT_EQ(c, 1) << x << "," << y;
        }
      }
  }
}

TEST(OccupiedTiles, TransparentVolumeAndFootprintEdgesGiveNoTiles) {
  const Ball ball;
  const TfLut none = make_tf_lut(test::step_tf(2.0, 0.1, {1, 1, 1, 1}), 0.0, 1.0, 1.0);
  const OccupiedTiles tiles(OccupancyGrid(MinMaxGrid(ball.volume), none), glm::dvec3(69.0));
  const SliceAffine s{{0.0, 0.0, 35.0}, {0.5, 0.0, 0.0}, {0.0, 0.5, 0.0}};
  std::vector<PixelRect> occupied;
  tiles.classify(s, {0, 0, 128, 128}, {}, 0.0, occupied);
  EXPECT_TRUE(occupied.empty());
  // a footprint edge x <= 20 leaves only the tiles of columns 0..31
  const OccupiedTiles all(ball.grid, glm::dvec3(69.0));
  all.classify(s, {0, 0, 128, 128}, {glm::dvec3(1.0, 0.0, -20.0)}, 0.0, occupied);
  for (const PixelRect& r : occupied) EXPECT_LE(r.x1, 32);
}

} // namespace
} // namespace focal::gl

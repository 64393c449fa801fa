// Empty-space skipping must change no pixel.
#include <gtest/gtest.h>

#include <focal/backends/cpu/slice_compositor.h>
#include <focal/core/rng.h>
#include <focal/frame/demo_scene.h>
#include <focal/volume/occupancy_grid.h>

#include "support/test_volumes.h"

namespace focal {

TEST(MinMaxGrid, CellsBoundEveryVoxelTheirSamplesRead) {
  const Volume v = test::make_volume({19, 17, 9}, glm::dvec3(1.0), [](int i, int j, int k) {
    return hash_to_unit(3, static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j), static_cast<std::uint64_t>(k));
  });
  const MinMaxGrid grid(v);
  EXPECT_EQ(grid.cells(), glm::ivec3(3, 2, 1));
  for (int k = 0; k < 9; ++k)
    for (int j = 0; j < 17; ++j)
      for (int i = 0; i < 19; ++i) {
        // voxel i belongs to cell i/8 and, on a cell boundary, to the cell before too
        for (int cx : {i / 8, (i - 1) / 8})
          for (int cy : {j / 8, (j - 1) / 8}) {
            if (cx < 0 || cy < 0 || cx >= 3 || cy >= 2) continue;
            if (i > cx * 8 + 8 || j > cy * 8 + 8) continue;
            const std::size_t c = static_cast<std::size_t>(cy) * 3 + cx;
            ASSERT_LE(grid.min()[c], v.at(i, j, k));
            ASSERT_GE(grid.max()[c], v.at(i, j, k));
          }
      }
}

TEST(OccupancyGrid, CellIsEmptyOnlyWhereTheTfIsTransparent) {
  const Volume v = test::make_volume({17, 9, 9}, glm::dvec3(1.0), [](int i, int, int) { return i <= 8 ? 0.1f : 0.9f; });
  const TransferFunction tf = test::step_tf(0.5, 0.1, {1, 1, 1, 1});
  const TfLut lut = make_tf_lut(tf, 0.1, 0.9, 1.0);
  const OccupancyGrid occupancy(MinMaxGrid(v), lut);
  EXPECT_FALSE(occupancy.occupied({2.0f, 2.0f, 2.0f})); // cell 0 reads voxels 0..8, all 0.1
  EXPECT_FALSE(occupancy.occupied({7.9f, 2.0f, 2.0f}));
  EXPECT_TRUE(occupancy.occupied({8.0f, 2.0f, 2.0f})); // cell 1 reads voxels 8..16: 0.1 and 0.9
  EXPECT_TRUE(occupancy.occupied({12.0f, 2.0f, 2.0f}));
  EXPECT_TRUE(occupancy.occupied({16.0f, 8.0f, 8.0f})); // the far corner belongs to the last cell
}

// The box of occupied cells holds every position whose cell is occupied and no more than
// whole cells: a blob in the middle of a 40×33×20 volume, cells of 8 voxels.
TEST(OccupancyGrid, OccupiedBoxHoldsEveryOccupiedPosition) {
  const Volume v = test::make_volume({40, 33, 20}, glm::dvec3(1.0), [](int i, int j, int k) {
    return i >= 12 && i <= 20 && j >= 17 && k >= 3 && k <= 5 ? 0.9f : 0.1f;
  });
  const TfLut lut = make_tf_lut(test::step_tf(0.5, 0.1, {1, 1, 1, 1}), 0.1, 0.9, 1.0);
  const OccupancyGrid occupancy(MinMaxGrid(v), lut);
  const glm::dvec3 last(39.0, 32.0, 19.0);
  glm::dvec3 lo, hi;
  ASSERT_TRUE(occupancy.occupied_box(last, lo, hi));
  for (int k = 0; k < 20; ++k)
    for (int j = 0; j < 33; ++j)
      for (int i = 0; i < 40; ++i)
        for (const glm::vec3 u : {glm::vec3(i, j, k), glm::vec3(i + 0.5f, j + 0.5f, k + 0.5f)}) {
          if (u.x > 39.0f || u.y > 32.0f || u.z > 19.0f || !occupancy.occupied(u)) continue;
          ASSERT_TRUE(glm::all(glm::greaterThanEqual(glm::dvec3(u), lo)) &&
                      glm::all(glm::lessThanEqual(glm::dvec3(u), hi)))
              << u.x << "," << u.y << "," << u.z;
        }
  // cells 1–2 in x (the blob's voxels 12–20 and the neighbours cell 1 reads), 2 up to the last
  // in y (the last cell holds everything above), 0 in z
  EXPECT_EQ(lo, glm::dvec3(8.0, 16.0, 0.0));
  EXPECT_EQ(hi, glm::dvec3(24.0, 32.0, 8.0));
  // a TF that shows nothing: no box
  const TfLut none = make_tf_lut(test::step_tf(2.0, 0.1, {1, 1, 1, 1}), 0.1, 0.9, 1.0);
  EXPECT_FALSE(OccupancyGrid(MinMaxGrid(v), none).occupied_box(last, lo, hi));
  // no grid: the whole volume
  ASSERT_TRUE(OccupancyGrid().occupied_box(last, lo, hi));
  EXPECT_EQ(lo, glm::dvec3(0.0));
  EXPECT_EQ(hi, last);
}

TEST(OccupancyGrid, SkippingChangesNoPixel) {
  const Volume v = make_demo_volume(64);
  Scene scene = make_demo_scene();
  scene.render.width = scene.render.height = 64;
  scene.dof.focus = v.geometry.world_center();
  scene.dof.grid = 2;
  const MinMaxGrid minmax(v);
  for (bool dof : {false, true}) {
    scene.dof.enabled = dof;
    const FrameSetup frame = prepare_frame(scene, v);
    const OccupancyGrid occupancy(minmax, frame.lut);
    EXPECT_LT(occupancy.occupied_fraction(), 0.9) << "the demo has empty space to skip";
    const SampleShader plain(frame, v, nullptr, nullptr);
    const SampleShader skipping(frame, v, nullptr, &occupancy);
    const Image a =
        dof ? cpu::composite_dof(frame, plain, v.geometry) : cpu::composite_no_dof(frame, plain, v.geometry);
    const Image b =
        dof ? cpu::composite_dof(frame, skipping, v.geometry) : cpu::composite_no_dof(frame, skipping, v.geometry);
    for (std::size_t i = 0; i < a.pixels.size(); ++i) ASSERT_EQ(a.pixels[i], b.pixels[i]) << "pixel " << i;
  }
}

} // namespace focal

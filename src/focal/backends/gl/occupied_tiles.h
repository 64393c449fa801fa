#pragma once
// Empty-space skipping for the GL passes: which screen tiles of a slice can hold a visible
// sample, as rectangles to rasterise. A fragment's branch does not save its fetches on a
// SIMD machine (llvmpipe, like a GPU's lanes, runs both sides of a divergent branch), so
// empty space is saved by not rasterising it: a tile whose samples all fall in empty
// macro cells (OccupancyGrid) or outside the box is left out, changing no pixel.
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec3.hpp>

#include <focal/frame/pixel_rect.h>
#include <focal/volume/occupancy_grid.h>

namespace focal::gl {

/// The sample of pixel centre p on one slice is at index coordinates o + p.x·dx + p.y·dy.
/// Pre-integrated segments (front_scale > 0) also read the previous slice's sample on the same
/// ray, at front + front_scale·(p.x·dx + p.y·dy).
struct SliceAffine {
  glm::dvec3 origin{0.0}, dx{0.0}, dy{0.0};
  glm::dvec3 front{0.0};
  double front_scale = 0.0;
};

class OccupiedTiles {
public:
  static constexpr int k_tile = 16; ///< pixels per tile edge (llvmpipe rasterises 16×16 blocks)

  OccupiedTiles() = default;
  /// A 3D prefix sum of the occupancy flags, so any box of cells is tested in 8 reads.
  /// `volume_hi` is the box of voxel centres (dims − 1) beyond which samples are zero.
  OccupiedTiles(const OccupancyGrid& grid, glm::dvec3 volume_hi);

  /// The tiles of `bounds` (aligned to a k_tile grid, clipped to `bounds`) that meet the
  /// polygon {p : n·p + c ≤ offset for every edge (n.x, n.y, c)}, merged into runs along
  /// each tile row: those that may hold a visible sample of the slice are appended to
  /// `occupied`; the others, when `empty` is given and `empty_wanted` holds for them, to `empty`.
  /// Tiles in neither list need no drawing: no sample there is visible. A tile for which
  /// `hidden` (when given) is true is taken as holding no visible sample (occlusion culling).
  void classify(const SliceAffine& slice, PixelRect bounds, const std::vector<glm::dvec3>& edges, double offset,
                std::vector<PixelRect>& occupied, std::vector<PixelRect>* empty = nullptr,
                const std::function<bool(PixelRect)>& empty_wanted = {},
                const std::function<bool(PixelRect)>& hidden = {}) const;

private:
  bool any_occupied(glm::dvec3 lo, glm::dvec3 hi) const;
  std::int64_t sum(int x, int y, int z) const {
    return m_prefix[(static_cast<std::size_t>(z) * (m_cells.y + 1) + y) * (m_cells.x + 1) + x];
  }

  glm::ivec3 m_cells{0};
  glm::dvec3 m_hi{0.0};
  std::vector<std::int64_t> m_prefix; ///< (cells + 1)³ sums of the flags of cells below
};

} // namespace focal::gl

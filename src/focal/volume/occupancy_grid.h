#pragma once
// Empty-space skipping: a min/max grid over macro cells of the
// volume, and per frame the cells whose value range the TF makes visible. A sample in an
// empty cell is transparent for certain, so skipping it changes no pixel.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include <focal/volume/transfer_function.h>
#include <focal/volume/volume.h>

namespace focal {

/// Min/max of the voxels each macro cell's trilinear samples can read: cell c covers
/// voxels [c·k_cell, c·k_cell + k_cell] on each axis (one voxel of overlap).
class MinMaxGrid {
public:
  static constexpr int k_cell_shift = 3;
  static constexpr int k_cell = 1 << k_cell_shift;
  MinMaxGrid() = default;
  explicit MinMaxGrid(const Volume& volume);
  bool computed_from(const Volume& volume) const;
  glm::ivec3 cells() const { return m_cells; }
  const std::vector<float>& min() const { return m_min; }
  const std::vector<float>& max() const { return m_max; }

private:
  glm::ivec3 m_cells{0};
  std::vector<float> m_min, m_max;
  VolumeKey m_key; ///< the volume this was computed from
};

/// Which cells hold anything visible under a TF; rebuilt per frame in microseconds.
class OccupancyGrid {
public:
  OccupancyGrid() = default;
  OccupancyGrid(const MinMaxGrid& minmax, const TfLut& lut);
  /// False only when every sample the cell can produce has zero TF opacity.
  bool occupied(glm::vec3 u) const {
    // u is inside the box; the last voxel plane belongs to the last cell
    const int x = std::min(static_cast<int>(u.x) / MinMaxGrid::k_cell, m_cells.x - 1);
    const int y = std::min(static_cast<int>(u.y) / MinMaxGrid::k_cell, m_cells.y - 1);
    const int z = std::min(static_cast<int>(u.z) / MinMaxGrid::k_cell, m_cells.z - 1);
    return m_flags[(static_cast<std::size_t>(z) * m_cells.y + y) * m_cells.x + x] != 0;
  }
  bool empty() const { return m_flags.empty(); }
  double occupied_fraction() const;
  /// The index-space box holding every position whose cell is occupied (`last` the volume's
  /// last voxel centre per axis); false when no cell is. With no grid: the whole volume.
  bool occupied_box(glm::dvec3 last, glm::dvec3& lo, glm::dvec3& hi) const;
  glm::ivec3 cells() const { return m_cells; }
  /// One flag per cell, x fastest; 32-bit so SIMD kernels can gather them.
  const std::int32_t* flags() const { return m_flags.data(); }

private:
  glm::ivec3 m_cells{0};
  std::vector<std::int32_t> m_flags;
};

} // namespace focal

#include <focal/volume/occupancy_grid.h>

#include <algorithm>
#include <cmath>

#include <focal/core/parallel.h>

namespace focal {

MinMaxGrid::MinMaxGrid(const Volume& volume) : m_key(volume.key()) {
  const glm::ivec3 d = volume.geometry.dims;
  // the last voxel index d−1 must fall in a cell: cells = ceil((d − 1) / k) (at least 1)
  m_cells = glm::max((d - 1 + (k_cell - 1)) / k_cell, glm::ivec3(1));
  const std::size_t count = static_cast<std::size_t>(m_cells.x) * m_cells.y * m_cells.z;
  m_min.assign(count, INFINITY);
  m_max.assign(count, -INFINITY);
  parallel_for(m_cells.z, 1, [&](std::int64_t c0, std::int64_t c1) {
    for (std::int64_t cz = c0; cz < c1; ++cz)
      for (int cy = 0; cy < m_cells.y; ++cy)
        for (int cx = 0; cx < m_cells.x; ++cx) {
          float lo = INFINITY, hi = -INFINITY;
          const int z1 = std::min(static_cast<int>(cz) * k_cell + k_cell, d.z - 1);
          const int y1 = std::min(cy * k_cell + k_cell, d.y - 1), x1 = std::min(cx * k_cell + k_cell, d.x - 1);
          for (int z = static_cast<int>(cz) * k_cell; z <= z1; ++z)
            for (int y = cy * k_cell; y <= y1; ++y)
              for (int x = cx * k_cell; x <= x1; ++x) {
                const float v = volume.at(x, y, z);
                if (!std::isfinite(v)) continue; // NaN/Inf samples are transparent
                lo = std::min(lo, v);
                hi = std::max(hi, v);
              }
          const std::size_t i = (static_cast<std::size_t>(cz) * m_cells.y + cy) * m_cells.x + cx;
          m_min[i] = lo;
          m_max[i] = hi;
        }
  });
}

bool MinMaxGrid::computed_from(const Volume& volume) const { return m_key == volume.key(); }

OccupancyGrid::OccupancyGrid(const MinMaxGrid& minmax, const TfLut& lut) : m_cells(minmax.cells()) {
  // per value bin, the next bin at or after it with non-zero opacity at some gradient: a
  // cell is visible iff that lies within its range
  const int bins = lut.value_bins;
  std::vector<int> next_visible(bins + 1, bins);
  for (int v = bins - 1; v >= 0; --v) next_visible[v] = lut.bin_visible(v) ? v : next_visible[v + 1];
  const auto bin = [&](float value) { // the bin holding value, before interpolation
    const float c = static_cast<float>(value - lut.value_min) * lut.value_scale - 0.5f;
    return static_cast<int>(std::clamp(std::floor(c), 0.0f, static_cast<float>(bins - 1)));
  };
  const auto& lo = minmax.min();
  const auto& hi = minmax.max();
  m_flags.resize(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i) {
    if (!(lo[i] <= hi[i])) {
      m_flags[i] = 0;
      continue;
    }
    // interpolation reads the bin and the next one
    const int first = bin(lo[i]), last = std::min(bin(hi[i]) + 1, bins - 1);
    m_flags[i] = next_visible[first] <= last ? 1 : 0;
  }
}

double OccupancyGrid::occupied_fraction() const {
  if (m_flags.empty()) return 1.0;
  std::size_t n = 0;
  for (auto f : m_flags) n += f;
  return static_cast<double>(n) / m_flags.size();
}

bool OccupancyGrid::occupied_box(glm::dvec3 last, glm::dvec3& lo, glm::dvec3& hi) const {
  lo = glm::dvec3(0.0), hi = last;
  if (m_flags.empty()) return true;
  glm::ivec3 first(m_cells), end(0);
  for (int z = 0; z < m_cells.z; ++z)
    for (int y = 0; y < m_cells.y; ++y)
      for (int x = 0; x < m_cells.x; ++x)
        if (m_flags[(static_cast<std::size_t>(z) * m_cells.y + y) * m_cells.x + x] != 0)
          first = glm::min(first, glm::ivec3(x, y, z)), end = glm::max(end, glm::ivec3(x, y, z) + 1);
  if (end.x == 0) return false;
  // cell c holds the positions u with floor(u / k_cell) = c; the last cell everything above
  for (int axis = 0; axis < 3; ++axis) {
    lo[axis] = static_cast<double>(first[axis]) * MinMaxGrid::k_cell;
    if (end[axis] < m_cells[axis]) hi[axis] = std::min(last[axis], static_cast<double>(end[axis]) * MinMaxGrid::k_cell);
  }
  return true;
}

} // namespace focal

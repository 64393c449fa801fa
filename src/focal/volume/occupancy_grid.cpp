#include <focal/volume/occupancy_grid.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include <focal/core/parallel.h>
#include <focal/volume/voxel_reduce.h>

namespace focal {

namespace {

// One layer of cells (cz): per row of cells, the elementwise min/max of the voxel rows it
// covers (a vector loop along x), then each cell's 9 columns of that. Stored values where
// detail::reduce_stored allows, else values in data units (floats).
template <class T, bool Stored>
void minmax_layer(const Volume& volume, const T* data, glm::ivec3 cells, int cz, float* out_min, float* out_max) {
  constexpr int k = MinMaxGrid::k_cell;
  const glm::ivec3 d = volume.geometry.dims;
  const float scale = volume.voxels.scale(), offset = volume.voxels.offset();
  const std::size_t row = static_cast<std::size_t>(d.x), plane = row * d.y;
  using S = std::conditional_t<Stored, T, float>;
  std::vector<S> col_lo(row), col_hi(row);
  const int z0 = cz * k, z1 = std::min(z0 + k, d.z - 1);
  for (int cy = 0; cy < cells.y; ++cy) {
    const int y0 = cy * k, y1 = std::min(y0 + k, d.y - 1);
    if constexpr (Stored) {
      std::fill(col_lo.begin(), col_lo.end(), std::numeric_limits<T>::max());
      std::fill(col_hi.begin(), col_hi.end(), std::numeric_limits<T>::lowest());
    } else {
      std::fill(col_lo.begin(), col_lo.end(), INFINITY);
      std::fill(col_hi.begin(), col_hi.end(), -INFINITY);
    }
    for (int z = z0; z <= z1; ++z)
      for (int y = y0; y <= y1; ++y) {
        const T* in = data + z * plane + y * row;
        if constexpr (Stored)
          detail::fold_stored(in, row, col_lo.data(), col_hi.data());
        else
          detail::fold_values(in, row, scale, offset, col_lo.data(), col_hi.data());
      }
    for (int cx = 0; cx < cells.x; ++cx) {
      const int x0 = cx * k, x1 = std::min(x0 + k, d.x - 1);
      float lo = INFINITY, hi = -INFINITY;
      if (x0 <= x1 && y0 <= y1 && z0 <= z1) {
        const auto lo_s = *std::min_element(col_lo.begin() + x0, col_lo.begin() + x1 + 1);
        const auto hi_s = *std::max_element(col_hi.begin() + x0, col_hi.begin() + x1 + 1);
        if constexpr (Stored)
          detail::map_extremes(lo_s, hi_s, scale, offset, lo, hi);
        else
          lo = lo_s, hi = hi_s;
      }
      detail::fix_zero_sign(lo, hi, [&] {
        for (int z = z0; z <= z1; ++z)
          for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
              if (const float v = detail::mapped(data[z * plane + y * row + x], scale, offset); v == 0.0f) return v;
        return 0.0f;
      });
      const std::size_t i = (static_cast<std::size_t>(cz) * cells.y + cy) * cells.x + cx;
      out_min[i] = lo;
      out_max[i] = hi;
    }
  }
}

} // namespace

MinMaxGrid::MinMaxGrid(const Volume& volume) : m_key(volume.key()) {
  const glm::ivec3 d = volume.geometry.dims;
  // the last voxel index d−1 must fall in a cell: cells = ceil((d − 1) / k) (at least 1)
  m_cells = glm::max((d - 1 + (k_cell - 1)) / k_cell, glm::ivec3(1));
  const std::size_t count = static_cast<std::size_t>(m_cells.x) * m_cells.y * m_cells.z;
  m_min.assign(count, INFINITY);
  m_max.assign(count, -INFINITY);
  volume.voxels.visit([&](const auto* data) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(data)>>;
    const bool stored = detail::reduce_stored<T>(volume.voxels.scale(), volume.voxels.offset());
    parallel_for(m_cells.z, 1, [&](std::int64_t c0, std::int64_t c1) {
      for (std::int64_t cz = c0; cz < c1; ++cz) {
        if constexpr (std::is_floating_point_v<T>)
          minmax_layer<T, false>(volume, data, m_cells, static_cast<int>(cz), m_min.data(), m_max.data());
        else if (stored)
          minmax_layer<T, true>(volume, data, m_cells, static_cast<int>(cz), m_min.data(), m_max.data());
        else
          minmax_layer<T, false>(volume, data, m_cells, static_cast<int>(cz), m_min.data(), m_max.data());
      }
    });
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

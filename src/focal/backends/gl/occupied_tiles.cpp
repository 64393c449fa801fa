#include <focal/backends/gl/occupied_tiles.h>

#include <algorithm>
#include <cmath>

namespace focal::gl {

namespace {
// Float evaluation of the affine map in the shader is off by ~1e-4 voxels at most; a tile
// is widened by this much so a sample the shader places in an occupied cell is never lost.
constexpr double k_margin = 0.05;
} // namespace

OccupiedTiles::OccupiedTiles(const OccupancyGrid& grid, glm::dvec3 volume_hi) : m_cells(grid.cells()), m_hi(volume_hi) {
  if (grid.empty()) {
    m_cells = glm::ivec3(0);
    return;
  }
  const int nx = m_cells.x + 1, ny = m_cells.y + 1, nz = m_cells.z + 1;
  m_prefix.assign(static_cast<std::size_t>(nx) * ny * nz, 0);
  const auto at = [&](int x, int y, int z) -> std::int64_t& {
    return m_prefix[(static_cast<std::size_t>(z) * ny + y) * nx + x];
  };
  const std::int32_t* flags = grid.flags();
  for (int z = 1; z < nz; ++z)
    for (int y = 1; y < ny; ++y)
      for (int x = 1; x < nx; ++x) {
        const std::size_t cell = (static_cast<std::size_t>(z - 1) * m_cells.y + (y - 1)) * m_cells.x + (x - 1);
        at(x, y, z) = (flags[cell] != 0 ? 1 : 0) + at(x - 1, y, z) + at(x, y - 1, z) + at(x, y, z - 1) -
                      at(x - 1, y - 1, z) - at(x - 1, y, z - 1) - at(x, y - 1, z - 1) + at(x - 1, y - 1, z - 1);
      }
}

bool OccupiedTiles::any_occupied(glm::dvec3 lo, glm::dvec3 hi) const {
  // samples outside the box of voxel centres are zero
  lo = glm::max(lo, glm::dvec3(0.0));
  hi = glm::min(hi, m_hi);
  if (lo.x > hi.x || lo.y > hi.y || lo.z > hi.z) return false;
  if (m_prefix.empty()) return true; // no grid: everything may be visible
  // OccupancyGrid::occupied: cell floor(u / k_cell), the last voxel plane in the last cell
  const auto cell = [&](double u, int n) { return std::min(static_cast<int>(u) / MinMaxGrid::k_cell, n - 1); };
  const int x0 = cell(lo.x, m_cells.x), x1 = cell(hi.x, m_cells.x) + 1;
  const int y0 = cell(lo.y, m_cells.y), y1 = cell(hi.y, m_cells.y) + 1;
  const int z0 = cell(lo.z, m_cells.z), z1 = cell(hi.z, m_cells.z) + 1;
  const std::int64_t n = sum(x1, y1, z1) - sum(x0, y1, z1) - sum(x1, y0, z1) - sum(x1, y1, z0) + sum(x0, y0, z1) +
                         sum(x0, y1, z0) + sum(x1, y0, z0) - sum(x0, y0, z0);
  return n > 0;
}

void OccupiedTiles::classify(const SliceAffine& s, PixelRect bounds, const std::vector<glm::dvec3>& edges,
                             double offset, std::vector<PixelRect>& occupied, std::vector<PixelRect>* empty,
                             const std::function<bool(PixelRect)>& empty_wanted,
                             const std::function<bool(PixelRect)>& hidden) const {
  if (bounds.empty()) return;
  const int tx0 = bounds.x0 / k_tile, tx1 = (bounds.x1 + k_tile - 1) / k_tile;
  const int ty0 = bounds.y0 / k_tile, ty1 = (bounds.y1 + k_tile - 1) / k_tile;
  enum Class { none, occupied_tile, empty_tile };
  for (int ty = ty0; ty < ty1; ++ty) {
    const int y0 = std::max(ty * k_tile, bounds.y0), y1 = std::min(ty * k_tile + k_tile, bounds.y1);
    Class open = none;
    int run = 0; // first x of the open run
    for (int tx = tx0; tx <= tx1; ++tx) {
      Class c = none;
      const int x0 = std::clamp(tx * k_tile, bounds.x0, bounds.x1), x1 = std::min(tx * k_tile + k_tile, bounds.x1);
      if (tx < tx1) {
        // the pixel centres of the tile span the rectangle (and, on the slice, the
        // parallelogram) of its corner centres
        const double cx0 = x0 + 0.5, cx1 = x1 - 0.5, cy0 = y0 + 0.5, cy1 = y1 - 0.5;
        bool inside = true;
        for (const glm::dvec3& e : edges) {
          const double m = std::min(e.x * cx0, e.x * cx1) + std::min(e.y * cy0, e.y * cy1) + e.z;
          inside = inside && m <= offset;
        }
        if (inside) {
          glm::dvec3 lo(1e300), hi(-1e300);
          for (const double py : {cy0, cy1})
            for (const double px : {cx0, cx1}) {
              const glm::dvec3 u = s.origin + px * s.dx + py * s.dy;
              lo = glm::min(lo, u);
              hi = glm::max(hi, u);
              if (s.front_scale > 0.0) {
                const glm::dvec3 f = s.front + s.front_scale * (px * s.dx + py * s.dy);
                lo = glm::min(lo, f), hi = glm::max(hi, f);
              }
            }
          if (any_occupied(lo - k_margin, hi + k_margin) && !(hidden && hidden({x0, y0, x1, y1})))
            c = occupied_tile;
          else if (empty != nullptr && empty_wanted && empty_wanted({x0, y0, x1, y1}))
            c = empty_tile;
        }
      }
      if (c == open) continue;
      if (open != none) (open == occupied_tile ? occupied : *empty).push_back({run, y0, x0, y1});
      open = c;
      run = x0;
    }
  }
}

} // namespace focal::gl

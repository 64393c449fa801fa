#include <focal/backends/gl/culled_tiles.h>

namespace focal::gl {

bool tile_culled(const BackSetCulling& culling, PixelRect tile) {
  if (tile.empty()) return false;
  const int cx0 = tile.x0 / k_cull_cell, cx1 = (tile.x1 - 1) / k_cull_cell;
  const int cy0 = tile.y0 / k_cull_cell, cy1 = (tile.y1 - 1) / k_cull_cell;
  if (cx0 < 0 || cy0 < 0 || cx1 >= culling.cells_x() || cy1 >= culling.cells_y()) return false;
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx)
      if (!culling.cell_culled(cx, cy)) return false;
  return true;
}

} // namespace focal::gl

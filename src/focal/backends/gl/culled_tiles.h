#pragma once
// Back-set occlusion culling on the GL backend (kernels/back_set_culling.h). The CPU skips a
// culled sample in its shading kernel; a GL fragment's branch saves nothing on a SIMD machine
// (occupied_tiles.h), so the GL backend culls whole screen tiles instead: a tile whose pre-pass
// cells are all culled is drawn as if it held no visible sample (blur only, or not at all).
// It thus culls a subset of what the CPU culls, under the same bound.
#include <focal/frame/pixel_rect.h>
#include <focal/kernels/back_set_culling.h>

namespace focal::gl {

/// Whether every pre-pass cell that pixels `tile` touch is culled by `culling`'s current
/// group (BackSetCulling::prepare returned true).
bool tile_culled(const BackSetCulling& culling, PixelRect tile);

} // namespace focal::gl

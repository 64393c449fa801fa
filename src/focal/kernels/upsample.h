#pragma once
// A DOF set's buffer from one resolution level to the next finer one (docs/design.md §4,
// "Levels"): bilinear at the pixel centres, ¾ of a pixel's coarse pixel and ¼ of the
// neighbour towards it per axis, clamped to the image edge.
#include <focal/core/image.h>
#include <focal/frame/pixel_rect.h>

namespace focal::cpu {

/// Writes into `fine` (⌈·/2⌉ of whose size is `coarse`'s) the upsampled `coarse` over the
/// pixels that `coarse`'s content rectangle reaches; `fine` must be zero elsewhere, as
/// `coarse` is outside `content`. Returns the fine pixels written. `workers`: parallel_for_each's.
PixelRect upsample_2x(const Image& coarse, PixelRect content, Image& fine, int workers = 0);

} // namespace focal::cpu

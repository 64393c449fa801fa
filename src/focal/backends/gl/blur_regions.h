#pragma once
// Where the x pass of a separable DOF blur must run (gl_renderer.cpp draw_set). The y pass of
// a pixel reads the x-filtered buffer on its own column, `reach` rows up and down, so the x
// pass covers the y pass's rectangles grown vertically by that reach. Overlapping grown
// rectangles would shade pixels twice, so their union is cut into disjoint rectangles.
#include <vector>

#include <focal/frame/pixel_rect.h>

namespace focal::gl {

/// Disjoint rectangles covering the union of `rects` (any overlap allowed) grown by `reach`
/// rows up and down and clipped to rows [0, height), as horizontal bands of merged x spans.
std::vector<PixelRect> grown_rows_union(const std::vector<PixelRect>& rects, int reach, int height);

} // namespace focal::gl

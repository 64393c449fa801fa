#pragma once
// Lateral chromatic aberration as an image operation (docs/design.md §4.7): one colour
// channel scaled about the optical centre.
#include <glm/vec2.hpp>

#include <focal/core/image.h>

namespace focal {

/// dst's channel `channel` (0 red, 1 green, 2 blue, 3 alpha) becomes src's scaled by `scale`
/// about `centre` (continuous pixel coordinates): dst(p) = src(centre + (p − centre)/scale),
/// bilinear between pixel centres, clamped to the edge. dst must have src's size.
void scale_channel(const Image& src, Image& dst, int channel, double scale, glm::dvec2 centre);

} // namespace focal

#pragma once
// The gather of directional occlusion shading (docs/design.md §2.1): the mean of a
// low-resolution screen-space buffer over a disk around each texel, sampled bilinearly at a
// G×G grid of taps clipped to the disk. The taps' offsets are the same for every texel, so
// their bilinear weights fold into one small stencil per slice (a few texels across: the
// disk's radius is Δ·tan θ, under a texel on most scenes), applied as plain loops over rows
// that the compiler vectorises.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

namespace focal {

/// The weights of the disk mean of radius `radius` texels at `taps` (offsets in the unit
/// disk), bilinear taps folded together: offsets (dx, dy) with their weights, summing to 1.
struct GatherStencil {
  struct Entry {
    int dx, dy;
    float weight;
  };
  std::vector<Entry> entries;
  int reach = 0; ///< max |dx|, |dy|
};

GatherStencil gather_stencil(float radius, const std::vector<glm::vec2>& taps);

/// dst = the stencil over src, for rows [y0, y1) of a width × height buffer, edges clamped.
void gather_rows(const GatherStencil& stencil, const float* src, float* dst, int width, int height, int y0, int y1);

/// One cone ray's move from a slice to the next (the rays gather, docs/design.md §2.1): a
/// bilinear read at a constant offset, (dx, dy) the texel below and left of it and the four
/// weights of that texel and its neighbours to the right, below and below right.
struct RayShift {
  int dx = 0, dy = 0;
  float w00 = 1.0f, w10 = 0.0f, w01 = 0.0f, w11 = 0.0f;
};

/// The shift by (ox, oy) texels.
RayShift ray_shift(float ox, float oy);

/// One slice of the rays gather for rows [y0, y1) of width × height buffers, edges clamped:
/// for each ray i, dst[i] = (src[i] · factor) read at its shift, and o = the mean over the
/// rays of dst[i]. dst and src are distinct buffers.
void advance_ray_rows(const std::vector<RayShift>& shifts, const float* const* src, float* const* dst,
                      const float* factor, float* o, int width, int height, int y0, int y1);

/// An occlusion plane stored as 8 bits (255 = 1), read bilinearly at continuous texel
/// coordinates (texel centres at integers), edges clamped.
inline float bilinear_u8(const std::uint8_t* plane, int width, int height, float x, float y) {
  x = std::clamp(x, 0.0f, static_cast<float>(width - 1));
  y = std::clamp(y, 0.0f, static_cast<float>(height - 1));
  const int x0 = std::min(static_cast<int>(x), width - 1), y0 = std::min(static_cast<int>(y), height - 1);
  const int x1 = std::min(x0 + 1, width - 1), y1 = std::min(y0 + 1, height - 1);
  const float ax = x - static_cast<float>(x0), ay = y - static_cast<float>(y0);
  const std::uint8_t* r0 = plane + static_cast<std::ptrdiff_t>(y0) * width;
  const std::uint8_t* r1 = plane + static_cast<std::ptrdiff_t>(y1) * width;
  const float top = static_cast<float>(r0[x0]) + ax * (static_cast<float>(r0[x1]) - static_cast<float>(r0[x0]));
  const float bottom = static_cast<float>(r1[x0]) + ax * (static_cast<float>(r1[x1]) - static_cast<float>(r1[x0]));
  return (top + ay * (bottom - top)) * (1.0f / 255.0f);
}

} // namespace focal

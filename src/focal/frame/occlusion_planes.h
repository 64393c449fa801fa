#pragma once
// The resolution of the stored occlusion planes of directional occlusion (docs/design.md §2.1),
// one rule for every slice renderer: one 8-bit texel per f × f pixels, with the smallest f
// (from `min_factor` on) at which `slice_count` planes (and any working buffers) fit in
// k_occlusion_max_bytes.
#include <cstddef>

namespace focal {

/// The stored planes take at most this many bytes: the resolution drops (factor f) until they
/// fit, so the memory is bounded whatever the slice count and image size.
inline constexpr std::size_t k_occlusion_max_bytes = std::size_t{48} << 20;

struct OcclusionPlanes {
  int factor = 1;         ///< f: pixels per texel along each axis
  int width = 0;          ///< ⌈W / f⌉ texels
  int height = 0;         ///< ⌈H / f⌉ texels
  std::size_t texels = 0; ///< width · height
  /// (f − 1)/2: the pixel coordinate (pixel centres at integers) of texel 0's centre; texel i's
  /// centre is at f·i + origin, i.e. at continuous image coordinate f·(i + ½).
  float origin = 0.0f;
};

/// The planes of a W × H image with `slice_count` slices, 1 byte a texel, and
/// `extra_bytes_per_texel` of working buffers at the same resolution within the same budget.
OcclusionPlanes occlusion_planes(int image_width, int image_height, int slice_count, int min_factor = 1,
                                 std::size_t extra_bytes_per_texel = 0);

} // namespace focal

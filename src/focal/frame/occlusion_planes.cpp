#include <focal/frame/occlusion_planes.h>

#include <algorithm>

namespace focal {

OcclusionPlanes occlusion_planes(int image_width, int image_height, int slice_count, int min_factor,
                                 std::size_t extra_bytes_per_texel) {
  const auto texels = [&](int f) {
    return static_cast<std::size_t>((image_width + f - 1) / f) * static_cast<std::size_t>((image_height + f - 1) / f);
  };
  const std::size_t bytes_per_texel = static_cast<std::size_t>(std::max(slice_count, 0)) + extra_bytes_per_texel;
  int f = std::max(min_factor, 1);
  while (f < std::max(image_width, image_height) && texels(f) * bytes_per_texel > k_occlusion_max_bytes) ++f;
  OcclusionPlanes p;
  p.factor = f;
  p.width = (image_width + f - 1) / f;
  p.height = (image_height + f - 1) / f;
  p.texels = texels(f);
  p.origin = 0.5f * static_cast<float>(f - 1);
  return p;
}

} // namespace focal

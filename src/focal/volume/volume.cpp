#include <focal/volume/volume.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include <glm/matrix.hpp>

#include <focal/core/parallel.h>
#include <focal/volume/voxel_reduce.h>

namespace focal {

std::size_t VolumeGeometry::voxel_count() const {
  return static_cast<std::size_t>(dims.x) * static_cast<std::size_t>(dims.y) * static_cast<std::size_t>(dims.z);
}

glm::dvec3 VolumeGeometry::index_to_world(glm::dvec3 ijk) const { return origin + direction * (ijk * spacing); }

glm::dvec3 VolumeGeometry::world_to_index(glm::dvec3 world) const {
  return (glm::inverse(direction) * (world - origin)) / spacing;
}

std::array<glm::dvec3, 8> VolumeGeometry::world_corners() const {
  std::array<glm::dvec3, 8> out;
  const glm::dvec3 hi = glm::dvec3(glm::max(dims - 1, glm::ivec3(0)));
  for (int c = 0; c < 8; ++c)
    out[c] = index_to_world({(c & 1) ? hi.x : 0.0, (c & 2) ? hi.y : 0.0, (c & 4) ? hi.z : 0.0});
  return out;
}

glm::dvec3 VolumeGeometry::world_center() const {
  return index_to_world(glm::dvec3(glm::max(dims - 1, glm::ivec3(0))) * 0.5);
}

double VolumeGeometry::min_spacing() const { return std::min({spacing.x, spacing.y, spacing.z}); }

void Volume::update_range() {
  // in parallel over fixed chunks (the result does not depend on the thread count), then a
  // zero's sign from the first zero in order (detail::fix_zero_sign)
  constexpr std::size_t k_chunk = std::size_t{1} << 22;
  const std::size_t n = voxels.size();
  const std::size_t chunks = (n + k_chunk - 1) / k_chunk;
  std::vector<float> lows(chunks, INFINITY), highs(chunks, -INFINITY);
  const float scale = voxels.scale(), offset = voxels.offset();
  voxels.visit([&](const auto* data) {
    using T = std::remove_cv_t<std::remove_pointer_t<decltype(data)>>;
    const bool stored = detail::reduce_stored<T>(scale, offset);
    parallel_for(static_cast<std::int64_t>(chunks), 1, [&](std::int64_t c0, std::int64_t c1) {
      for (std::int64_t c = c0; c < c1; ++c) {
        const std::size_t begin = static_cast<std::size_t>(c) * k_chunk, count = std::min(k_chunk, n - begin);
        if (stored) {
          T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
          detail::minmax_stored(data + begin, count, lo, hi);
          detail::map_extremes(lo, hi, scale, offset, lows[c], highs[c]);
        } else {
          detail::minmax_values(data + begin, count, scale, offset, lows[c], highs[c]);
        }
      }
    });
  });
  float lo = INFINITY, hi = -INFINITY;
  for (std::size_t c = 0; c < chunks; ++c) lo = std::min(lo, lows[c]), hi = std::max(hi, highs[c]);
  detail::fix_zero_sign(lo, hi, [&] {
    float zero = 0.0f;
    voxels.visit([&](const auto* data) {
      for (std::size_t i = 0; i < n; ++i)
        if (const float v = detail::mapped(data[i], scale, offset); v == 0.0f) {
          zero = v;
          break;
        }
    });
    return zero;
  });
  range = lo <= hi ? ValueRange{lo, hi} : ValueRange{0.0, 0.0};
}

} // namespace focal

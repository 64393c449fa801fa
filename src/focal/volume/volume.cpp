#include <focal/volume/volume.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/matrix.hpp>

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
  float lo = std::numeric_limits<float>::infinity();
  float hi = -lo;
  voxels.visit([&](const auto* data) {
    const float scale = voxels.scale(), offset = voxels.offset();
    for (std::size_t i = 0; i < voxels.size(); ++i) {
      const float v = static_cast<float>(data[i]) * scale + offset;
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  });
  range = lo <= hi ? ValueRange{lo, hi} : ValueRange{0.0, 0.0};
}

} // namespace focal

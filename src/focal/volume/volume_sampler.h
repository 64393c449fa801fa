#pragma once
// Trilinear sampling and central-difference gradients of a float volume (docs/design.md §2), in
// continuous index coordinates (voxel centres at integers).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include <focal/volume/volume.h>

namespace focal {

/// One axis of a trilinear fetch at coordinate c in [0, n−1]: the two voxels and the weight
/// of the second (the last voxel pairs with itself).
inline void trilinear_axis(float c, int n, int& i0, int& i1, float& f) {
  const int i = std::min(static_cast<int>(c), n - 1);
  i0 = i;
  i1 = std::min(i + 1, n - 1);
  f = c - static_cast<float>(i);
}

class VolumeSampler {
public:
  explicit VolumeSampler(const Volume& volume)
      : m_voxels(&volume.voxels), m_dims(volume.geometry.dims),
        m_hi(glm::vec3(glm::max(volume.geometry.dims - 1, glm::ivec3(0)))),
        m_inv_2h(glm::vec3(0.5 / volume.geometry.spacing)), m_sy(static_cast<std::size_t>(volume.geometry.dims.x)),
        m_sz(static_cast<std::size_t>(volume.geometry.dims.x) * volume.geometry.dims.y) {}

  /// Inside the box spanned by the voxel centres (outside: transparent).
  bool inside(glm::vec3 u) const {
    return u.x >= 0.0f && u.y >= 0.0f && u.z >= 0.0f && u.x <= m_hi.x && u.y <= m_hi.y && u.z <= m_hi.z;
  }
  /// The box's upper corner (its lower is 0).
  glm::vec3 upper() const { return m_hi; }
  /// From a point inside the box towards `to`: the largest t in [0, 1] with
  /// from + t·(to − from) inside (1 where `to` is inside).
  float inside_fraction(glm::vec3 from, glm::vec3 to) const {
    float t = 1.0f;
    for (int k = 0; k < 3; ++k) {
      const float d = to[k] - from[k];
      if (to[k] < 0.0f) t = std::min(t, -from[k] / d);
      if (to[k] > m_hi[k]) t = std::min(t, (m_hi[k] - from[k]) / d);
    }
    return std::max(t, 0.0f);
  }

  /// Trilinear value at u, which must be inside(), in data units.
  float value(glm::vec3 u) const {
    int x0, x1, y0, y1, z0, z1;
    float fx, fy, fz;
    trilinear_axis(u.x, m_dims.x, x0, x1, fx);
    trilinear_axis(u.y, m_dims.y, y0, y1, fy);
    trilinear_axis(u.z, m_dims.z, z0, z1, fz);
    const std::size_t r00 = y0 * m_sy + z0 * m_sz, r10 = y1 * m_sy + z0 * m_sz;
    const std::size_t r01 = y0 * m_sy + z1 * m_sz, r11 = y1 * m_sy + z1 * m_sz;
    return m_voxels->visit([&](const auto* p) {
      const auto at = [&](std::size_t i) { return static_cast<float>(p[i]) * m_voxels->scale() + m_voxels->offset(); };
      const float c00 = at(r00 + x0) + fx * (at(r00 + x1) - at(r00 + x0));
      const float c10 = at(r10 + x0) + fx * (at(r10 + x1) - at(r10 + x0));
      const float c01 = at(r01 + x0) + fx * (at(r01 + x1) - at(r01 + x0));
      const float c11 = at(r11 + x0) + fx * (at(r11 + x1) - at(r11 + x0));
      const float c0 = c00 + fy * (c10 - c00);
      const float c1 = c01 + fy * (c11 - c01);
      return c0 + fz * (c1 - c0);
    });
  }

  /// Central differences in index space at u, neighbours clamped to the box, divided by
  /// 2·spacing: data units per world unit along each index axis.
  glm::vec3 gradient(glm::vec3 u) const {
    const auto at = [&](glm::vec3 q) { return value(glm::clamp(q, glm::vec3(0.0f), m_hi)); };
    return glm::vec3(at({u.x + 1, u.y, u.z}) - at({u.x - 1, u.y, u.z}),
                     at({u.x, u.y + 1, u.z}) - at({u.x, u.y - 1, u.z}),
                     at({u.x, u.y, u.z + 1}) - at({u.x, u.y, u.z - 1})) *
           m_inv_2h;
  }

  const VoxelBuffer& voxels() const { return *m_voxels; }
  glm::ivec3 dims() const { return m_dims; }
  glm::vec3 hi() const { return m_hi; }         ///< the last voxel centre on each axis
  glm::vec3 inv_2h() const { return m_inv_2h; } ///< 1 / (2·spacing)

private:
  const VoxelBuffer* m_voxels;
  glm::ivec3 m_dims;
  glm::vec3 m_hi;
  glm::vec3 m_inv_2h;
  std::size_t m_sy, m_sz;
};

} // namespace focal

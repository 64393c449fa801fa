#pragma once
// Precomputed gradients (docs/design.md §2): central differences at the voxel centres,
// packed 10 bits per component, fetched trilinearly.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include <focal/volume/volume.h>

namespace focal {

/// The gradient at voxel (i,j,k): central differences between voxel centres, neighbours
/// clamped to the box, times inv_2h = 1 / (2·spacing): data units per world unit along each
/// index axis. The values VolumeSampler::gradient gives at integer coordinates, and the ones
/// the precomputed field and the viewer's value × |∇v| histogram are built from.
inline glm::vec3 voxel_gradient(const Volume& volume, glm::vec3 inv_2h, int i, int j, int k) {
  const glm::ivec3 d = volume.geometry.dims;
  const int ip = std::min(i + 1, d.x - 1), im = std::max(i - 1, 0);
  const int jp = std::min(j + 1, d.y - 1), jm = std::max(j - 1, 0);
  const int kp = std::min(k + 1, d.z - 1), km = std::max(k - 1, 0);
  const glm::vec3 g(volume.at(ip, j, k) - volume.at(im, j, k), volume.at(i, jp, k) - volume.at(i, jm, k),
                    volume.at(i, j, kp) - volume.at(i, j, km));
  return g * inv_2h;
}

/// Gradients precomputed at voxel centres (same central differences), fetched
/// trilinearly: the paper's alternative to on-the-fly gradients. Stored in 4 bytes per
/// voxel: each component a 10-bit signed multiple of a per-axis step (x in bits 0–9, y in
/// 10–19, z in 20–29). For 8-bit data the step is one stored unit per 2·spacing, so the
/// differences are exact; otherwise step = max |component| / 511 (error ≤ step / 2).
class GradientField {
public:
  static constexpr int k_max_level = 511;

  GradientField() = default;
  explicit GradientField(const Volume& volume);
  bool empty() const { return m_data.empty(); }
  /// Trilinear gradient at u (inside the box).
  glm::vec3 gradient(glm::vec3 u) const;
  /// The volume this field was computed from (cache key).
  bool computed_from(const Volume& volume) const;
  /// Packed components per voxel, x fastest.
  const std::int32_t* data() const { return m_data.data(); }
  /// Gradient units per level, per axis.
  glm::vec3 step() const { return m_step; }
  /// One packed voxel's components in levels.
  static glm::ivec3 unpack(std::int32_t w) {
    const auto field = [w](int shift) {
      return static_cast<std::int32_t>(static_cast<std::uint32_t>(w) << (22 - shift)) >> 22;
    };
    return {field(0), field(10), field(20)};
  }

private:
  std::vector<std::int32_t> m_data;
  glm::vec3 m_step{1.0f};
  glm::ivec3 m_dims{0};
  std::size_t m_sy = 0, m_sz = 0;
  VolumeKey m_key; ///< the volume this was computed from
};

} // namespace focal

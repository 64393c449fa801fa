#include <focal/backends/cpu/volume_sampler.h>

#include <algorithm>

#include <focal/core/parallel.h>

namespace focal::cpu {

GradientField::GradientField(const Volume& volume)
    : m_dims(volume.geometry.dims), m_sy(static_cast<std::size_t>(m_dims.x)),
      m_sz(static_cast<std::size_t>(m_dims.x) * m_dims.y), m_key(volume.voxels.bytes()),
      m_key_size(volume.voxels.size()) {
  // central differences between voxel centres, neighbours clamped to the box: the same
  // values VolumeSampler::gradient gives at integer coordinates, without its 48 fetches
  const glm::vec3 inv_2h(0.5 / volume.geometry.spacing);
  m_data.resize(volume.geometry.voxel_count());
  parallel_for(m_dims.z, 1, [&](std::int64_t k0, std::int64_t k1) {
    for (std::int64_t kk = k0; kk < k1; ++kk) {
      const int k = static_cast<int>(kk);
      const int kp = std::min(k + 1, m_dims.z - 1), km = std::max(k - 1, 0);
      for (int j = 0; j < m_dims.y; ++j) {
        const int jp = std::min(j + 1, m_dims.y - 1), jm = std::max(j - 1, 0);
        for (int i = 0; i < m_dims.x; ++i) {
          const int ip = std::min(i + 1, m_dims.x - 1), im = std::max(i - 1, 0);
          m_data[k * m_sz + j * m_sy + i] =
              glm::vec3(volume.at(ip, j, k) - volume.at(im, j, k), volume.at(i, jp, k) - volume.at(i, jm, k),
                        volume.at(i, j, kp) - volume.at(i, j, km)) *
              inv_2h;
        }
      }
    }
  });
}

bool GradientField::computed_from(const Volume& volume) const {
  return m_key == volume.voxels.bytes() && m_key_size == volume.voxels.size() && m_dims == volume.geometry.dims;
}

glm::vec3 GradientField::gradient(glm::vec3 u) const {
  int x0, x1, y0, y1, z0, z1;
  float fx, fy, fz;
  trilinear_axis(u.x, m_dims.x, x0, x1, fx);
  trilinear_axis(u.y, m_dims.y, y0, y1, fy);
  trilinear_axis(u.z, m_dims.z, z0, z1, fz);
  const auto at = [&](int x, int y, int z) { return m_data[z * m_sz + y * m_sy + x]; };
  const glm::vec3 c00 = glm::mix(at(x0, y0, z0), at(x1, y0, z0), fx);
  const glm::vec3 c10 = glm::mix(at(x0, y1, z0), at(x1, y1, z0), fx);
  const glm::vec3 c01 = glm::mix(at(x0, y0, z1), at(x1, y0, z1), fx);
  const glm::vec3 c11 = glm::mix(at(x0, y1, z1), at(x1, y1, z1), fx);
  return glm::mix(glm::mix(c00, c10, fy), glm::mix(c01, c11, fy), fz);
}

} // namespace focal::cpu

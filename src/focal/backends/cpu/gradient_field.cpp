#include <focal/backends/cpu/volume_sampler.h>

#include <focal/core/parallel.h>

namespace focal::cpu {

GradientField::GradientField(const Volume& volume)
    : m_dims(volume.geometry.dims), m_sy(static_cast<std::size_t>(m_dims.x)),
      m_sz(static_cast<std::size_t>(m_dims.x) * m_dims.y), m_key(volume.voxels.data()),
      m_key_size(volume.voxels.size()) {
  const VolumeSampler sampler(volume);
  m_data.resize(volume.geometry.voxel_count());
  parallel_for(m_dims.z, 1, [&](std::int64_t k0, std::int64_t k1) {
    for (std::int64_t k = k0; k < k1; ++k)
      for (int j = 0; j < m_dims.y; ++j)
        for (int i = 0; i < m_dims.x; ++i)
          m_data[k * m_sz + j * m_sy + i] = sampler.gradient(glm::vec3(i, j, static_cast<float>(k)));
  });
}

bool GradientField::computed_from(const Volume& volume) const {
  return m_key == volume.voxels.data() && m_key_size == volume.voxels.size() && m_dims == volume.geometry.dims;
}

glm::vec3 GradientField::gradient(glm::vec3 u) const {
  const auto axis = [](float c, int n, int& i0, int& i1, float& f) {
    const int i = std::min(static_cast<int>(c), n - 1);
    i0 = i;
    i1 = std::min(i + 1, n - 1);
    f = c - static_cast<float>(i);
  };
  int x0, x1, y0, y1, z0, z1;
  float fx, fy, fz;
  axis(u.x, m_dims.x, x0, x1, fx);
  axis(u.y, m_dims.y, y0, y1, fy);
  axis(u.z, m_dims.z, z0, z1, fz);
  const auto at = [&](int x, int y, int z) { return m_data[z * m_sz + y * m_sy + x]; };
  const glm::vec3 c00 = glm::mix(at(x0, y0, z0), at(x1, y0, z0), fx);
  const glm::vec3 c10 = glm::mix(at(x0, y1, z0), at(x1, y1, z0), fx);
  const glm::vec3 c01 = glm::mix(at(x0, y0, z1), at(x1, y0, z1), fx);
  const glm::vec3 c11 = glm::mix(at(x0, y1, z1), at(x1, y1, z1), fx);
  return glm::mix(glm::mix(c00, c10, fy), glm::mix(c01, c11, fy), fz);
}

} // namespace focal::cpu

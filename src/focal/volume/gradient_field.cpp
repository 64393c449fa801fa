#include <focal/volume/gradient_field.h>
#include <focal/volume/volume_sampler.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>

#include <focal/core/parallel.h>

namespace focal {

namespace {

// voxel_gradient at every voxel, in parallel over z.
template <class F> void for_each_difference(const Volume& volume, F&& f) {
  const glm::ivec3 d = volume.geometry.dims;
  const glm::vec3 inv_2h(0.5 / volume.geometry.spacing);
  parallel_for(d.z, 1, [&](std::int64_t k0, std::int64_t k1) {
    for (std::int64_t kk = k0; kk < k1; ++kk) {
      const int k = static_cast<int>(kk);
      for (int j = 0; j < d.y; ++j)
        for (int i = 0; i < d.x; ++i)
          f((static_cast<std::size_t>(k) * d.y + j) * d.x + i, voxel_gradient(volume, inv_2h, i, j, k));
    }
  });
}

} // namespace

GradientField::GradientField(const Volume& volume)
    : m_dims(volume.geometry.dims), m_sy(static_cast<std::size_t>(m_dims.x)),
      m_sz(static_cast<std::size_t>(m_dims.x) * m_dims.y), m_key(volume.key()) {
  const glm::vec3 inv_2h(0.5 / volume.geometry.spacing);
  const VoxelType type = volume.voxels.type();
  if (type == VoxelType::uint8 || type == VoxelType::int8) {
    // differences of 8-bit values are at most 255 stored units: one level each, exact
    m_step = inv_2h * std::abs(volume.voxels.scale());
  } else {
    std::atomic<std::uint32_t> bits[3] = {0, 0, 0}; // max |component| as float bits (non-negative floats order as ints)
    for_each_difference(volume, [&](std::size_t, glm::vec3 g) {
      for (int c = 0; c < 3; ++c) {
        const float m = std::abs(g[c]);
        if (!std::isfinite(m)) continue;
        std::uint32_t b;
        std::memcpy(&b, &m, sizeof b);
        std::uint32_t seen = bits[c].load(std::memory_order_relaxed);
        while (b > seen && !bits[c].compare_exchange_weak(seen, b, std::memory_order_relaxed)) {
        }
      }
    });
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t b = bits[c].load();
      float m;
      std::memcpy(&m, &b, sizeof m);
      m_step[c] = m > 0.0f ? m / static_cast<float>(k_max_level) : 1.0f;
    }
  }
  if (!(m_step.x > 0.0f) || !(m_step.y > 0.0f) || !(m_step.z > 0.0f)) m_step = glm::vec3(1.0f); // scale 0
  m_data.resize(volume.geometry.voxel_count());
  const glm::vec3 inv_step = 1.0f / m_step;
  for_each_difference(volume, [&](std::size_t i, glm::vec3 g) {
    std::uint32_t w = 0;
    for (int c = 0; c < 3; ++c) {
      // NaN/Inf differences (from NaN/Inf voxels) pack as 0: no normal, as on the fly
      const float level = std::isfinite(g[c]) ? std::round(g[c] * inv_step[c]) : 0.0f;
      const int q =
          static_cast<int>(std::clamp(level, -static_cast<float>(k_max_level), static_cast<float>(k_max_level)));
      w |= (static_cast<std::uint32_t>(q) & 0x3FFu) << (10 * c);
    }
    m_data[i] = static_cast<std::int32_t>(w);
  });
}

bool GradientField::computed_from(const Volume& volume) const { return m_key == volume.key(); }

glm::vec3 GradientField::gradient(glm::vec3 u) const {
  int x0, x1, y0, y1, z0, z1;
  float fx, fy, fz;
  trilinear_axis(u.x, m_dims.x, x0, x1, fx);
  trilinear_axis(u.y, m_dims.y, y0, y1, fy);
  trilinear_axis(u.z, m_dims.z, z0, z1, fz);
  const auto at = [&](int x, int y, int z) { return glm::vec3(unpack(m_data[z * m_sz + y * m_sy + x])); };
  const auto lerp = [](glm::vec3 a, glm::vec3 b, float t) { return a + t * (b - a); };
  const glm::vec3 c00 = lerp(at(x0, y0, z0), at(x1, y0, z0), fx);
  const glm::vec3 c10 = lerp(at(x0, y1, z0), at(x1, y1, z0), fx);
  const glm::vec3 c01 = lerp(at(x0, y0, z1), at(x1, y0, z1), fx);
  const glm::vec3 c11 = lerp(at(x0, y1, z1), at(x1, y1, z1), fx);
  return lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz) * m_step;
}

} // namespace focal

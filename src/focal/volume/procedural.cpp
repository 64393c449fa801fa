#include <focal/volume/procedural.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include <focal/core/parallel.h>

namespace focal {

namespace {
// smooth inside indicator from a signed distance (negative inside), ~1.5 voxels wide
float solid(double sd) {
  const double t = std::clamp(0.5 - sd / 1.5, 0.0, 1.0);
  return static_cast<float>(t * t * (3.0 - 2.0 * t));
}
} // namespace

Volume make_demo_volume(int size) {
  Volume vol;
  vol.geometry.dims = glm::ivec3(size);
  vol.geometry.spacing = glm::dvec3(1.0);
  vol.format = "procedural";
  vol.path = "demo";
  vol.stored_type = VoxelType::float32;
  vol.voxels = VoxelBuffer(VoxelType::float32, vol.geometry.voxel_count());
  float* out = vol.voxels.data<float>();
  const double s = size / 160.0; // design coordinates are for 160³
  parallel_for(size, 1, [&](std::int64_t k0, std::int64_t k1) {
    for (std::int64_t k = k0; k < k1; ++k)
      for (int j = 0; j < size; ++j)
        for (int i = 0; i < size; ++i) {
          const glm::dvec3 p = glm::dvec3(i, j, static_cast<double>(k)) / s;
          float v = 0.0f;
          // near sphere (front = large y), left and low
          v = std::max(v, solid(glm::length(p - glm::dvec3(48, 122, 62)) - 17.0));
          // torus in the middle, axis along y (faces the camera)
          {
            const glm::dvec3 q = p - glm::dvec3(88, 80, 86);
            const double ring = std::sqrt(q.x * q.x + q.z * q.z) - 26.0;
            v = std::max(v, solid(std::sqrt(ring * ring + q.y * q.y) - 7.0));
          }
          // back plate with a fine checker relief (4 mm cells) facing the camera
          {
            const double relief =
                ((static_cast<int>(std::floor(p.x / 4)) + static_cast<int>(std::floor(p.z / 4))) & 1) ? 2.0 : 0.0;
            const double sd =
                std::max({std::abs(p.y - 28.0) - (2.0 + relief), std::abs(p.x - 80) - 62.0, std::abs(p.z - 80) - 62.0});
            v = std::max(v, solid(sd));
          }
          // semi-transparent cloud: a soft Gaussian blob peaking at 0.3
          {
            const double r2 = glm::dot(p - glm::dvec3(118, 100, 112), p - glm::dvec3(118, 100, 112));
            v = std::max(v, static_cast<float>(0.32 * std::exp(-r2 / (2.0 * 16.0 * 16.0))));
          }
          out[(static_cast<std::size_t>(k) * size + j) * size + i] = v;
        }
  });
  vol.update_range();
  return vol;
}

} // namespace focal

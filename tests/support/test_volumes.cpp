#include "support/test_volumes.h"

#include <focal/core/image.h>

namespace focal::test {

Volume make_volume(glm::ivec3 dims, glm::dvec3 spacing, const std::function<float(int, int, int)>& f) {
  Volume v;
  v.geometry.dims = dims;
  v.geometry.spacing = spacing;
  v.format = "procedural";
  v.voxels = VoxelBuffer(VoxelType::float32, v.geometry.voxel_count());
  float* out = v.voxels.data<float>();
  std::size_t n = 0;
  for (int k = 0; k < dims.z; ++k)
    for (int j = 0; j < dims.y; ++j)
      for (int i = 0; i < dims.x; ++i) out[n++] = f(i, j, k);
  v.update_range();
  return v;
}

TransferFunction step_tf(double threshold, double ramp, glm::vec4 rgba) {
  TransferFunction tf;
  tf.tf1d.points = {{threshold, glm::vec4(glm::vec3(rgba), 0.0f)}, {threshold + ramp, rgba}};
  return tf;
}

Scene axis_scene(const Volume& volume, double distance, int size, const TransferFunction& tf) {
  Scene s;
  const glm::dvec3 c = volume.geometry.world_center();
  s.camera.eye = c + glm::dvec3(0.0, 0.0, distance);
  s.camera.target = c;
  s.camera.up = {0.0, 1.0, 0.0};
  s.camera.fov_y = 30.0;
  s.transfer_function = tf;
  s.shading.model = ShadingModel::emission_absorption;
  s.render.width = s.render.height = size;
  s.render.background = {0.0f, 0.0f, 0.0f, 0.0f};
  return s;
}

Moments alpha_moments(const Image& image) { return channel_moments(image, 3); }

Moments channel_moments(const Image& image, int channel) {
  Moments m;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double a = image.at(x, y)[channel];
      m.mass += a;
      m.mean_x += a * x;
      m.mean_y += a * y;
    }
  if (m.mass <= 0.0) return m;
  m.mean_x /= m.mass;
  m.mean_y /= m.mass;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const double a = image.at(x, y)[channel];
      m.var_x += a * (x - m.mean_x) * (x - m.mean_x);
      m.var_y += a * (y - m.mean_y) * (y - m.mean_y);
    }
  m.var_x /= m.mass;
  m.var_y /= m.mass;
  return m;
}

} // namespace focal::test

#include "support/blob_frames.h"

#include "support/test_volumes.h"

namespace focal::test {

namespace {
float ball(glm::ivec3 centre, int i, int j, int k) {
  const glm::ivec3 d = glm::ivec3(i, j, k) - centre;
  return d.x * d.x + d.y * d.y + d.z * d.z <= 25 ? 1.0f : 0.0f;
}
} // namespace

Volume blob_frame(glm::ivec3 centre) {
  return make_volume({32, 32, 32}, glm::dvec3(1.0), [=](int i, int j, int k) { return ball(centre, i, j, k); });
}

void write_blob_frame(Volume& volume, glm::ivec3 centre) {
  float* voxels = volume.voxels.data<float>();
  const glm::ivec3 d = volume.geometry.dims;
  for (int k = 0; k < d.z; ++k)
    for (int j = 0; j < d.y; ++j)
      for (int i = 0; i < d.x; ++i) voxels[(static_cast<std::size_t>(k) * d.y + j) * d.x + i] = ball(centre, i, j, k);
  volume.update_range();
}

Scene blob_scene(const Volume& volume) {
  Scene scene = axis_scene(volume, 80.0, 32, step_tf(0.5, 0.1, {1.0f, 1.0f, 1.0f, 1.0f}));
  scene.shading.model = ShadingModel::phong;
  scene.shading.gradients = GradientMode::precomputed;
  return scene;
}

double alpha_in_columns(const Image& image, int x0, int x1) {
  double sum = 0.0;
  for (int y = 0; y < image.height; ++y)
    for (int x = x0; x < x1; ++x) sum += image.at(x, y).a;
  return sum;
}

} // namespace focal::test

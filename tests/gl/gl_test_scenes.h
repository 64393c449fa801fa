#pragma once
// Volumes and scenes of the GL tests: the sample scenes (support/sample_scenes.h) and small
// analytic ones.
#include "support/sample_scenes.h"

namespace focal::test {

/// A size³ volume of 1 mm voxels with value f(i, j, k).
template <class F> Volume procedural_volume(int size, F&& f) {
  Volume v;
  v.geometry.dims = glm::ivec3(size);
  v.format = "procedural";
  v.voxels = VoxelBuffer(VoxelType::float32, v.geometry.voxel_count());
  float* out = v.voxels.data<float>();
  for (int k = 0; k < size; ++k)
    for (int j = 0; j < size; ++j)
      for (int i = 0; i < size; ++i) out[(static_cast<std::size_t>(k) * size + j) * size + i] = f(i, j, k);
  v.update_range();
  return v;
}

/// Emission-absorption, anterior view, TF from (0, transparent) to (1, rgba).
inline Scene analytic_scene(glm::vec4 rgba_at_one, int image) {
  Scene s;
  s.transfer_function.tf1d.points = {{0.0, {rgba_at_one.r, rgba_at_one.g, rgba_at_one.b, 0.0f}}, {1.0, rgba_at_one}};
  s.shading.model = ShadingModel::emission_absorption;
  s.camera_fit = NamedView::anterior;
  s.render.width = s.render.height = image;
  return s;
}

} // namespace focal::test

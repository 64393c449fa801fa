#pragma once
// Volumes and scenes of the GL tests: the demo at reduced size, the two real scenes (from
// scenes/*.json, volumes from data/, read once per process) and small analytic ones.
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <focal/io/scene_file.h>
#include <focal/io/volume_reader.h>
#include <focal/render/demo_scene.h>

#include "support/test_data.h"

namespace focal::test {

struct TestCase {
  Scene scene;
  const Volume* volume = nullptr;
};

/// The demo scene on a size³ demo volume, its focus moved with the volume's scale.
inline TestCase demo_case(int size, int image) {
  static std::map<int, Volume> volumes;
  auto it = volumes.find(size);
  if (it == volumes.end()) it = volumes.emplace(size, make_demo_volume(size)).first;
  Scene scene = make_demo_scene();
  scene.dof.focus = glm::dvec3(88, 80, 86) * (size / 160.0);
  scene.render.width = scene.render.height = image;
  return {scene, &it->second};
}

/// scenes/<name>.json with its volume, or nullopt when the volume file is missing from data/.
inline std::optional<TestCase> real_case(const std::string& scene_name, const std::string& data_file, int image) {
  if (sample_data_file(data_file).empty()) return std::nullopt;
  static std::map<std::string, std::unique_ptr<Volume>> volumes;
  Scene scene = load_scene_file(std::string(FOCAL_SOURCE_DIR) + "/scenes/" + scene_name + ".json");
  auto& volume = volumes[scene.volume.path];
  if (!volume) volume = std::make_unique<Volume>(read_volume(scene.volume.path));
  scene.render.width = scene.render.height = image;
  return TestCase{scene, volume.get()};
}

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

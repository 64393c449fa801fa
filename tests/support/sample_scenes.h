#pragma once
// The sample scenes as test cases: the demo at a chosen size and the two real scenes (from
// scenes/*.json, volumes from data/, read once per process). Header-only: a test module that
// includes it links focal::io.
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <focal/frame/demo_scene.h>
#include <focal/io/scene_file.h>
#include <focal/io/volume_reader.h>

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

} // namespace focal::test

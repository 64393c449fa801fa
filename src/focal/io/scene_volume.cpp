#include <focal/io/scene_volume.h>

#include <focal/core/error.h>
#include <focal/volume/procedural.h>

namespace focal {

Volume load_scene_volume(const Scene& scene, ReadOptions options, const std::string& source) {
  if (scene.volume.demo) return make_demo_volume();
  if (scene.volume.path.empty())
    throw InputError(source, "volume", "the scene names no volume (give volume.path, volume.demo or a volume)");
  options.frame = scene.volume.frame;
  return read_volume(scene.volume.path, options);
}

} // namespace focal

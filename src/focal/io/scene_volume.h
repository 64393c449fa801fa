#pragma once
// The volume a scene names: what `focal render scene.json`, `focal animate`, the viewer and
// Python's focal.read_volume(scene) read.
#include <string>

#include <focal/io/volume_reader.h>
#include <focal/scene/scene.h>
#include <focal/volume/volume.h>

namespace focal {

/// The built-in demo, or volume.path at volume.frame (`options.frame` is replaced by the
/// scene's). A scene that names neither is an InputError at (`source`, "volume").
Volume load_scene_volume(const Scene& scene, ReadOptions options = {}, const std::string& source = "scene");

} // namespace focal

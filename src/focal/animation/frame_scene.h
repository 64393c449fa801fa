#pragma once
// The scene of each frame: the base scene's JSON with every track's value at the frame's
// time set at its key path, read through the scene reader (docs/animation.md).
#include <functional>

#include <nlohmann/json.hpp>

#include <focal/animation/animation.h>
#include <focal/render/scene.h>
#include <focal/volume/volume.h>

namespace focal {

/// The volume a scene reads (its volume.path and volume.frame, or the demo), for resolving
/// what depends on voxels. The reference stays valid until the next call.
using VolumeProvider = std::function<const Volume&(const Scene&)>;

/// Makes the animation independent of voxels: focus keys given as a pixel or "auto" become
/// the world point pick_focus finds on the scene at the key's time, and, when a camera
/// track exists and the base scene names a fitted `camera.view`, the base gets that view's
/// eye, target and up (fitted to the volume at time 0). Throws InputError naming the key
/// when a pixel is outside the image or its ray never reaches opacity 0.5.
void resolve_animation(Animation& animation, const VolumeProvider& volume_of);

/// The scene JSON at time `t` (seconds). Needs a resolved animation.
nlohmann::json frame_scene_json(const Animation& animation, double t);

/// The scene of frame `frame` (time frame / fps), read through the scene reader; errors name
/// the animation file and the frame.
Scene frame_scene(const Animation& animation, int frame);

} // namespace focal

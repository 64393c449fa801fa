#pragma once
// The scene of each frame: the base scene's JSON with every track's value at the frame's
// time set at its key path, read through the scene reader (docs/animation.md).
#include <functional>

#include <nlohmann/json.hpp>

#include <focal/animation/animation.h>
#include <focal/scene/scene.h>
#include <focal/volume/volume.h>

namespace focal {

/// The volume a scene reads (its volume.path and volume.frame, or the demo), for resolving
/// what depends on voxels. The reference stays valid until the next call.
using VolumeProvider = std::function<const Volume&(const Scene&)>;

/// Makes the animation independent of voxels: focus keys given as a pixel or "auto" become
/// the world point pick_focus finds on the scene at the key's time, and, when a camera
/// track exists and the base scene names a fitted `camera.view`, the base gets that view's
/// eye, target and up (fitted to the volume at time 0). A pixel key is in the base scene's
/// image (Animation::key_image_size) and is picked at the same relative point of the scene's
/// image (scale_pixel), so a `--size` preview focuses where the full-size render does.
/// Throws InputError naming the key when a pixel is outside the base scene's image or its
/// ray never reaches opacity 0.5.
void resolve_animation(Animation& animation, const VolumeProvider& volume_of);

/// Pixel `pixel` of a `from_size` image (width, height) moved to the pixel of a `to_size`
/// image whose ray passes through the same relative image point (pixel centres at +0.5).
glm::dvec2 scale_pixel(glm::dvec2 pixel, glm::dvec2 from_size, glm::dvec2 to_size);

/// The scene JSON at time `t` (seconds). Needs a resolved animation.
nlohmann::json frame_scene_json(const Animation& animation, double t);

/// The scene of frame `frame` (time frame / fps), read through the scene reader; errors name
/// the animation file and the frame.
Scene frame_scene(const Animation& animation, int frame);

} // namespace focal

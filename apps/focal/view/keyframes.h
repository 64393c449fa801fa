#pragma once
// The viewer's animation: keyframes of the current state (camera, focus, aperture, time-series
// frame) turned into an animation file (docs/animation.md) that `focal animate` renders and
// the viewer scrubs through.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <focal/scene/scene.h>

namespace focal::view {

struct ViewerKeyframe {
  double time = 0.0; ///< seconds
  Camera camera;
  glm::dvec3 focus{0.0};
  double rate = 0.0; ///< dof.R
  int frame = 0;     ///< time-series frame
};

/// Inserts `key` in time order, replacing a key at the same time (within 1 ms).
void insert_keyframe(std::vector<ViewerKeyframe>& keys, const ViewerKeyframe& key);

/// The animation file of `keys` over `base` (the viewer's scene; its volume path made
/// absolute so the file works from any folder): tracks camera.eye / target / up (Catmull-Rom
/// from three keys on, else smooth), dof.focus and dof.R (smooth), and volume.frame when the
/// series has more than one frame. `keys` must not be empty.
nlohmann::json keyframes_to_animation(const Scene& base, const std::vector<ViewerKeyframe>& keys, double fps,
                                      bool time_series);

} // namespace focal::view

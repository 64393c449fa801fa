#pragma once
// An animation: a base scene and tracks of keyframes over time, each track setting one scene
// key by its JSON path (docs/animation.md). Read by animation_file.h, evaluated per frame by
// frame_scene.h.
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include <focal/animation/interpolation.h>

namespace focal {

/// A keyframe of `dof.focus`: a world point, a pixel (the opacity-0.5 rule of pick_focus.h on
/// the scene at the key's time) or "auto" (that rule at the image centre). A pixel is a point
/// of the base scene's image as the animation file gives it (Animation::key_image_size) and
/// lands on the same relative point of an image of another size (`--size`, `--set
/// render.width=…`).
struct FocusTarget {
  enum class Kind { point, pixel, autofocus };
  Kind kind = Kind::point;
  glm::dvec3 point{0.0}; ///< world; set for every kind once resolved
  glm::dvec2 pixel{0.0}; ///< pixel coordinates (x right, y down), with Kind::pixel
};

struct Keyframe {
  double time = 0.0;         ///< seconds from the start
  std::vector<double> value; ///< a number (one element) or a number array
  FocusTarget focus;         ///< `dof.focus` tracks: where `value` comes from
  std::string location;      ///< JSON path of the key in the animation file, for errors
};

struct Track {
  std::string key; ///< scene JSON path: "dof.R", "camera.eye", "transfer_function.points[2].alpha"
  Interpolation interpolation = Interpolation::linear;
  bool array = false;         ///< values are arrays (else single numbers)
  bool integer = false;       ///< every key is written as an integer: values are rounded (volume.frame)
  std::vector<Keyframe> keys; ///< strictly increasing times, at least one
  std::string location;       ///< "tracks[2]"
};

struct Animation {
  std::string source;        ///< the animation file, for errors
  nlohmann::json base_scene; ///< the scene JSON every frame starts from
  std::string base_dir;      ///< resolves the base scene's relative paths
  double fps = 24.0;
  int frame_count = 1; ///< frame i is at time i / fps
  /// The image size (width, height) pixel focus keys are given in: the base scene's
  /// render.width and render.height as read from the file, before any override (0: each
  /// key's scene's own size).
  glm::dvec2 key_image_size{0.0};
  std::vector<Track> tracks;

  double time_of(int frame) const { return frame / fps; }
  const Track* find(const std::string& key) const {
    for (const Track& t : tracks)
      if (t.key == key) return &t;
    return nullptr;
  }
};

} // namespace focal

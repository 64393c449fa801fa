#pragma once
// The viewer's animation (docs/viewer.md "Animation"): its keyframes, the time shown, the
// preview that plays them back, and the export running `focal animate` in the background.
#include <optional>
#include <string>
#include <vector>

#include "animation_export.h"
#include "keyframes.h"

namespace focal::view {

struct AnimationState {
  std::vector<ViewerKeyframe> keys; ///< in time order
  double time = 0.0;                ///< the time shown or to keyframe, seconds
  double fps = 24.0;                ///< of the exported animation
  bool previewing = false;
  double preview_start = 0.0; ///< when the preview started, seconds
  std::string path = "animation.json", output = "animation.mp4";
  AnimationExport exporter;
  std::optional<std::string> export_error; ///< the last export's message, once it has failed

  /// The last keyframe's time (0 without keys).
  double end() const { return keys.empty() ? 0.0 : keys.back().time; }
  /// Starts or stops the preview at `now`.
  void toggle_preview(double now) {
    previewing = !previewing;
    preview_start = now;
  }
  /// While previewing: the animation time to show at `now`, clamped to the end, where the
  /// preview stops.
  std::optional<double> preview_time(double now);
  /// Removes keyframe `index` (none when out of range).
  void remove(std::size_t index);
};

} // namespace focal::view

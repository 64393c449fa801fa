#pragma once
// What the panels remember between frames besides the scene: which overlays are on, the
// transfer-function editor's selection and the paths typed into the Files panel.
#include <string>

#include "tf_editor.h"

namespace focal::view {

/// Width of the panel column on the right of the window (ImGui units).
inline constexpr float k_panel_width = 380.0f;

struct PanelState {
  bool show_panels = true;
  bool show_focal_plane = false; ///< the plane of focus drawn over the image
  TfEditorState tf;
  std::string open_path, save_path = "scene.json", shot_path = "screenshot.png";
};

} // namespace focal::view

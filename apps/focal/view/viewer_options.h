#pragma once
// What `focal view` takes on the command line (cmd_view.cpp declares it).
#include <optional>
#include <string>

#include "../scene_loading.h"

namespace focal::view {

struct ViewerOptions {
  app::SceneOptions scene;
  std::string script;                    ///< --script FILE: run the steps, then exit
  std::optional<std::string> window;     ///< --window WxH (default: the image plus the panel)
  double image_scale = 1.0;              ///< --image-scale: render resolution / image size
  double interactive_scale = 0.5;        ///< resolution factor while the camera moves
  double interactive_slices = 2.0;       ///< slice distance factor while the camera moves
  bool interactive_preintegrated = true; ///< pre-integrated classification while the camera moves
  double moving_budget = 0.1; ///< seconds a moving frame may take (--moving-budget, in ms; 0: fixed reductions)
  bool autofocus = false;     ///< --autofocus: refocus on the image centre after camera moves
  bool no_panels = false;     ///< --no-panels: the image only (screenshots, demos)
};

/// Runs the viewer; returns the exit code (0; 2 for a bad script step, with its line).
int run_viewer(const ViewerOptions& options);

} // namespace focal::view

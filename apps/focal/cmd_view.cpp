// focal view: the interactive viewer (GLFW + Dear ImGui, apps/focal/view/). Built only with
// FOCAL_BUILD_VIEWER; without it the command says so.
#include <cstdio>
#include <memory>

#include <focal/core/error.h>

#include "commands.h"
#include "scene_loading.h"
#include "view/viewer_options.h"

namespace focal::app {

Action add_view_command(CLI::App& app) {
  auto options = std::make_shared<view::ViewerOptions>();
  auto* cmd = app.add_subcommand("view", "Interactive viewer: orbit, click to focus, edit the TF, play time series");
  add_scene_options(*cmd, options->scene);
  cmd->add_option("--script", options->script,
                  "Run the steps of FILE (orbit, click, set, wait-frames, screenshot, save-scene, ...; "
                  "docs/viewer.md), then exit");
  cmd->add_option("--window", options->window, "Window size WxH (default: the image plus the panel)");
  cmd->add_option("--image-scale", options->image_scale, "Render resolution relative to the image size (0.1-1)")
      ->check(CLI::Range(0.1, 1.0));
  cmd->add_option_function<double>(
         "--moving-budget", [options](double ms) { options->moving_budget = ms / 1000.0; },
         "Milliseconds a frame may take while the camera moves: coarser slices, then a lower resolution, until it fits "
         "(default 100; 0: only the fixed reductions)")
      ->check(CLI::Range(0.0, 10000.0));
  cmd->add_flag("--autofocus", options->autofocus, "Refocus on the image centre whenever the camera stops moving");
  cmd->add_flag("--no-panels", options->no_panels, "Hide the ImGui panels (toggle with Tab)");
  return [options] {
#ifdef FOCAL_HAS_VIEWER
    return view::run_viewer(*options);
#else
    std::fprintf(stderr, "focal: error: this focal was built without the viewer (configure with "
                         "-DFOCAL_BUILD_VIEWER=ON, needs GLFW 3.3 and Dear ImGui)\n");
    return static_cast<int>(ExitCode::failure);
#endif
  };
}

} // namespace focal::app

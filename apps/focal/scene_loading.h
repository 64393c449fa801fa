#pragma once
// What `render`, `bench` and `view` share: turning a positional argument (scene file or
// volume) and command-line overrides into a Scene and its Volume.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "raw_options.h"

#include <focal/io/volume_reader.h>
#include <focal/render/scene.h>
#include <focal/volume/volume.h>

namespace focal::app {

/// Options common to every command that renders.
struct SceneOptions {
  std::string input;             ///< SCENE.json or a volume file / DICOM folder
  bool demo = false;             ///< the built-in demo instead of `input`
  std::vector<std::string> sets; ///< --set key.path=value
  std::optional<std::string> renderer, dof_mode, tonemap, view, aperture;
  std::optional<double> rate, f_number, focal_length, slice_distance, exposure, fov;
  std::optional<int> grid, lens_samples, width, height;
  std::optional<std::string> focus, focus_pixel, size, tilt, shift, focal_plane;
  std::optional<double> axial_ca, lateral_ca, lens_noise;
  bool dof_on = false, dof_off = false;
  ReadCliOptions read;                       ///< --frame, --max-memory, raw layout
  const CLI::Option* frame_option = nullptr; ///< to tell whether --frame was given
  ProgressCallback load_progress;            ///< hears the volume load (not a command-line option)
};

/// Declares the options above on a subcommand.
void add_scene_options(CLI::App& cmd, SceneOptions& options);

struct LoadedScene {
  Scene scene;
  Volume volume;
};

/// Loads the scene (or builds the default for a volume, or the demo), applies every
/// override (each a "key=value" through apply_override so errors name the JSON path),
/// reads the volume, and resolves --focus-pixel. A bare volume starts from
/// default_scene_base (render/volume_scene.h); once the volume is read, the defaults no
/// option set (TF, focus at the centre pixel, R) are completed for it.
LoadedScene load_scene(const SceneOptions& options);

/// Reads the scene's volume (or makes the demo); `options.frame` is replaced by the scene's.
Volume load_volume(const Scene& scene, ReadOptions options);

} // namespace focal::app

#pragma once
// What `render`, `bench` and `view` share: turning a positional argument (scene file or
// volume) and command-line overrides into a Scene and its Volume.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "key_flags.h"
#include "raw_options.h"

#include <focal/io/volume_reader.h>
#include <focal/scene/scene.h>
#include <focal/scene/scene_keys.h>
#include <focal/volume/volume.h>

namespace focal::app {

/// Options common to every command that renders. The scene keys' flags come from the key
/// table (scene/scene_keys.h); the rest are the command line's own.
struct SceneOptions {
  std::string input;              ///< SCENE.json or a volume file / DICOM folder
  bool demo = false;              ///< the built-in demo instead of `input`
  std::vector<std::string> sets;  ///< --set key.path=value
  std::vector<KeyFlag> key_flags; ///< the table's flags, in command-line order
  std::optional<std::string> focus_pixel, size, focal_plane;
  ReadCliOptions read;                           ///< --frame, --max-memory, raw layout
  const CLI::Option* frame_option = nullptr;     ///< to tell whether --frame was given
  ProgressCallback load_progress;                ///< hears the volume load (not a command-line option)
  const SceneKeys* keys = &SceneKeys::builtin(); ///< the table the flags and overrides read
};

/// Declares the options above on a subcommand: one flag per flag of `keys` (keys that share
/// a flag take its comma-separated values), with help from the table.
void add_scene_options(CLI::App& cmd, SceneOptions& options, const SceneKeys& keys = SceneKeys::builtin());

struct LoadedScene {
  Scene scene;
  Volume volume;
  ReadTimes read_times; ///< read_volume's phases (zero for the demo)
  double load_ms = 0.0; ///< all of load_scene: the scene, the volume and its range, the defaults
};

/// Loads the scene (or builds the default for a volume, or the demo), applies every
/// override (each a "key=value" through apply_override so errors name the JSON path),
/// reads the volume, and resolves --focus-pixel. A bare volume starts from
/// default_scene_base (frame/volume_scene.h); once the volume is read, the defaults no
/// option set (TF, focus at the centre pixel, R) are completed for it.
LoadedScene load_scene(const SceneOptions& options);

/// Whether `path` names a scene file (.json) rather than a volume.
bool is_scene_file(const std::string& path);

} // namespace focal::app

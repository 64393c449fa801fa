#pragma once
// Scene files (JSON) → typed settings, with command-line overrides. Unknown keys, wrong
// types and out-of-range values are InputErrors naming the JSON path ("dof.R: must be
// >= 0, got -1"). docs/scene-format.md documents every key.
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include <focal/scene/scene.h>
#include <focal/scene/scene_keys.h>

namespace focal {

/// Parses a scene file. Relative volume paths are resolved against the file's folder.
Scene load_scene_file(const std::string& path);

/// Parses a scene from JSON with the key table `keys`; `source` names it in errors;
/// `base_dir` resolves relative paths.
Scene parse_scene(const nlohmann::json& json, const std::string& source, const std::string& base_dir = {},
                  const SceneKeys& keys = SceneKeys::builtin());

/// The JSON form of a scene (round-trips through parse_scene).
nlohmann::json scene_to_json(const Scene& scene, const SceneKeys& keys = SceneKeys::builtin());

/// Applies "key.path=value" (e.g. "dof.R=0.6", "camera.eye=[0,0,5]"); the value is JSON,
/// or a bare string. Errors name the key path and "command line".
void apply_override(Scene& scene, std::string_view assignment, const SceneKeys& keys = SceneKeys::builtin());

/// Sets one key of the scene (`key_path` as in apply_override) to a JSON value and validates
/// the result like a file: errors name `source` and the key path. Setting a key of an
/// exclusive pair drops the other side; null restores the default.
void set_scene_key(Scene& scene, std::string_view key_path, nlohmann::json value, const std::string& source,
                   const SceneKeys& keys = SceneKeys::builtin());
/// Sets `value` at `key_path` ("dof.R", "camera.eye[2]", "transfer_function.points[1].alpha")
/// in a scene's JSON, creating missing objects and dropping the keys the set one excludes
/// (the key table's exclusive groups), as apply_override does. Errors name `source` and the path.
void set_scene_key(nlohmann::json& doc, std::string_view key_path, nlohmann::json value, const std::string& source,
                   const SceneKeys& keys = SceneKeys::builtin());

/// Imports a ParaView colour-map/opacity preset JSON (first preset, or the one named).
TransferFunction import_paraview_preset(const std::string& path, const std::string& name = {});

/// Writes the scene as JSON, atomically.
void save_scene_file(const Scene& scene, const std::string& path);

} // namespace focal

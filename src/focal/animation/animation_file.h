#pragma once
// Animation files (JSON) → Animation, validated like scene files: unknown keys, wrong types,
// unsorted times and track keys the scene reader rejects are InputErrors naming the JSON
// path ("anim.json:tracks[1].keys[2].time: …"). docs/animation.md documents the format.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include <focal/animation/animation.h>

namespace focal {

/// Reads an animation file; its base scene's relative paths resolve against the folder of
/// the file that holds the scene.
Animation load_animation_file(const std::string& path);

/// Parses an animation from JSON; `source` names it in errors, `base_dir` resolves relative
/// paths (a `"scene"` file name, the inline scene's volume path).
Animation parse_animation(const nlohmann::json& json, const std::string& source, const std::string& base_dir = {});

/// Most frames an animation may have (ResourceLimitError beyond): a day at 24 fps.
inline constexpr int k_max_animation_frames = 24 * 60 * 60 * 24;

} // namespace focal

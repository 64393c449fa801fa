#include <focal/animation/animation_file.h>

#include <cmath>
#include <filesystem>
#include <set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <focal/core/error.h>
#include <focal/io/json_document.h>
#include <focal/io/json_fields.h>
#include <focal/io/scene_file.h>

namespace focal {

namespace {

using detail::JsonObject;
using detail::JsonPath;
using detail::NumberRange;
using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* k_focus_key = "dof.focus";

// Base scene: inline object or a scene file relative to base_dir; validated by the scene
// reader, which gives the image size pixel focus keys are in.
void read_base_scene(Animation& anim, const JsonObject& root, const std::string& base_dir) {
  const json& scene = root.require("scene");
  Scene parsed;
  if (scene.is_string()) {
    fs::path path = detail::json_to_string(scene, root.at("scene"));
    if (path.is_relative() && !base_dir.empty()) path = fs::path(base_dir) / path;
    anim.base_scene = detail::read_json_file(path.string(), "scene file");
    anim.base_dir = path.parent_path().string();
    parsed = parse_scene(anim.base_scene, path.string(), anim.base_dir);
  } else {
    if (!scene.is_object())
      root.at("scene").fail("expected a scene object or a scene file name, got " + detail::describe_json(scene));
    anim.base_scene = scene;
    anim.base_dir = base_dir;
    try {
      parsed = parse_scene(anim.base_scene, anim.source, anim.base_dir);
    } catch (const InputError& e) {
      const std::string loc = e.location().empty() ? "scene" : "scene." + e.location();
      throw InputError(anim.source, loc, e.message());
    }
  }
  anim.key_image_size = {parsed.render.width, parsed.render.height};
}

FocusTarget read_focus(const json& v, const JsonPath& at) {
  FocusTarget focus;
  if (v.is_string()) {
    if (v.get<std::string>() != "auto")
      at.fail("expected [x, y, z], {\"pixel\": [x, y]} or \"auto\", got " + detail::describe_json(v));
    focus.kind = FocusTarget::Kind::autofocus;
  } else if (v.is_object()) {
    const JsonObject o(v, at, {"pixel"});
    focus.kind = FocusTarget::Kind::pixel;
    focus.pixel = detail::json_to_dvec2(o.require("pixel"), o.at("pixel"), NumberRange::at_least(0.0));
  } else if (v.is_array()) {
    focus.point = detail::json_to_dvec3(v, at);
  } else {
    at.fail("expected [x, y, z], {\"pixel\": [x, y]} or \"auto\", got " + detail::describe_json(v));
  }
  return focus;
}

// Checks one key's value by setting it in the base scene and reading that through the scene
// reader: every scene key is animatable and validated by the one reader.
void check_with_scene_reader(const Animation& anim, const Track& track, const Keyframe& key, const json& value) {
  json doc = anim.base_scene;
  try {
    set_scene_key(doc, track.key, value, anim.source);
  } catch (const InputError& e) {
    throw InputError(anim.source, track.location + ".key",
                     fmt::format("\"{}\" is not a settable scene key: {}: {}", track.key, e.location(), e.message()));
  }
  try {
    parse_scene(doc, anim.source, anim.base_dir);
  } catch (const InputError& e) {
    if (e.message().starts_with("unknown key"))
      throw InputError(anim.source, track.location + ".key",
                       fmt::format("\"{}\" is not a scene key: {}: {}", track.key, e.location(), e.message()));
    throw InputError(anim.source, key.location + ".value", fmt::format("{}: {}", e.location(), e.message()));
  }
}

Keyframe read_key(const json& v, const JsonPath& at, Track& track, bool first) {
  const JsonObject o(v, at, {"time", "value"});
  Keyframe key;
  key.location = at.path;
  key.time = detail::json_to_double(o.require("time"), o.at("time"), NumberRange::at_least(0.0));
  const json& value = o.require("value");
  if (track.key == k_focus_key) {
    key.focus = read_focus(value, o.at("value"));
    key.value = {key.focus.point.x, key.focus.point.y, key.focus.point.z};
    return key;
  }
  const bool array = value.is_array();
  if (array)
    key.value = detail::json_to_numbers(value, o.at("value"), 1, 65536);
  else
    key.value = {detail::json_to_double(value, o.at("value"))};
  const bool integer =
      array ? std::all_of(value.begin(), value.end(), [](const json& x) { return x.is_number_integer(); })
            : value.is_number_integer();
  if (first) {
    track.array = array;
    track.integer = integer;
  } else {
    if (array != track.array || key.value.size() != track.keys.front().value.size())
      o.at("value").fail(fmt::format("expected {} like the track's first key, got {}",
                                     track.array
                                         ? fmt::format("an array of {} numbers", track.keys.front().value.size())
                                         : std::string("a number"),
                                     detail::describe_json(value)));
    track.integer = track.integer && integer;
  }
  return key;
}

Track read_track(const Animation& anim, const json& v, const JsonPath& at) {
  const JsonObject o(v, at, {"key", "interpolation", "keys"});
  Track track;
  track.location = at.path;
  track.key = detail::json_to_string(o.require("key"), o.at("key"));
  if (track.key.empty()) o.at("key").fail("expected a scene key path such as dof.R, got \"\"");
  track.interpolation = o.get_enum("interpolation", Interpolation::linear);
  const json& keys = detail::json_expect_array(o.require("keys"), o.at("keys"));
  if (keys.empty()) o.at("keys").fail("expected at least one key");
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const JsonPath key_at = o.at("keys").index(i);
    Keyframe key = read_key(keys[i], key_at, track, i == 0);
    if (i > 0 && key.time <= track.keys.back().time)
      key_at.key("time").fail(fmt::format("must be greater than the previous key's time {}, got {} (keys are sorted "
                                          "by time, one per time)",
                                          track.keys.back().time, key.time));
    track.keys.push_back(std::move(key));
  }
  for (const Keyframe& key : track.keys) {
    json value;
    if (track.key == k_focus_key)
      value = json::array({key.value[0], key.value[1], key.value[2]});
    else if (track.array)
      value = key.value;
    else
      value = key.value.front();
    check_with_scene_reader(anim, track, key, value);
  }
  return track;
}

} // namespace

Animation parse_animation(const json& doc, const std::string& source, const std::string& base_dir) {
  Animation anim;
  anim.source = source;
  const JsonObject root(doc, JsonPath{source, ""}, {"scene", "fps", "duration", "frames", "tracks"});
  read_base_scene(anim, root, base_dir);
  anim.fps = root.get_double("fps", 24.0, NumberRange::above(0.0));
  if (root.has("tracks")) {
    const json& tracks = detail::json_expect_array(*root.find("tracks"), root.at("tracks"));
    std::set<std::string> seen;
    for (std::size_t i = 0; i < tracks.size(); ++i) {
      Track track = read_track(anim, tracks[i], root.at("tracks").index(i));
      if (!seen.insert(track.key).second)
        throw InputError(source, track.location + ".key",
                         fmt::format("a second track for \"{}\" (one track per scene key)", track.key));
      anim.tracks.push_back(std::move(track));
    }
  }
  if (root.has("duration") && root.has("frames"))
    root.at("frames").fail("give the length once: \"duration\" or \"frames\", not both");
  double last_key = 0.0;
  for (const Track& t : anim.tracks) last_key = std::max(last_key, t.keys.back().time);
  double frames = 0.0;
  if (root.has("frames")) {
    frames =
        static_cast<double>(detail::json_to_int(*root.find("frames"), root.at("frames"), 1, k_max_animation_frames));
  } else {
    const double duration = root.get_double("duration", last_key, NumberRange::at_least(0.0));
    // both ends land on a frame: frame 0 at t = 0, the last at t = duration
    frames = std::floor(duration * anim.fps + 1e-9) + 1.0;
  }
  if (frames > k_max_animation_frames)
    throw ResourceLimitError(source, root.has("duration") ? "duration" : "tracks",
                             fmt::format("{} frames is more than the limit of {}", frames, k_max_animation_frames));
  anim.frame_count = static_cast<int>(frames);
  return anim;
}

Animation load_animation_file(const std::string& path) {
  const json doc = detail::read_json_file(path, "animation file");
  std::error_code ec;
  const fs::path absolute = fs::absolute(path, ec);
  return parse_animation(doc, path, (ec ? fs::path(path) : absolute).parent_path().string());
}

} // namespace focal

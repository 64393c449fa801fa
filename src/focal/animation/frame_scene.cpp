#include <focal/animation/frame_scene.h>

#include <cmath>

#include <fmt/format.h>

#include <focal/animation/camera_orbit.h>
#include <focal/core/check.h>
#include <focal/core/error.h>
#include <focal/frame/pick_focus.h>
#include <focal/io/scene_file.h>

namespace focal {

namespace {

using nlohmann::json;

constexpr const char* k_focus_key = "dof.focus";

std::vector<double> key_times(const Track& track) {
  std::vector<double> times;
  for (const Keyframe& k : track.keys) times.push_back(k.time);
  return times;
}

std::vector<double> evaluate(const Track& track, double t) {
  std::vector<std::vector<double>> values;
  for (const Keyframe& k : track.keys) values.push_back(k.value);
  return interpolate(key_times(track), values, track.interpolation, t);
}

glm::dvec3 to_vec3(const std::vector<double>& v) { return {v.at(0), v.at(1), v.at(2)}; }

// A vector key of the base scene (camera.target, camera.up), or its default.
glm::dvec3 base_vec3(const Animation& anim, const char* key, glm::dvec3 fallback) {
  const json& camera = anim.base_scene.contains("camera") ? anim.base_scene["camera"] : json();
  if (!camera.is_object() || !camera.contains(key) || camera[key].is_null()) return fallback;
  const json& v = camera[key];
  return {v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>()};
}

glm::dvec3 target_at(const Animation& anim, double t) {
  if (const Track* track = anim.find("camera.target")) return to_vec3(evaluate(*track, t));
  return base_vec3(anim, "target", glm::dvec3(0.0));
}

// camera.eye on an orbit about the (possibly moving) target.
std::vector<double> eye_at(const Animation& anim, const Track& track, double t) {
  std::vector<glm::dvec3> offsets;
  for (const Keyframe& k : track.keys) offsets.push_back(to_vec3(k.value) - target_at(anim, k.time));
  for (std::size_t i = 0; i < offsets.size(); ++i)
    if (offsets[i] == glm::dvec3(0.0))
      throw InputError(anim.source, track.keys[i].location + ".value", "camera.eye equals camera.target");
  const glm::dvec3 pole = base_vec3(anim, "up", glm::dvec3(0, 1, 0));
  const glm::dvec3 eye = target_at(anim, t) + orbit_offset(key_times(track), offsets, pole, track.interpolation, t);
  return {eye.x, eye.y, eye.z};
}

json to_json(const Track& track, const std::vector<double>& value) {
  json out = json::array();
  for (double v : value) {
    if (track.integer)
      out.push_back(static_cast<std::int64_t>(std::llround(v)));
    else
      out.push_back(v);
  }
  return track.array || track.key == k_focus_key ? out : out.front();
}

json scene_json_at(const Animation& anim, double t, bool with_focus) {
  json doc = anim.base_scene;
  for (const Track& track : anim.tracks) {
    if (track.key == k_focus_key && !with_focus) continue;
    const std::vector<double> value = track.key == "camera.eye" ? eye_at(anim, track, t) : evaluate(track, t);
    set_scene_key(doc, track.key, to_json(track, value), anim.source);
  }
  return doc;
}

Scene read_scene(const Animation& anim, const json& doc, const std::string& where) {
  try {
    return parse_scene(doc, anim.source, anim.base_dir);
  } catch (const InputError& e) {
    throw InputError(anim.source, where, fmt::format("{}: {}", e.location(), e.message()));
  }
}

// Runs `work` (a pick on the key's scene); an error of the scene's settings (the slice limit)
// names the key too, keeping its kind (ResourceLimitError: exit code 3).
template <class Work> auto naming_the_key(const Animation& anim, const std::string& where, Work&& work) {
  try {
    return work();
  } catch (const ResourceLimitError& e) {
    throw ResourceLimitError(anim.source, where, e.what());
  } catch (const InputError& e) {
    throw InputError(anim.source, where, e.what());
  }
}

bool has_camera_track(const Animation& anim) {
  for (const Track& t : anim.tracks)
    if (t.key.starts_with("camera.")) return true;
  return false;
}

} // namespace

glm::dvec2 scale_pixel(glm::dvec2 pixel, glm::dvec2 from_size, glm::dvec2 to_size) {
  // pixel (x, y)'s ray passes through the continuous image point (x + 0.5, y + 0.5)
  // (View::pixel_dir); that point keeps its fraction of the image width and height
  return (pixel + 0.5) * (to_size / from_size) - 0.5;
}

void resolve_animation(Animation& anim, const VolumeProvider& volume_of) {
  const json* camera = anim.base_scene.contains("camera") ? &anim.base_scene["camera"] : nullptr;
  if (has_camera_track(anim) && camera && camera->is_object() && camera->contains("view") &&
      !(*camera)["view"].is_null()) {
    // the fit of the base scene alone: a camera track would replace its view
    const Scene scene = read_scene(anim, anim.base_scene, "scene.camera.view");
    const Camera fitted = resolve_camera(scene, volume_of(scene));
    set_scene_key(anim.base_scene, "camera.eye", json::array({fitted.eye.x, fitted.eye.y, fitted.eye.z}), anim.source);
    set_scene_key(anim.base_scene, "camera.target", json::array({fitted.target.x, fitted.target.y, fitted.target.z}),
                  anim.source);
    set_scene_key(anim.base_scene, "camera.up", json::array({fitted.up.x, fitted.up.y, fitted.up.z}), anim.source);
  }
  for (Track& track : anim.tracks) {
    if (track.key != k_focus_key) continue;
    for (Keyframe& key : track.keys) {
      if (key.focus.kind == FocusTarget::Kind::point) continue;
      const Scene scene = read_scene(anim, scene_json_at(anim, key.time, false), key.location);
      const glm::dvec2 size(scene.render.width, scene.render.height);
      const std::string where = key.location + ".value";
      // the key's pixel as written (in the base image), and where it lies in this scene's image
      glm::dvec2 named = size / 2.0, pixel = named;
      if (key.focus.kind == FocusTarget::Kind::pixel) {
        const glm::dvec2 base = anim.key_image_size.x > 0.0 ? anim.key_image_size : size;
        named = key.focus.pixel;
        if (named.x >= base.x || named.y >= base.y)
          throw InputError(
              anim.source, where,
              fmt::format("pixel {},{} is outside the base scene's {}x{} image", named.x, named.y, base.x, base.y));
        pixel = scale_pixel(named, base, size);
      }
      const Volume& volume = volume_of(scene);
      const auto hit = naming_the_key(anim, where, [&] { return pick_focus(scene, volume, pixel.x, pixel.y); });
      if (!hit)
        throw InputError(anim.source, where,
                         fmt::format("the ray of pixel {},{} at t = {} s never reaches opacity 0.5: nothing to "
                                     "focus on",
                                     named.x, named.y, key.time));
      key.focus.point = *hit;
      key.value = {hit->x, hit->y, hit->z};
      key.focus.kind = FocusTarget::Kind::point;
    }
  }
}

json frame_scene_json(const Animation& anim, double t) {
  for (const Track& track : anim.tracks)
    for (const Keyframe& key : track.keys) FOCAL_CHECK(key.focus.kind == FocusTarget::Kind::point);
  return scene_json_at(anim, t, true);
}

Scene frame_scene(const Animation& anim, int frame) {
  return read_scene(anim, frame_scene_json(anim, anim.time_of(frame)), fmt::format("frame {}", frame));
}

} // namespace focal

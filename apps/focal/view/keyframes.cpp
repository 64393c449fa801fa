#include "keyframes.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <focal/core/check.h>
#include <focal/io/scene_file.h>

namespace focal::view {

namespace {

using nlohmann::json;

json vec3(glm::dvec3 v) { return json::array({v.x, v.y, v.z}); }

} // namespace

void insert_keyframe(std::vector<ViewerKeyframe>& keys, const ViewerKeyframe& key) {
  const auto same = std::find_if(keys.begin(), keys.end(),
                                 [&](const ViewerKeyframe& k) { return std::abs(k.time - key.time) < 1e-3; });
  if (same != keys.end()) {
    *same = key;
    return;
  }
  keys.insert(std::upper_bound(keys.begin(), keys.end(), key,
                               [](const ViewerKeyframe& a, const ViewerKeyframe& b) { return a.time < b.time; }),
              key);
}

json keyframes_to_animation(const Scene& base, const std::vector<ViewerKeyframe>& keys, double fps, bool time_series) {
  FOCAL_CHECK(!keys.empty());
  Scene scene = base;
  scene.camera_fit.reset();
  if (!scene.volume.demo && !scene.volume.path.empty())
    scene.volume.path = std::filesystem::absolute(scene.volume.path).lexically_normal().string();
  const std::string camera_mode = keys.size() >= 3 ? "catmull_rom" : "smooth";
  const auto track = [&](const char* key, const std::string& mode, auto value_of) {
    json values = json::array();
    for (const ViewerKeyframe& k : keys) values.push_back({{"time", k.time}, {"value", value_of(k)}});
    return json{{"key", key}, {"interpolation", mode}, {"keys", values}};
  };
  json tracks = json::array({
      track("camera.eye", camera_mode, [](const ViewerKeyframe& k) { return vec3(k.camera.eye); }),
      track("camera.target", camera_mode, [](const ViewerKeyframe& k) { return vec3(k.camera.target); }),
      track("camera.up", camera_mode, [](const ViewerKeyframe& k) { return vec3(k.camera.up); }),
      track("dof.focus", "smooth", [](const ViewerKeyframe& k) { return vec3(k.focus); }),
  });
  if (!scene.dof.f_number) // the aperture as R (an f-number scene keeps its lens)
    tracks.push_back(
        track("dof.R", "smooth", [](const ViewerKeyframe& k) { return json(static_cast<double>(k.rate)); }));
  if (time_series)
    tracks.push_back(track("volume.frame", "linear", [](const ViewerKeyframe& k) { return json(k.frame); }));
  return {{"scene", scene_to_json(scene)}, {"fps", fps}, {"duration", keys.back().time}, {"tracks", tracks}};
}

} // namespace focal::view

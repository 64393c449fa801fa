// scene_to_json: Scene → JSON through the table of scene keys (scene/scene_keys.h): every
// key that is set, except side-2 keys of an exclusive group whose side 1 is set and keys the
// table writes only when they differ from the default; so parse_scene(scene_to_json(s)) == s
// and overrides find the keys they change. The structured keys are written here by name.
#include <charconv>
#include <string>

#include <focal/io/scene_file.h>

#include <nlohmann/json.hpp>

namespace focal {

namespace {

using nlohmann::json;

/// A float as the shortest decimal that reads back as the same float (0.2f → 0.2, not
/// 0.20000000298023224), so saved files stay readable and round-trip exactly.
json float_json(float f) {
  char buf[64];
  const auto end = std::to_chars(buf, buf + sizeof buf, f).ptr;
  double d = 0.0;
  std::from_chars(buf, end, d);
  return static_cast<float>(d) == f ? d : static_cast<double>(f);
}

json color_json(glm::vec3 c) { return json::array({float_json(c.r), float_json(c.g), float_json(c.b)}); }
json dvec_json(glm::dvec3 v) { return json::array({v.x, v.y, v.z}); }
json dvec_json(glm::dvec2 v) { return json::array({v.x, v.y}); }
template <class E> json enum_json(E e) { return std::string(to_string(e)); }

json value_json(const SceneKey& key, const KeyValue& value) {
  struct Visitor {
    const SceneKey& key;
    json operator()(std::monostate) const { return nullptr; }
    json operator()(bool b) const { return b; }
    json operator()(std::int64_t i) const { return i; }
    json operator()(std::uint64_t u) const { return u; }
    json operator()(double d) const { return key.type == KeyType::number32 ? float_json(float(d)) : json(d); }
    json operator()(const std::string& s) const { return s; }
    json operator()(glm::dvec3 v) const { return dvec_json(v); }
    json operator()(glm::dvec4 c) const {
      return json::array(
          {float_json(float(c.r)), float_json(float(c.g)), float_json(float(c.b)), float_json(float(c.a))});
    }
  };
  return std::visit(Visitor{key}, value);
}

json points_json(const TransferFunction& tf) {
  json points = json::array();
  for (const auto& p : tf.tf1d.points)
    points.push_back({{"value", p.value}, {"color", color_json(glm::vec3(p.rgba))}, {"alpha", float_json(p.rgba.a)}});
  return points;
}

json primitives_json(const TransferFunction& tf) {
  json prims = json::array();
  for (const auto& p : tf.tf2d.primitives)
    prims.push_back({{"shape", enum_json(p.shape)},
                     {"center", dvec_json(p.center)},
                     {"half_size", dvec_json(p.half_size)},
                     {"color", color_json(glm::vec3(p.rgba))},
                     {"alpha", float_json(p.rgba.a)}});
  return prims;
}

/// The structured keys that are set: the TF's lists and the three-point focal plane.
json structured_json(const SceneKey& key, const Scene& scene) {
  if (key.path == "transfer_function.points") return points_json(scene.transfer_function);
  if (key.path == "transfer_function.primitives") return primitives_json(scene.transfer_function);
  if (key.path == "dof.focal_plane") {
    json out = json::array();
    for (const glm::dvec3& p : *scene.dof.focal_plane) out.push_back(dvec_json(p));
    return out;
  }
  return nullptr; // a reading directive (paraview_preset): never written
}

bool excluded(const SceneKey& key, const Scene& scene, const SceneKeys& keys) {
  if (key.exclusive_side != 2) return false;
  for (const SceneKey* first : keys.excluded_by(key))
    if (!std::holds_alternative<std::monostate>(first->get(scene))) return true;
  return false;
}

} // namespace

nlohmann::json scene_to_json(const Scene& scene, const SceneKeys& keys) {
  const Scene defaults;
  json out = json::object();
  for (const SceneKey& key : keys.rows()) {
    const KeyValue value = key.get(scene);
    if (std::holds_alternative<std::monostate>(value) || excluded(key, scene, keys)) continue;
    if (key.write == WriteRule::unless_default && value == key.get(defaults)) continue;
    json j = key.type == KeyType::structured ? structured_json(key, scene) : value_json(key, value);
    if (!j.is_null()) out[std::string(key.section())][std::string(key.name())] = std::move(j);
  }
  return out;
}

} // namespace focal

// parse_scene: JSON → Scene through the table of scene keys (scene/scene_keys.h): each
// section's allowed keys, exclusive groups, types and ranges come from the table's rows; the
// structured keys (TF lists, presets, the three-point focal plane) and the rules that tie
// keys of a section together are read here (docs/scene-format.md).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <focal/core/check.h>
#include <focal/core/error.h>
#include <focal/io/json_fields.h>
#include <focal/io/json_scene_schema.h>
#include <focal/io/scene_file.h>
#include <focal/scene/scene_keys.h>

namespace focal {

namespace {

using detail::JsonObject;
using detail::JsonPath;
using detail::NumberRange;
using nlohmann::json;

constexpr int k_int_max = std::numeric_limits<int>::max();

/// Rejects a section that sets keys from both sides of an exclusive group.
void check_exclusive(const JsonObject& obj, const std::vector<const SceneKey*>& rows, const SceneKeys& keys) {
  for (const SceneKey* first : rows) {
    if (first->exclusive_side != 1 || !obj.has(first->name())) continue;
    for (const SceneKey* other : keys.excluded_by(*first))
      if (obj.has(other->name()))
        obj.at(other->name()).fail(fmt::format("not allowed together with {}", obj.at(first->name()).path));
  }
}

std::string resolve_path(const std::string& path, const std::string& base_dir) {
  const std::filesystem::path p(path);
  if (base_dir.empty() || p.is_absolute()) return path;
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

/// A value of `key`'s type from JSON: type errors and ranges name `at`.
KeyValue read_value(const SceneKey& key, const json& v, const JsonPath& at, const std::string& base_dir) {
  const auto int_bound = [](double b, std::int64_t fallback) {
    return std::isfinite(b) ? static_cast<std::int64_t>(b) : fallback;
  };
  switch (key.type) {
  case KeyType::boolean: return detail::json_to_bool(v, at);
  case KeyType::integer:
    return detail::json_to_int(v, at, int_bound(key.range.min, -k_int_max), int_bound(key.range.max, k_int_max));
  case KeyType::seed: return detail::json_to_uint64(v, at);
  case KeyType::number:
  case KeyType::number32: return detail::json_to_double(v, at, key.range);
  case KeyType::choice:
    if (!v.is_string() || std::find(key.choices.begin(), key.choices.end(), v.get<std::string>()) == key.choices.end())
      at.fail(fmt::format("expected one of {}, got {}", fmt::join(key.choices, ", "), detail::describe_json(v)));
    return v.get<std::string>();
  case KeyType::text: return detail::json_to_string(v, at);
  case KeyType::file: {
    const std::string path = detail::json_to_string(v, at);
    if (path.empty()) at.fail("must not be empty");
    return resolve_path(path, base_dir);
  }
  case KeyType::vec3: {
    const KeyValue value = detail::json_to_dvec3(v, at);
    if (key.check)
      if (const std::string why = key.check(value); !why.empty()) at.fail(why);
    return value;
  }
  case KeyType::rgba: return glm::dvec4(detail::json_to_color(v, at, true));
  case KeyType::structured: break;
  }
  FOCAL_CHECK(false); // structured keys are read by name
  return {};
}

TfPoint parse_tf_point(const json& j, const JsonPath& at) {
  const JsonObject obj(j, at, {"value", "color", "alpha"});
  TfPoint p;
  p.value = detail::json_to_double(obj.require("value"), obj.at("value"));
  const glm::vec4 c = obj.get("color", glm::vec4(1.0f),
                              [](const json& v, const JsonPath& a) { return detail::json_to_color(v, a, false); });
  p.rgba = glm::vec4(glm::vec3(c), obj.get_float("alpha", 1.0f, NumberRange::unit()));
  return p;
}

Tf2DPrimitive parse_tf_primitive(const json& j, const JsonPath& at) {
  const JsonObject obj(j, at, {"shape", "center", "half_size", "color", "alpha"});
  Tf2DPrimitive p;
  p.shape = obj.get_enum("shape", Tf2DShape::box);
  p.center = detail::json_to_dvec2(obj.require("center"), obj.at("center"));
  p.half_size = detail::json_to_dvec2(obj.require("half_size"), obj.at("half_size"), NumberRange::above(0.0));
  const glm::vec4 c = obj.get("color", glm::vec4(1.0f),
                              [](const json& v, const JsonPath& a) { return detail::json_to_color(v, a, false); });
  p.rgba = glm::vec4(glm::vec3(c), obj.get_float("alpha", 1.0f, NumberRange::unit()));
  return p;
}

template <class T, class F>
std::vector<T> parse_list(const JsonObject& obj, std::string_view key, std::size_t max_count, F&& parse_item) {
  std::vector<T> out;
  if (const auto* v = obj.find(key)) {
    detail::json_expect_array(*v, obj.at(key));
    if (v->size() > max_count)
      throw ResourceLimitError(obj.at(key).source, obj.at(key).path,
                               fmt::format("{} entries, more than the limit of {}", v->size(), max_count));
    for (std::size_t i = 0; i < v->size(); ++i) out.push_back(parse_item((*v)[i], obj.at(key).index(i)));
  }
  return out;
}

/// The preset's points, with their x positions mapped from the preset's span to `range`.
std::vector<TfPoint> preset_points(const JsonObject& obj, const std::string& base_dir) {
  const std::string path = resolve_path(obj.get_string("paraview_preset", {}), base_dir);
  auto points = import_paraview_preset(path, obj.get_string("preset_name", {})).tf1d.points;
  if (const auto* r = obj.find("preset_range")) {
    const glm::dvec2 range = detail::json_to_dvec2(*r, obj.at("preset_range"));
    if (!(range.x < range.y)) obj.at("preset_range").fail("expected [min, max] with min < max");
    const double lo = points.front().value, span = points.back().value - lo;
    for (auto& p : points) p.value = range.x + (span > 0.0 ? (p.value - lo) / span : 0.0) * (range.y - range.x);
  }
  return points;
}

/// The transfer function's structured keys: the lists, or a preset's points.
void read_tf_lists(const JsonObject& obj, TransferFunction& tf, const std::string& base_dir) {
  if (obj.has("paraview_preset")) {
    if (tf.kind != TfKind::one_d) obj.at("paraview_preset").fail("needs type \"1d\"");
    tf.tf1d.points = preset_points(obj, base_dir);
  } else if (obj.has("preset_name") || obj.has("preset_range")) {
    obj.at(obj.has("preset_name") ? "preset_name" : "preset_range").fail("needs paraview_preset");
  }
  if (obj.has("points")) tf.tf1d.points = parse_list<TfPoint>(obj, "points", detail::k_max_tf_points, parse_tf_point);
  std::stable_sort(tf.tf1d.points.begin(), tf.tf1d.points.end(),
                   [](const TfPoint& a, const TfPoint& b) { return a.value < b.value; });
  tf.tf2d.primitives = parse_list<Tf2DPrimitive>(obj, "primitives", detail::k_max_tf_primitives, parse_tf_primitive);
  // Both lists are kept (the type picks one), but a list without its type is a mistake
  // (an empty one is not: it is what the writer gives the unused list of a new scene).
  const bool is_1d = tf.kind == TfKind::one_d;
  const auto listed = [&](std::string_view key) { return obj.has(key) && !obj.find(key)->empty(); };
  if (listed(is_1d ? "primitives" : "points") && !obj.has(is_1d ? "points" : "primitives") &&
      !obj.has("paraview_preset"))
    obj.at(is_1d ? "primitives" : "points").fail(fmt::format("needs type \"{}\"", is_1d ? "2d" : "1d"));
}

/// A camera that names no position is fitted to the volume (docs/scene-format.md); an
/// explicit one must look somewhere.
void finish_camera(const JsonObject& obj, Scene& scene) {
  if (obj.has("view")) return;
  if (!obj.has("eye") && !obj.has("target") && !obj.has("up")) {
    scene.camera_fit = NamedView::anterior;
    return;
  }
  const Camera& c = scene.camera;
  const glm::dvec3 dir = c.target - c.eye;
  if (glm::length(dir) == 0.0) obj.at("target").fail("must differ from camera.eye");
  const double up_len = glm::length(c.up);
  if (up_len == 0.0 || glm::length(glm::cross(c.up / up_len, glm::normalize(dir))) < 1e-6)
    obj.at("up").fail("must not be parallel to the view direction (target - eye)");
}

void read_focal_plane(const JsonObject& obj, DofSettings& d) {
  const auto* v = obj.find("focal_plane");
  if (!v) return;
  const JsonPath& path = obj.at("focal_plane");
  detail::json_expect_array(*v, path);
  if (v->size() != 3) path.fail(fmt::format("expected three points [[x, y, z], …], got {} entries", v->size()));
  std::array<glm::dvec3, 3> points;
  for (std::size_t i = 0; i < 3; ++i) points[i] = detail::json_to_dvec3((*v)[i], path.index(i));
  d.focal_plane = points;
}

// render.renderer names the renderer: one of the registry's (backends/make_renderer.cpp), which
// make_renderer checks; the reader (below the backends) keeps the name as given. The one place
// the older spelling is still read: files written before the renderer was one name said
// "backend": "cpu" | "gl" with "renderer": "slice" | "reference", which map to "cpu" | "gl" |
// "reference" here. Everywhere else (the command line, Python, viewer scripts) it is an error.
std::string parse_renderer_name(const JsonObject& obj, const std::string& fallback) {
  std::string name = obj.get_string("renderer", "");
  std::string backend;
  if (obj.has("backend")) {
    backend = obj.get_string("backend", "");
    if (backend != "cpu" && backend != "gl")
      obj.at("backend").fail("expected one of cpu, gl, got \"" + backend + "\" (or give render.renderer alone)");
  }
  if (name.empty() || name == "slice") return !backend.empty() ? backend : name.empty() ? fallback : "cpu";
  if (!backend.empty() && backend != name && !(name == "reference" && backend == "cpu"))
    obj.at("backend").fail(name == "reference"
                               ? "the reference renderer runs on the CPU only (give render.renderer alone)"
                               : "conflicts with render.renderer \"" + name + "\" (give render.renderer alone)");
  return name;
}

/// The keys of one section: the table's rows (and, in render, the legacy "backend").
std::vector<std::string_view> allowed_keys(const std::vector<const SceneKey*>& rows, std::string_view section) {
  std::vector<std::string_view> names;
  for (const SceneKey* k : rows) names.push_back(k->name());
  if (section == "render") names.emplace_back("backend");
  return names;
}

void parse_section(const json& j, const JsonPath& at, std::string_view section, Scene& scene, const SceneKeys& keys,
                   const std::string& base_dir) {
  const auto rows = keys.section(section);
  const JsonObject obj(j, at, allowed_keys(rows, section));
  check_exclusive(obj, rows, keys);
  for (const SceneKey* k : rows)
    if (k->type != KeyType::structured && obj.has(k->name()))
      k->set(scene, read_value(*k, *obj.find(k->name()), obj.at(k->name()), base_dir));
  if (section == "volume") {
    if (!scene.volume.demo && scene.volume.path.empty()) at.fail("expected \"path\" or \"demo\": true");
  } else if (section == "transfer_function") {
    read_tf_lists(obj, scene.transfer_function, base_dir);
  } else if (section == "camera") {
    finish_camera(obj, scene);
  } else if (section == "dof") {
    read_focal_plane(obj, scene.dof);
  } else if (section == "render") {
    scene.render.renderer = parse_renderer_name(obj, RenderSettings{}.renderer);
  }
}

} // namespace

Scene parse_scene(const json& doc, const std::string& source, const std::string& base_dir, const SceneKeys& keys) {
  const auto sections = keys.sections();
  const JsonObject root(doc, JsonPath{source, {}}, std::vector<std::string_view>(sections.begin(), sections.end()));
  Scene scene;
  scene.camera_fit = NamedView::anterior; // no camera section: fitted (docs/scene-format.md)
  for (const std::string& section : sections) {
    if (section == "camera" && root.has("camera")) scene.camera_fit.reset();
    if (const auto* v = root.find(section)) parse_section(*v, root.at(section), section, scene, keys, base_dir);
  }
  return scene;
}

} // namespace focal

// parse_scene: JSON → Scene, one function per section; every key, default and range is
// documented in docs/scene-format.md.
#include <algorithm>
#include <filesystem>
#include <limits>

#include <fmt/format.h>
#include <glm/geometric.hpp>

#include <focal/core/error.h>
#include <focal/io/json_fields.h>
#include <focal/io/json_scene_schema.h>
#include <focal/io/scene_file.h>

namespace focal {

namespace {

using detail::JsonObject;
using detail::JsonPath;
using detail::NumberRange;
using nlohmann::json;

constexpr int k_int_max = std::numeric_limits<int>::max();

/// Rejects a section that sets keys from both sides of an exclusive pair (json_scene_schema.h).
void check_exclusive(const JsonObject& obj, std::string_view section) {
  for (const auto& group : detail::k_exclusive_scene_keys) {
    if (group.section != section) continue;
    const auto first = std::find_if(group.first.begin(), group.first.end(),
                                    [&](std::string_view k) { return !k.empty() && obj.has(k); });
    if (first == group.first.end()) continue;
    for (auto k : group.second)
      if (!k.empty() && obj.has(k)) obj.at(k).fail(fmt::format("not allowed together with {}", obj.at(*first).path));
  }
}

std::string resolve_path(const std::string& path, const std::string& base_dir) {
  const std::filesystem::path p(path);
  if (base_dir.empty() || p.is_absolute()) return path;
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

VolumeSource parse_volume(const json& j, const JsonPath& at, const std::string& base_dir) {
  const JsonObject obj(j, at, {"path", "frame", "demo"});
  check_exclusive(obj, "volume");
  VolumeSource v;
  v.demo = obj.get_bool("demo", false);
  if (obj.has("path")) {
    v.path = obj.get_string("path", {});
    if (v.path.empty()) obj.at("path").fail("must not be empty");
    v.path = resolve_path(v.path, base_dir);
  }
  v.frame = obj.get_int("frame", 0, 0, k_int_max);
  if (!v.demo && v.path.empty()) at.fail("expected \"path\" or \"demo\": true");
  return v;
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

TransferFunction parse_transfer_function(const json& j, const JsonPath& at, const std::string& base_dir) {
  const JsonObject obj(j, at,
                       {"type", "points", "primitives", "reference_length", "opacity_scale", "paraview_preset",
                        "preset_name", "preset_range"});
  check_exclusive(obj, "transfer_function");
  TransferFunction tf;
  tf.kind = obj.get_enum("type", TfKind::one_d);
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
  // Both lists are kept (the type picks one), but a list without its type is a mistake.
  const bool is_1d = tf.kind == TfKind::one_d;
  if (obj.has(is_1d ? "primitives" : "points") && !obj.has(is_1d ? "points" : "primitives") &&
      !obj.has("paraview_preset"))
    obj.at(is_1d ? "primitives" : "points").fail(fmt::format("needs type \"{}\"", is_1d ? "2d" : "1d"));
  if (obj.has("reference_length"))
    tf.reference_length = obj.get_double("reference_length", 0.0, NumberRange::above(0.0));
  tf.opacity_scale = obj.get_double("opacity_scale", 1.0, NumberRange::at_least(0.0));
  return tf;
}

ShadingSettings parse_shading(const json& j, const JsonPath& at) {
  const JsonObject obj(j, at, {"model", "ambient", "diffuse", "specular", "shininess", "gradients"});
  ShadingSettings s;
  s.model = obj.get_enum("model", s.model);
  s.ambient = obj.get_float("ambient", s.ambient, NumberRange::at_least(0.0));
  s.diffuse = obj.get_float("diffuse", s.diffuse, NumberRange::at_least(0.0));
  s.specular = obj.get_float("specular", s.specular, NumberRange::at_least(0.0));
  s.shininess = obj.get_float("shininess", s.shininess, NumberRange::at_least(0.0));
  s.gradients = obj.get_enum("gradients", s.gradients);
  return s;
}

void parse_camera(const json& j, const JsonPath& at, Scene& scene) {
  const JsonObject obj(j, at, {"eye", "target", "up", "fov_y", "view", "shift_x", "shift_y"});
  check_exclusive(obj, "camera");
  Camera& c = scene.camera;
  c.fov_y = obj.get_double("fov_y", c.fov_y, NumberRange::open(0.0, 180.0));
  c.shift_x = obj.get_double("shift_x", c.shift_x, NumberRange::closed(-k_max_shift, k_max_shift));
  c.shift_y = obj.get_double("shift_y", c.shift_y, NumberRange::closed(-k_max_shift, k_max_shift));
  if (obj.has("view") || (!obj.has("eye") && !obj.has("target") && !obj.has("up"))) {
    // a camera that names no position is fitted to the volume (docs/scene-format.md)
    scene.camera_fit = obj.get_enum("view", NamedView::anterior);
    return;
  }
  c.eye = obj.get("eye", c.eye, detail::json_to_dvec3);
  c.target = obj.get("target", c.target, detail::json_to_dvec3);
  c.up = obj.get("up", c.up, detail::json_to_dvec3);
  const glm::dvec3 dir = c.target - c.eye;
  if (glm::length(dir) == 0.0) obj.at("target").fail("must differ from camera.eye");
  const double up_len = glm::length(c.up);
  if (up_len == 0.0 || glm::length(glm::cross(c.up / up_len, glm::normalize(dir))) < 1e-6)
    obj.at("up").fail("must not be parallel to the view direction (target - eye)");
}

DofSettings parse_dof(const json& j, const JsonPath& at) {
  const JsonObject obj(j, at,
                       {"enabled", "mode", "focus", "R", "f_number", "focal_length", "world_unit_mm", "grid", "tilt_x",
                        "tilt_y", "focal_plane", "axial_ca", "lateral_ca", "aperture"});
  check_exclusive(obj, "dof");
  DofSettings d;
  d.enabled = obj.get_bool("enabled", d.enabled);
  d.mode = obj.get_enum("mode", d.mode);
  if (const auto* f = obj.find("focus")) d.focus = detail::json_to_dvec3(*f, obj.at("focus"));
  d.rate = obj.get_double("R", d.rate, NumberRange::at_least(0.0));
  if (obj.has("f_number")) d.f_number = obj.get_double("f_number", 0.0, NumberRange::above(0.0));
  if (obj.has("focal_length")) d.focal_length = obj.get_double("focal_length", 0.0, NumberRange::above(0.0));
  d.world_unit_mm = obj.get_double("world_unit_mm", d.world_unit_mm, NumberRange::above(0.0));
  d.grid = obj.get_int("grid", d.grid, 1, k_max_grid);
  d.tilt_x = obj.get_double("tilt_x", d.tilt_x, NumberRange::open(-90.0, 90.0));
  d.tilt_y = obj.get_double("tilt_y", d.tilt_y, NumberRange::open(-90.0, 90.0));
  if (const auto* v = obj.find("focal_plane")) {
    const JsonPath& path = obj.at("focal_plane");
    detail::json_expect_array(*v, path);
    if (v->size() != 3) path.fail(fmt::format("expected three points [[x, y, z], …], got {} entries", v->size()));
    std::array<glm::dvec3, 3> points;
    for (std::size_t i = 0; i < 3; ++i) points[i] = detail::json_to_dvec3((*v)[i], path.index(i));
    d.focal_plane = points;
  }
  d.axial_ca = obj.get_double("axial_ca", d.axial_ca, NumberRange::closed(-k_max_axial_ca, k_max_axial_ca));
  d.lateral_ca = obj.get_double("lateral_ca", d.lateral_ca, NumberRange::closed(-k_max_lateral_ca, k_max_lateral_ca));
  d.aperture = obj.get_enum("aperture", d.aperture);
  return d;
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

RenderSettings parse_render(const json& j, const JsonPath& at) {
  const JsonObject obj(j, at,
                       {"width", "height", "slice_distance", "background", "backend", "renderer", "lens_samples",
                        "lens_noise", "seed", "tonemap", "exposure"});
  RenderSettings r;
  r.width = obj.get_int("width", r.width, 1, k_max_image_size);
  r.height = obj.get_int("height", r.height, 1, k_max_image_size);
  r.slice_distance = obj.get_double("slice_distance", r.slice_distance, NumberRange::at_least(0.0));
  r.background = obj.get("background", r.background,
                         [](const json& v, const JsonPath& a) { return detail::json_to_color(v, a, true); });
  r.renderer = parse_renderer_name(obj, r.renderer);
  r.lens_samples = obj.get_int("lens_samples", r.lens_samples, 1, k_int_max);
  r.lens_noise = obj.get_double("lens_noise", r.lens_noise, NumberRange::at_least(0.0));
  r.seed = obj.get("seed", r.seed, detail::json_to_uint64);
  r.tonemap = obj.get_enum("tonemap", r.tonemap);
  r.exposure = obj.get_float("exposure", r.exposure, NumberRange::above(0.0));
  return r;
}

} // namespace

Scene parse_scene(const json& doc, const std::string& source, const std::string& base_dir) {
  const JsonObject root(doc, JsonPath{source, {}},
                        {"volume", "transfer_function", "shading", "camera", "dof", "render"});
  Scene scene;
  if (const auto* v = root.find("volume")) scene.volume = parse_volume(*v, root.at("volume"), base_dir);
  if (const auto* v = root.find("transfer_function"))
    scene.transfer_function = parse_transfer_function(*v, root.at("transfer_function"), base_dir);
  if (const auto* v = root.find("shading")) scene.shading = parse_shading(*v, root.at("shading"));
  if (const auto* v = root.find("camera"))
    parse_camera(*v, root.at("camera"), scene);
  else
    scene.camera_fit = NamedView::anterior;
  if (const auto* v = root.find("dof")) scene.dof = parse_dof(*v, root.at("dof"));
  if (const auto* v = root.find("render")) scene.render = parse_render(*v, root.at("render"));
  return scene;
}

} // namespace focal

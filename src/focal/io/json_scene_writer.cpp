// scene_to_json: Scene → JSON, every key written, so parse_scene(scene_to_json(s)) == s and
// overrides find the keys they change.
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

json volume_json(const VolumeSource& v) {
  if (v.demo) return {{"demo", true}};
  return {{"path", v.path}, {"frame", v.frame}};
}

json transfer_function_json(const TransferFunction& tf) {
  json out = {{"type", enum_json(tf.kind)}};
  if (tf.kind == TfKind::one_d || !tf.tf1d.points.empty()) {
    json points = json::array();
    for (const auto& p : tf.tf1d.points)
      points.push_back({{"value", p.value}, {"color", color_json(glm::vec3(p.rgba))}, {"alpha", float_json(p.rgba.a)}});
    out["points"] = std::move(points);
  }
  if (tf.kind == TfKind::two_d || !tf.tf2d.primitives.empty()) {
    json prims = json::array();
    for (const auto& p : tf.tf2d.primitives)
      prims.push_back({{"shape", enum_json(p.shape)},
                       {"center", dvec_json(p.center)},
                       {"half_size", dvec_json(p.half_size)},
                       {"color", color_json(glm::vec3(p.rgba))},
                       {"alpha", float_json(p.rgba.a)}});
    out["primitives"] = std::move(prims);
  }
  if (tf.reference_length) out["reference_length"] = *tf.reference_length;
  if (tf.opacity_scale != 1.0) out["opacity_scale"] = tf.opacity_scale;
  return out;
}

json shading_json(const ShadingSettings& s) {
  return {{"model", enum_json(s.model)},          {"ambient", float_json(s.ambient)},
          {"diffuse", float_json(s.diffuse)},     {"specular", float_json(s.specular)},
          {"shininess", float_json(s.shininess)}, {"gradients", enum_json(s.gradients)}};
}

json camera_json(const Scene& scene) {
  const Camera& c = scene.camera;
  json out = scene.camera_fit ? json{{"view", enum_json(*scene.camera_fit)}, {"fov_y", c.fov_y}}
                              : json{{"eye", dvec_json(c.eye)},
                                     {"target", dvec_json(c.target)},
                                     {"up", dvec_json(c.up)},
                                     {"fov_y", c.fov_y}};
  if (c.shift_x != 0.0) out["shift_x"] = c.shift_x;
  if (c.shift_y != 0.0) out["shift_y"] = c.shift_y;
  return out;
}

json dof_json(const DofSettings& d) {
  json out = {{"enabled", d.enabled}, {"mode", enum_json(d.mode)}, {"grid", d.grid}};
  if (d.f_number)
    out["f_number"] = *d.f_number; // R follows from it
  else
    out["R"] = d.rate;
  if (d.focal_length) out["focal_length"] = *d.focal_length;
  if (d.world_unit_mm != 1.0) out["world_unit_mm"] = d.world_unit_mm;
  if (d.focal_plane) {
    out["focal_plane"] = json::array();
    for (const glm::dvec3& p : *d.focal_plane) out["focal_plane"].push_back(dvec_json(p));
  } else {
    if (d.focus) out["focus"] = dvec_json(*d.focus);
    if (d.tilt_x != 0.0) out["tilt_x"] = d.tilt_x;
    if (d.tilt_y != 0.0) out["tilt_y"] = d.tilt_y;
  }
  if (d.axial_ca != 0.0) out["axial_ca"] = d.axial_ca;
  if (d.lateral_ca != 0.0) out["lateral_ca"] = d.lateral_ca;
  if (d.aperture != Aperture::disk) out["aperture"] = enum_json(d.aperture);
  return out;
}

json render_json(const RenderSettings& r) {
  const auto& bg = r.background;
  return {{"width", r.width},
          {"height", r.height},
          {"slice_distance", r.slice_distance},
          {"background", json::array({float_json(bg.r), float_json(bg.g), float_json(bg.b), float_json(bg.a)})},
          {"renderer", r.renderer},
          {"lens_samples", r.lens_samples},
          {"lens_noise", r.lens_noise},
          {"seed", r.seed},
          {"tonemap", enum_json(r.tonemap)},
          {"exposure", float_json(r.exposure)}};
}

} // namespace

nlohmann::json scene_to_json(const Scene& scene) {
  json out = {{"transfer_function", transfer_function_json(scene.transfer_function)},
              {"shading", shading_json(scene.shading)},
              {"camera", camera_json(scene)},
              {"dof", dof_json(scene.dof)},
              {"render", render_json(scene.render)}};
  // A scene without a volume (given on the command line instead) has no volume section.
  if (scene.volume.demo || !scene.volume.path.empty()) out["volume"] = volume_json(scene.volume);
  return out;
}

} // namespace focal

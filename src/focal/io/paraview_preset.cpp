// ParaView colour-map / opacity presets (the JSON written by ParaView's "Export preset"):
// an array of objects with "Name", "RGBPoints" [x, r, g, b, …] and optionally "Points"
// [x, opacity, midpoint, sharpness, …]. Other keys (ColorSpace, NanColor, …) are ignored:
// this is a foreign format, not ours, so unknown keys are not errors here.
#include <algorithm>

#include <fmt/format.h>

#include <focal/core/error.h>
#include <focal/io/json_document.h>
#include <focal/io/json_fields.h>
#include <focal/io/json_scene_schema.h>
#include <focal/io/scene_file.h>

namespace focal {

namespace {

using detail::JsonPath;
using detail::NumberRange;
using nlohmann::json;

/// A flat list of `stride`-tuples: "RGBPoints" or "Points".
std::vector<std::vector<double>> read_tuples(const json& v, const JsonPath& at, std::size_t stride,
                                             NumberRange value_range) {
  detail::json_expect_array(v, at);
  if (v.empty() || v.size() % stride != 0)
    at.fail(fmt::format("expected a non-empty list of {}-tuples, got {} numbers", stride, v.size()));
  if (v.size() / stride > detail::k_max_tf_points)
    throw ResourceLimitError(
        at.source, at.path,
        fmt::format("{} points, more than the limit of {}", v.size() / stride, detail::k_max_tf_points));
  std::vector<std::vector<double>> out(v.size() / stride);
  for (std::size_t i = 0; i < v.size(); ++i)
    out[i / stride].push_back(detail::json_to_double(v[i], at.index(i), i % stride == 0 ? NumberRange{} : value_range));
  return out;
}

/// The preset with `name`, or the first one when `name` is empty.
std::pair<const json*, JsonPath> select_preset(const json& doc, const std::string& path, const std::string& name) {
  if (doc.is_object()) return {&doc, JsonPath{path, {}}};
  const JsonPath root{path, {}};
  if (!doc.is_array() || doc.empty()) root.fail("expected an array of ParaView presets");
  std::string names;
  for (std::size_t i = 0; i < doc.size(); ++i) {
    const json& p = doc[i];
    const auto it = p.find("Name");
    const std::string preset_name = it != p.end() && it->is_string() ? it->get<std::string>() : std::string{};
    if (name.empty() || preset_name == name) return {&p, root.index(i)};
    names += (names.empty() ? "" : ", ") + preset_name;
  }
  root.fail(fmt::format("no preset named \"{}\" (available: {})", name, names));
}

} // namespace

TransferFunction import_paraview_preset(const std::string& path, const std::string& name) {
  const json doc = detail::read_json_file(path, "ParaView preset");
  const auto [preset, at] = select_preset(doc, path, name);
  if (!preset->is_object()) at.fail("expected a ParaView preset object");

  const auto rgb_it = preset->find("RGBPoints");
  if (rgb_it == preset->end()) at.key("RGBPoints").fail("missing required key");
  TransferFunction1D colors, opacity;
  for (const auto& t : read_tuples(*rgb_it, at.key("RGBPoints"), 4, NumberRange::unit()))
    colors.points.push_back({t[0], glm::vec4(float(t[1]), float(t[2]), float(t[3]), 1.0f)});

  // Opacity: piecewise linear through (x, o); midpoint and sharpness are not modelled (their
  // defaults 0.5 and 0 are linear). Without "Points": a ramp 0 → 1 over the colour range.
  if (const auto it = preset->find("Points"); it != preset->end()) {
    for (const auto& t : read_tuples(*it, at.key("Points"), 4, NumberRange::unit()))
      opacity.points.push_back({t[0], glm::vec4(float(t[1]))});
  } else {
    const auto [lo, hi] = std::minmax_element(colors.points.begin(), colors.points.end(),
                                              [](const TfPoint& a, const TfPoint& b) { return a.value < b.value; });
    opacity.points = {{lo->value, glm::vec4(0.0f)}, {hi->value, glm::vec4(1.0f)}};
  }

  const auto by_value = [](const TfPoint& a, const TfPoint& b) { return a.value < b.value; };
  std::stable_sort(colors.points.begin(), colors.points.end(), by_value);
  std::stable_sort(opacity.points.begin(), opacity.points.end(), by_value);

  // Our TF has one list of points: take the union of both lists' positions.
  std::vector<double> xs;
  for (const auto* list : {&colors, &opacity})
    for (const auto& p : list->points) xs.push_back(p.value);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());

  TransferFunction tf;
  tf.kind = TfKind::one_d;
  for (double x : xs) tf.tf1d.points.push_back({x, glm::vec4(glm::vec3(colors.evaluate(x)), opacity.evaluate(x).a)});
  return tf;
}

} // namespace focal

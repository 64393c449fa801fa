#include "key_widgets.h"

#include <algorithm>
#include <string>

#include <imgui.h>

#include <focal/core/check.h>
#include <focal/scene/scene_keys.h>

namespace focal::view {

namespace {

bool set_if_valid(Scene& scene, const SceneKey& key, const KeyValue& value) {
  if (!check_key_value(key, value).empty()) return false;
  key.set(scene, value);
  return true;
}

bool choice_combo(Scene& scene, const SceneKey& key, const char* label, const std::string& current) {
  bool changed = false;
  if (ImGui::BeginCombo(label, current.c_str())) {
    for (const std::string& c : key.choices)
      if (ImGui::Selectable(c.c_str(), c == current)) changed = set_if_valid(scene, key, KeyValue{c});
    ImGui::EndCombo();
  }
  return changed;
}

bool number_slider(Scene& scene, const SceneKey& key, const char* label, double v, const char* format) {
  const SliderSpan span = key.slider_span();
  const ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp | (span.logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
  if (span.empty()) { // unbounded: a drag within the key's range
    const double lo = key.range.min, hi = key.range.max;
    if (!ImGui::DragScalar(label, ImGuiDataType_Double, &v, 0.01f, &lo, &hi, format, flags)) return false;
  } else if (!ImGui::SliderScalar(label, ImGuiDataType_Double, &v, &span.lo, &span.hi, format, flags)) {
    return false;
  }
  return set_if_valid(scene, key, KeyValue{v});
}

bool integer_slider(Scene& scene, const SceneKey& key, const char* label) {
  const SliderSpan span = key.slider_span();
  int v = static_cast<int>(std::get<std::int64_t>(key.get(scene)));
  const ImGuiSliderFlags flags = ImGuiSliderFlags_AlwaysClamp | (span.logarithmic ? ImGuiSliderFlags_Logarithmic : 0);
  if (!ImGui::SliderInt(label, &v, static_cast<int>(span.lo), static_cast<int>(span.hi), "%d", flags)) return false;
  return set_if_valid(scene, key, KeyValue{std::int64_t{v}});
}

} // namespace

bool key_widget(Scene& scene, std::string_view path, const char* label, const char* format) {
  const SceneKey* key = SceneKeys::builtin().find(path);
  FOCAL_CHECK(key != nullptr);
  const KeyValue value = key->get(scene);
  if (std::holds_alternative<std::monostate>(value)) return false;
  switch (key->type) {
  case KeyType::boolean: {
    bool b = std::get<bool>(value);
    return ImGui::Checkbox(label, &b) && set_if_valid(scene, *key, KeyValue{b});
  }
  case KeyType::choice: return choice_combo(scene, *key, label, std::get<std::string>(value));
  case KeyType::integer: return integer_slider(scene, *key, label);
  case KeyType::number:
  case KeyType::number32: return number_slider(scene, *key, label, std::get<double>(value), format);
  case KeyType::vec3: {
    glm::dvec3 v = std::get<glm::dvec3>(value);
    return ImGui::DragScalarN(label, ImGuiDataType_Double, &v.x, 3, 0.01f, nullptr, nullptr, format) &&
           set_if_valid(scene, *key, KeyValue{v});
  }
  default: FOCAL_CHECK(false); // no widget for this type: the panel draws its own
  }
  return false;
}

} // namespace focal::view

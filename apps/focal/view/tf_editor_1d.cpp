// The 1D transfer-function editor: opacity curve and colour strip over the log histogram.
#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "tf_editor.h"

namespace focal::view {

namespace {

ImU32 to_u32(glm::vec4 c, float alpha = 1.0f) { return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, alpha)); }

// Keeps points sorted after point `i` moved; returns its new index.
int resort(std::vector<TfPoint>& points, int i) {
  while (i > 0 && points[i - 1].value > points[i].value) std::swap(points[i - 1], points[i]), --i;
  while (i + 1 < static_cast<int>(points.size()) && points[i + 1].value < points[i].value)
    std::swap(points[i + 1], points[i]), ++i;
  return i;
}

} // namespace

bool edit_tf_1d(TransferFunction1D& tf, const VolumeHistogram& hist, TfEditorState& state) {
  bool changed = false;
  auto& points = tf.points;
  double lo = hist.value_min, hi = hist.value_max;
  if (hi <= lo) hi = lo + 1.0;
  ImGui::SliderFloat("opacity axis", &state.alpha_axis, 0.01f, 1.0f, "0..%.2f", ImGuiSliderFlags_Logarithmic);

  const float width = std::max(ImGui::GetContentRegionAvail().x, 100.0f), height = 130.0f, strip = 12.0f;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("tf1d", ImVec2(width, height + strip),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const auto to_x = [&](double v) { return p0.x + static_cast<float>((v - lo) / (hi - lo)) * width; };
  const auto to_y = [&](float a) { return p0.y + height * (1.0f - std::clamp(a / state.alpha_axis, 0.0f, 1.0f)); };
  const auto from_x = [&](float x) { return lo + (hi - lo) * std::clamp((x - p0.x) / width, 0.0f, 1.0f); };
  const auto from_y = [&](float y) { return state.alpha_axis * std::clamp(1.0f - (y - p0.y) / height, 0.0f, 1.0f); };

  dl->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + height), IM_COL32(25, 25, 30, 255));
  const int bins = static_cast<int>(hist.counts.size());
  for (int b = 0; b < bins; ++b) {
    const float x0 = p0.x + width * b / bins, x1 = p0.x + width * (b + 1) / bins;
    dl->AddRectFilled(ImVec2(x0, p0.y + height * (1.0f - hist.counts[b])), ImVec2(x1, p0.y + height),
                      IM_COL32(90, 90, 100, 255));
  }
  for (int s = 0; s < 128; ++s) { // colour strip: what the TF gives, opacity as brightness of the band below
    const double v0 = lo + (hi - lo) * s / 128.0, v1 = lo + (hi - lo) * (s + 1) / 128.0;
    const glm::vec4 c = tf.evaluate(0.5 * (v0 + v1));
    dl->AddRectFilled(ImVec2(to_x(v0), p0.y + height), ImVec2(to_x(v1) + 1.0f, p0.y + height + strip), to_u32(c));
  }
  // the opacity curve, flat beyond the end points
  if (!points.empty()) {
    std::vector<ImVec2> line;
    line.emplace_back(p0.x, to_y(points.front().rgba.a));
    for (const auto& p : points) line.emplace_back(to_x(p.value), to_y(p.rgba.a));
    line.emplace_back(p0.x + width, to_y(points.back().rgba.a));
    dl->AddPolyline(line.data(), static_cast<int>(line.size()), IM_COL32(230, 230, 230, 255), 0, 1.5f);
  }
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  int hot = -1;
  float best = 8.0f * 8.0f;
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const float dx = to_x(points[i].value) - mouse.x, dy = to_y(points[i].rgba.a) - mouse.y;
    if (dx * dx + dy * dy < best) best = dx * dx + dy * dy, hot = i;
  }
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const ImVec2 c(to_x(points[i].value), to_y(points[i].rgba.a));
    dl->AddCircleFilled(c, 5.0f, to_u32(points[i].rgba));
    dl->AddCircle(c, 5.5f, i == state.selected_point ? IM_COL32(255, 255, 0, 255) : IM_COL32(0, 0, 0, 255), 0,
                  i == hot ? 2.5f : 1.0f);
  }

  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    if (hot < 0) { // add a point on the curve's colour
      TfPoint p;
      p.value = from_x(mouse.x);
      p.rgba = glm::vec4(glm::vec3(tf.evaluate(p.value)), from_y(mouse.y));
      points.push_back(p);
      hot = resort(points, static_cast<int>(points.size()) - 1);
      changed = true;
    }
    state.selected_point = hot;
    state.dragging = true;
  }
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && hot >= 0 && points.size() > 1) {
    points.erase(points.begin() + hot);
    state.selected_point = -1;
    changed = true;
  }
  if (!active || !ImGui::IsMouseDown(ImGuiMouseButton_Left)) state.dragging = false;
  const int sel = state.selected_point;
  if (state.dragging && sel >= 0 && sel < static_cast<int>(points.size()) &&
      ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
    points[sel].value = from_x(mouse.x);
    points[sel].rgba.a = from_y(mouse.y);
    state.selected_point = resort(points, sel);
    changed = true;
  }
  if (hovered && hot >= 0)
    ImGui::SetTooltip("value %.4g, opacity %.3f\nright click: delete", points[hot].value, points[hot].rgba.a);

  if (state.selected_point >= 0 && state.selected_point < static_cast<int>(points.size())) {
    TfPoint& p = points[state.selected_point];
    ImGui::PushID(state.selected_point);
    if (ImGui::DragScalar("value", ImGuiDataType_Double, &p.value, static_cast<float>((hi - lo) / 500.0))) {
      state.selected_point = resort(points, state.selected_point);
      changed = true;
    }
    TfPoint& q = points[state.selected_point];
    changed |= ImGui::ColorEdit3("colour", &q.rgba.r, ImGuiColorEditFlags_Float);
    changed |= ImGui::SliderFloat("opacity", &q.rgba.a, 0.0f, 1.0f, "%.4f", ImGuiSliderFlags_Logarithmic);
    ImGui::PopID();
  } else {
    ImGui::TextDisabled("click: add point, drag: move, right click: delete");
  }
  return changed;
}

bool edit_transfer_function(TransferFunction& tf, const VolumeHistogram& histogram, TfEditorState& state) {
  bool changed = false;
  int kind = tf.kind == TfKind::one_d ? 0 : 1;
  changed |= ImGui::RadioButton("1D", &kind, 0);
  ImGui::SameLine();
  changed |= ImGui::RadioButton("2D (value x |grad|)", &kind, 1);
  tf.kind = kind == 0 ? TfKind::one_d : TfKind::two_d;
  const double lo = histogram.value_min, hi = histogram.value_max;
  if (tf.kind == TfKind::one_d && tf.tf1d.points.empty())
    tf.tf1d.points = {{lo + 0.25 * (hi - lo), {1, 1, 1, 0}}, {hi, {1, 1, 1, 0.6f}}};
  if (tf.kind == TfKind::two_d && tf.tf2d.primitives.empty()) {
    Tf2DPrimitive p;
    p.shape = Tf2DShape::triangle;
    p.center = {lo + 0.6 * (hi - lo), 0.0};
    p.half_size = {0.1 * (hi - lo), 0.8 * histogram.gradient_max};
    p.rgba = {1.0f, 0.8f, 0.6f, 0.5f};
    tf.tf2d.primitives.push_back(p);
  }
  changed |= tf.kind == TfKind::one_d ? edit_tf_1d(tf.tf1d, histogram, state) : edit_tf_2d(tf.tf2d, histogram, state);
  return changed;
}

} // namespace focal::view

// The 2D transfer-function editor: box / triangle / Gaussian primitives drawn over the
// value × gradient-magnitude histogram (Kniss et al. 2002 widgets, basic editing).
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <imgui.h>

#include <focal/core/enum_labels.h>

#include "tf_editor.h"

namespace focal::view {

namespace {

// The outline of a primitive in (value, gradient) coordinates.
std::vector<glm::dvec2> outline(const Tf2DPrimitive& p) {
  const glm::dvec2 c = p.center, h = p.half_size;
  switch (p.shape) {
  case Tf2DShape::box: return {c + glm::dvec2(-h.x, -h.y), c + glm::dvec2(h.x, -h.y), c + h, c + glm::dvec2(-h.x, h.y)};
  case Tf2DShape::triangle: return {{c.x, 0.0}, {c.x + h.x, h.y}, {c.x - h.x, h.y}};
  case Tf2DShape::gaussian: {
    std::vector<glm::dvec2> ring;
    for (int i = 0; i < 32; ++i) { // the 1σ ellipse
      const double a = 2.0 * std::numbers::pi * i / 32.0;
      ring.push_back(c + h * glm::dvec2(std::cos(a), std::sin(a)));
    }
    return ring;
  }
  }
  return {};
}

// Handles: 0 centre (the apex for a triangle), 1 the size corner.
std::array<glm::dvec2, 2> handles(const Tf2DPrimitive& p) {
  if (p.shape == Tf2DShape::triangle) return {glm::dvec2(p.center.x, 0.0), glm::dvec2(p.center.x, 0.0) + p.half_size};
  return {p.center, p.center + p.half_size};
}

} // namespace

bool edit_tf_2d(TransferFunction2D& tf, const VolumeHistogram& hist, TfEditorState& state) {
  bool changed = false;
  auto& prims = tf.primitives;
  const double lo = hist.value_min, hi = hist.value_max > hist.value_min ? hist.value_max : hist.value_min + 1.0;
  const double gmax = hist.gradient_max;
  const float width = std::max(ImGui::GetContentRegionAvail().x, 100.0f), height = 150.0f;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("tf2d", ImVec2(width, height),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
  const bool hovered = ImGui::IsItemHovered(), active = ImGui::IsItemActive();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const auto to_screen = [&](glm::dvec2 q) {
    return ImVec2(p0.x + static_cast<float>((q.x - lo) / (hi - lo)) * width,
                  p0.y + height * (1.0f - static_cast<float>(q.y / gmax)));
  };
  const auto from_screen = [&](ImVec2 s) {
    return glm::dvec2(lo + (hi - lo) * std::clamp((s.x - p0.x) / width, 0.0f, 1.0f),
                      gmax * std::clamp(1.0f - (s.y - p0.y) / height, 0.0f, 1.0f));
  };

  dl->PushClipRect(p0, ImVec2(p0.x + width, p0.y + height), true);
  dl->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + height), IM_COL32(20, 20, 25, 255));
  const int nx = hist.value_bins_2d, ny = hist.gradient_bins;
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const float c = hist.counts_2d[static_cast<std::size_t>(y) * nx + x];
      if (c <= 0.0f) continue;
      const auto g = static_cast<int>(40 + 180 * c);
      dl->AddRectFilled(ImVec2(p0.x + width * x / nx, p0.y + height * (1.0f - float(y + 1) / ny)),
                        ImVec2(p0.x + width * (x + 1) / nx, p0.y + height * (1.0f - float(y) / ny)),
                        IM_COL32(g, g, g, 255));
    }
  for (int i = 0; i < static_cast<int>(prims.size()); ++i) {
    std::vector<ImVec2> pts;
    for (const auto& q : outline(prims[i])) pts.push_back(to_screen(q));
    const glm::vec4 c = prims[i].rgba;
    dl->AddConvexPolyFilled(pts.data(), static_cast<int>(pts.size()),
                            ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, 0.25f + 0.5f * c.a)));
    dl->AddPolyline(pts.data(), static_cast<int>(pts.size()),
                    i == state.selected_primitive ? IM_COL32(255, 255, 0, 255) : IM_COL32(220, 220, 220, 200),
                    ImDrawFlags_Closed, 1.5f);
    if (i == state.selected_primitive)
      for (const auto& h : handles(prims[i]))
        dl->AddRectFilled(ImVec2(to_screen(h).x - 4, to_screen(h).y - 4),
                          ImVec2(to_screen(h).x + 4, to_screen(h).y + 4), IM_COL32(255, 255, 0, 255));
  }
  dl->PopClipRect();

  // pick: a handle of the selected primitive first, then any primitive's centre handle
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const auto near = [&](glm::dvec2 q) {
    const ImVec2 s = to_screen(q);
    return std::hypot(s.x - mouse.x, s.y - mouse.y) < 7.0f;
  };
  int hot = -1, hot_handle = 0;
  for (int i = static_cast<int>(prims.size()) - 1; i >= 0 && hot < 0; --i) {
    const auto h = handles(prims[i]);
    if (i == state.selected_primitive && near(h[1]))
      hot = i, hot_handle = 2;
    else if (near(h[0]))
      hot = i, hot_handle = 1;
  }
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    state.selected_primitive = hot;
    state.drag_handle = hot_handle;
  }
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && hot >= 0) {
    prims.erase(prims.begin() + hot);
    state.selected_primitive = -1;
    changed = true;
  }
  const int sel = state.selected_primitive;
  if (active && sel >= 0 && sel < static_cast<int>(prims.size()) && state.drag_handle &&
      ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
    Tf2DPrimitive& p = prims[sel];
    const glm::dvec2 m = from_screen(mouse);
    const glm::dvec2 anchor = handles(p)[0];
    if (state.drag_handle == 1)
      p.center = p.shape == Tf2DShape::triangle ? glm::dvec2(m.x, p.center.y) : m;
    else
      p.half_size = glm::max(glm::abs(m - anchor), glm::dvec2((hi - lo) * 1e-3, gmax * 1e-3));
    changed = true;
  }
  if (!active) state.drag_handle = 0;

  const double span = hi - lo;
  for (const auto& [shape, label] : EnumLabels<Tf2DShape>::table) {
    if (ImGui::Button((std::string("+ ") + std::string(label)).c_str())) {
      Tf2DPrimitive p;
      p.shape = shape;
      p.center = {lo + 0.5 * span, shape == Tf2DShape::triangle ? 0.0 : 0.5 * gmax};
      p.half_size = {0.1 * span, shape == Tf2DShape::triangle ? 0.8 * gmax : 0.2 * gmax};
      p.rgba = {1.0f, 1.0f, 1.0f, 0.3f};
      prims.push_back(p);
      state.selected_primitive = static_cast<int>(prims.size()) - 1;
      changed = true;
    }
    ImGui::SameLine();
  }
  ImGui::NewLine();
  if (state.selected_primitive >= 0 && state.selected_primitive < static_cast<int>(prims.size())) {
    Tf2DPrimitive& p = prims[state.selected_primitive];
    int shape = static_cast<int>(p.shape);
    if (ImGui::Combo("shape", &shape, "box\0triangle\0gaussian\0"))
      p.shape = static_cast<Tf2DShape>(shape), changed = true;
    changed |= ImGui::DragScalarN("centre", ImGuiDataType_Double, &p.center.x, 2, static_cast<float>(span / 500.0));
    changed |=
        ImGui::DragScalarN("half size", ImGuiDataType_Double, &p.half_size.x, 2, static_cast<float>(span / 500.0));
    p.half_size = glm::max(p.half_size, glm::dvec2(1e-9));
    changed |= ImGui::ColorEdit3("colour##2d", &p.rgba.r, ImGuiColorEditFlags_Float);
    changed |= ImGui::SliderFloat("opacity##2d", &p.rgba.a, 0.0f, 1.0f, "%.4f", ImGuiSliderFlags_Logarithmic);
  } else {
    ImGui::TextDisabled("click a handle to select, drag to move/resize, right click: delete");
  }
  return changed;
}

} // namespace focal::view

// The render area: mouse and keyboard over the image, the image itself, the focus marker
// and status overlays. Controls (README "Viewer"): left drag orbit, middle or shift+left
// drag pan, wheel zoom, right click or ctrl+left click focus.
#include <algorithm>
#include <cmath>

#include <GLFW/glfw3.h>
#include <fmt/format.h>
#include <imgui.h>

#include <focal/core/error.h>
#include <focal/frame/focal_plane.h>
#include <focal/scene/scene.h>

#include "viewer.h"

namespace focal::view {

namespace {

ImVec2 im(glm::dvec2 v) { return ImVec2(static_cast<float>(v.x), static_cast<float>(v.y)); }
} // namespace

void Viewer::layout() {
  const ImGuiIO& io = ImGui::GetIO();
  m_layout.set_area({io.DisplaySize.x, io.DisplaySize.y}, m_panels.show_panels ? k_panel_width : 0.0);
  if (m_layout.follow_window && ready()) { // the image follows the render area, in framebuffer pixels
    const glm::ivec2 size = m_layout.area_pixels({io.DisplayFramebufferScale.x, io.DisplayFramebufferScale.y});
    m_scene.render.width = size.x;
    m_scene.render.height = size.y;
  }
  m_layout.fit(m_scene.render.width, m_scene.render.height); // aspect kept, centred
}

std::optional<glm::ivec2> Viewer::take_window_request() {
  auto r = m_layout.window_request;
  m_layout.window_request.reset();
  return r;
}

bool Viewer::busy() const {
  return !idle() || m_interaction.marker.fade(m_now) > 0.0f || m_status.message_visible(m_now);
}

void Viewer::handle_input() {
  layout();
  ImGuiIO& io = ImGui::GetIO();
  const glm::dvec2 mouse(io.MousePos.x, io.MousePos.y);
  const bool over = !io.WantCaptureMouse && m_layout.in_area(mouse);
  const int w = m_scene.render.width, h = m_scene.render.height;
  const ImageRect& rect = m_layout.rect;
  const double image_per_window = w / rect.size.x;
  const bool ctrl_click = io.KeyCtrl && ImGui::IsMouseClicked(ImGuiMouseButton_Left);
  CameraController& controller = m_interaction.controller;
  if (over) {
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Right) || ctrl_click) {
      const glm::dvec2 px = rect.to_image(mouse, w, h);
      if (px.x >= 0 && px.y >= 0 && px.x < w && px.y < h) click_focus(glm::floor(px));
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      controller.begin(io.KeyShift ? DragMode::pan : DragMode::orbit, mouse);
    } else if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
      controller.begin(DragMode::pan, mouse);
    }
    if (io.MouseWheel != 0.0f) zoom(std::pow(1.1, io.MouseWheel));
  }
  if (controller.dragging()) {
    if (controller.drag(m_scene.camera, mouse, h, image_per_window)) camera_moved();
    if (!ImGui::IsMouseDown(ImGuiMouseButton_Left) && !ImGui::IsMouseDown(ImGuiMouseButton_Middle)) {
      controller.end();
      camera_moved(); // the refinement (and autofocus) count from the release
    }
  }
  if (!io.WantCaptureKeyboard) handle_keys();
}

void Viewer::handle_keys() {
  if (ImGui::IsKeyPressed(GLFW_KEY_R, false)) reset_camera();
  if (ImGui::IsKeyPressed(GLFW_KEY_TAB, false)) m_panels.show_panels = !m_panels.show_panels;
  if (ImGui::IsKeyPressed(GLFW_KEY_D, false)) m_scene.dof.enabled = !m_scene.dof.enabled;
  if (ImGui::IsKeyPressed(GLFW_KEY_F, false)) m_interaction.autofocus = !m_interaction.autofocus;
  if (ImGui::IsKeyPressed(GLFW_KEY_SPACE, false)) m_playback.playing = !m_playback.playing;
  if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT)) show_frame(m_playback.wanted + 1);
  if (ImGui::IsKeyPressed(GLFW_KEY_LEFT)) show_frame(m_playback.wanted - 1);
  for (int i = 0; i < 6; ++i)
    if (ImGui::IsKeyPressed(GLFW_KEY_1 + i, false)) standard_view(EnumLabels<NamedView>::table[i].first);
}

void Viewer::draw_image() {
  if (!ready() && !m_loader.opening()) layout();
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  const ImageRect& rect = m_layout.rect;
  if (m_texture.width() > 0) dl->AddImage(m_texture.imgui_id(), im(rect.origin), im(rect.origin + rect.size));
  draw_overlays();
}

// The plane of focus where it cuts the volume's box, translucent over the image.
void Viewer::draw_focal_plane() {
  if (!m_panels.show_focal_plane || !ready()) return;
  const View view = View::make(m_scene.camera, m_scene.render.width, m_scene.render.height);
  glm::dvec3 focus = resolve_focus(m_scene, *m_volume);
  FocalPlane plane;
  try {
    DofSettings dof = m_scene.dof;
    dof.enabled = true;
    plane = resolve_focal_plane(dof, view, focus);
    if (!plane.tilted()) plane.depth0 = view.depth(focus);
  } catch (const InputError&) {
    return; // the render reports it
  }
  const std::vector<glm::dvec3> section = plane_box_section(plane, view, m_volume->geometry.world_corners());
  std::vector<ImVec2> points;
  for (const glm::dvec3& p : section) {
    if (!(-p.z > 0.0)) return;
    const glm::dvec2 px = view.project(p) / glm::dvec2(m_scene.render.width, m_scene.render.height);
    points.push_back(im(m_layout.rect.to_window(px)));
  }
  if (points.size() < 3) return;
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  dl->AddConvexPolyFilled(points.data(), static_cast<int>(points.size()), IM_COL32(80, 200, 255, 60));
  dl->AddPolyline(points.data(), static_cast<int>(points.size()), IM_COL32(80, 200, 255, 200), ImDrawFlags_Closed,
                  1.5f);
}

void Viewer::draw_overlays() {
  draw_focal_plane();
  draw_focus_marker();
  draw_status_lines();
}

// Where the click landed, fading out: a ring for a hit, a cross for a miss.
void Viewer::draw_focus_marker() {
  const FocusMarker& marker = m_interaction.marker;
  const float fade = marker.fade(m_now);
  if (!(fade > 0.0f && ready())) return;
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const View view = View::make(m_scene.camera, m_scene.render.width, m_scene.render.height);
  const glm::dvec3 p = view.to_view(marker.world);
  if (!(-p.z > 0.0)) return;
  const glm::dvec2 px = view.project(p) / glm::dvec2(m_scene.render.width, m_scene.render.height);
  const ImVec2 c = im(m_layout.rect.to_window(px));
  const auto alpha = static_cast<int>(255 * fade);
  const float r = 6.0f + 10.0f * (1.0f - fade);
  if (marker.hit) {
    dl->AddCircle(c, r, IM_COL32(255, 220, 0, alpha), 24, 2.0f);
    dl->AddLine(ImVec2(c.x - r - 4, c.y), ImVec2(c.x - r + 4, c.y), IM_COL32(255, 220, 0, alpha), 2.0f);
    dl->AddLine(ImVec2(c.x + r - 4, c.y), ImVec2(c.x + r + 4, c.y), IM_COL32(255, 220, 0, alpha), 2.0f);
  } else {
    dl->AddLine(ImVec2(c.x - 8, c.y - 8), ImVec2(c.x + 8, c.y + 8), IM_COL32(255, 60, 60, alpha), 2.0f);
    dl->AddLine(ImVec2(c.x - 8, c.y + 8), ImVec2(c.x + 8, c.y - 8), IM_COL32(255, 60, 60, alpha), 2.0f);
  }
}

// Status lines, top left of the render area: loading, refining, the frame, errors, messages.
void Viewer::draw_status_lines() {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  ImVec2 at = im(m_layout.area_origin + glm::dvec2(10.0, 8.0));
  const auto line = [&](const std::string& text, ImU32 colour) {
    dl->AddText(ImVec2(at.x + 1, at.y + 1), IM_COL32(0, 0, 0, 200), text.c_str());
    dl->AddText(at, colour, text.c_str());
    at.y += ImGui::GetTextLineHeightWithSpacing();
  };
  if (const auto seconds = m_loader.busy_seconds()) {
    // a loading bar filled by the reader's progress callback
    const float fraction = static_cast<float>(std::clamp(m_loader.busy_fraction(), 0.0, 1.0));
    const ImVec2 bar(at.x, at.y + 2.0f), size(160.0f, ImGui::GetTextLineHeight() - 4.0f);
    dl->AddRectFilled(bar, ImVec2(bar.x + size.x, bar.y + size.y), IM_COL32(0, 0, 0, 160));
    dl->AddRectFilled(bar, ImVec2(bar.x + size.x * fraction, bar.y + size.y), IM_COL32(90, 160, 255, 230));
    dl->AddRect(bar, ImVec2(bar.x + size.x, bar.y + size.y), IM_COL32(255, 255, 255, 200));
    at.x += size.x + 8.0f;
    line(fmt::format("loading {} {:3.0f} % ({:.1f} s)", m_loader.busy_label(), fraction * 100.0f, *seconds),
         IM_COL32(255, 255, 255, 255));
    at.x -= size.x + 8.0f;
  }
  if (ready() && !m_schedule.shows_full()) line("refining ...", IM_COL32(200, 200, 200, 200));
  if (m_loader.frame_count() > 1)
    line(fmt::format("frame {}/{}{}", m_playback.shown + 1, m_loader.frame_count(),
                     m_playback.playing ? " (playing)" : ""),
         IM_COL32(255, 255, 255, 255));
  if (!m_status.load_error.empty()) line(m_status.load_error, IM_COL32(255, 90, 90, 255));
  if (!m_schedule.render_error().empty()) line(m_schedule.render_error(), IM_COL32(255, 90, 90, 255));
  if (m_status.message_visible(m_now)) line(m_status.message, IM_COL32(255, 220, 120, 255));
}

} // namespace focal::view

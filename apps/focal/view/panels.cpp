// The ImGui panels: view and performance, depth of field, shading, transfer function,
// render settings, time series, files. Each edits the viewer's scene directly; the render
// scheduler sees the change through the scene's JSON form.
#include <algorithm>
#include <cmath>
#include <exception>

#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <focal/frame/frame_setup.h>

#include "key_widgets.h"
#include "viewer.h"

namespace focal::view {

namespace {

bool drag_double(const char* label, double& v, double speed, double lo, double hi, const char* format = "%.4g") {
  return ImGui::DragScalar(label, ImGuiDataType_Double, &v, static_cast<float>(speed), &lo, &hi, format,
                           ImGuiSliderFlags_AlwaysClamp);
}

} // namespace

void Viewer::draw_panels() {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - k_panel_width, 0.0f));
  ImGui::SetNextWindowSize(ImVec2(k_panel_width, io.DisplaySize.y));
  ImGui::Begin("focal", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  draw_view_panel();
  if (ready()) {
    if (ImGui::CollapsingHeader("Depth of field", ImGuiTreeNodeFlags_DefaultOpen)) draw_dof_panel();
    if (ImGui::CollapsingHeader("Transfer function", ImGuiTreeNodeFlags_DefaultOpen) && m_histogram)
      edit_transfer_function(m_scene.transfer_function, *m_histogram, m_panels.tf);
    if (ImGui::CollapsingHeader("Shading")) draw_shading_panel();
    if (ImGui::CollapsingHeader("Render settings")) draw_render_panel();
    if (m_loader.frame_count() > 1 && ImGui::CollapsingHeader("Time series", ImGuiTreeNodeFlags_DefaultOpen))
      draw_series_panel();
    if (ImGui::CollapsingHeader("Animation")) draw_animation_panel();
  }
  if (ImGui::CollapsingHeader("Files", ImGuiTreeNodeFlags_DefaultOpen)) draw_files_panel();
  ImGui::End();
}

std::string Viewer::header_text() const {
  const Scene shown = render_scene(false);
  const std::string& backend = m_schedule.render_backend();
  const std::string& renderer = backend.empty() ? m_scene.render.renderer : backend;
  if (!m_schedule.any_received())
    return fmt::format("{}  {}x{}  rendering...", renderer, shown.render.width, shown.render.height);
  return fmt::format("{}  {}x{}  {:.1f} ms render", renderer, shown.render.width, shown.render.height,
                     m_schedule.render_seconds() * 1e3);
}

void Viewer::draw_view_panel() {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::Text("%s  (%.0f UI fps)", header_text().c_str(), io.Framerate);
  if (m_volume) {
    const auto d = m_volume->dims();
    ImGui::TextDisabled("%s %dx%dx%d [%.4g, %.4g]", m_volume->format.c_str(), d.x, d.y, d.z, m_volume->range.min,
                        m_volume->range.max);
  }
  for (const RendererInfo& info : renderer_infos()) {
    if (info.name != renderer_infos().front().name) ImGui::SameLine();
    const std::string name(info.name);
    if (ImGui::RadioButton(name.c_str(), m_scene.render.renderer == name)) {
      try {
        set_renderer(name);
      } catch (const std::exception& e) {
        m_status.show(e.what(), m_now, 8.0);
      }
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%.*s", static_cast<int>(info.description.size()), info.description.data());
  }
  ImGui::SameLine();
  ImGui::Checkbox("autofocus (F)", &m_interaction.autofocus);
  if (!ready()) return;
  if (ImGui::Button("reset (R)")) reset_camera();
  for (std::size_t i = 0; i < EnumLabels<NamedView>::table.size(); ++i) {
    const auto& [v, name] = EnumLabels<NamedView>::table[i];
    ImGui::SameLine();
    if (ImGui::SmallButton(fmt::format("{}##view", name.substr(0, 3)).c_str())) standard_view(v);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s view (key %zu)", std::string(name).c_str(), i + 1);
  }
}

void Viewer::draw_dof_panel() {
  DofSettings& dof = m_scene.dof;
  ImGui::Checkbox("enabled (D)", &dof.enabled);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(120.0f);
  key_widget(m_scene, "dof.mode", "mode");
  glm::dvec3 focus = resolve_focus(m_scene, *m_volume);
  const View view = View::make(m_scene.camera, m_scene.render.width, m_scene.render.height);
  const LensDescription lens = describe_lens(dof, std::max(view.depth(focus), 1e-9), m_scene.camera.fov_y);
  bool by_stop = dof.f_number.has_value();
  if (ImGui::Checkbox("f-stop", &by_stop)) { // switch forms, keeping the aperture
    if (by_stop)
      dof.f_number = std::isfinite(lens.f_number) ? std::clamp(lens.f_number, 1.4, 22.0) : 22.0;
    else
      dof.rate = lens.rate, dof.f_number.reset();
  }
  ImGui::SameLine();
  if (by_stop) {
    // the usual scale, f/1.4 … f/22, continuous in between (logarithmic: one stop per step)
    ImGui::SetNextItemWidth(140.0f);
    key_widget(m_scene, "dof.f_number", "##fstop", "f/%.1f");
  } else {
    ImGui::SetNextItemWidth(140.0f);
    key_widget(m_scene, "dof.R", "R (CoC rate)", "%.4f");
  }
  ImGui::TextDisabled("%s", to_string(lens).c_str());
  key_widget(m_scene, "dof.grid", "grid n");
  if (ImGui::DragScalarN("focus (world)", ImGuiDataType_Double, &focus.x, 3, 0.5f, nullptr, nullptr, "%.1f")) {
    dof.focus = focus;
    m_interaction.focus.cancel();
  }
  ImGui::Text("focal depth z_f = %.2f", view.depth(focus));
  ImGui::SameLine();
  ImGui::TextDisabled("(right click: focus)");
  if (ImGui::Button("focus on image centre")) click_focus({0.5 * m_scene.render.width, 0.5 * m_scene.render.height});
  draw_lens_panel();
}

// Tilt, shift and chromatic aberration (docs/design.md §1, §4.6–4.7; docs/viewer.md).
void Viewer::draw_lens_panel() {
  DofSettings& dof = m_scene.dof;
  ImGui::Separator();
  ImGui::TextUnformatted("lens");
  if (dof.focal_plane) {
    ImGui::TextUnformatted("plane of focus through 3 points");
    ImGui::SameLine();
    if (ImGui::SmallButton("untilt")) {
      dof.focal_plane.reset();
      dof.focus = resolve_focus(m_scene, *m_volume);
    }
  } else {
    key_widget(m_scene, "dof.tilt_x", "tilt x (deg)", "%.1f");
    key_widget(m_scene, "dof.tilt_y", "tilt y (deg)", "%.1f");
  }
  PlanePicker& picker = m_interaction.plane;
  if (ImGui::Button(picker.active() ? "cancel (right click 3 points)" : "tilt onto 3 clicked points")) {
    if (picker.active()) {
      picker.cancel();
    } else {
      pick_plane();
    }
  }
  if (picker.active()) ImGui::Text("%zu of 3 points", picker.count());
  key_widget(m_scene, "camera.shift_x", "shift x");
  key_widget(m_scene, "camera.shift_y", "shift y");
  key_widget(m_scene, "dof.axial_ca", "axial CA");
  key_widget(m_scene, "dof.lateral_ca", "lateral CA");
  ImGui::Checkbox("show plane of focus", &m_panels.show_focal_plane);
}

void Viewer::draw_shading_panel() {
  key_widget(m_scene, "shading.model", "model");
  key_widget(m_scene, "shading.ambient", "ambient k_a");
  key_widget(m_scene, "shading.diffuse", "diffuse k_d");
  key_widget(m_scene, "shading.specular", "specular k_s");
  key_widget(m_scene, "shading.shininess", "shininess", "%.0f");
  key_widget(m_scene, "shading.gradients", "gradients");
  ImGui::Separator();
  key_widget(m_scene, "shading.occlusion", "occlusion");
  if (m_scene.shading.occlusion != ShadingSettings{}.occlusion) {
    key_widget(m_scene, "shading.occlusion_angle", "cone half-angle (deg)", "%.0f");
    key_widget(m_scene, "shading.occlusion_strength", "strength", "%.2f");
    key_widget(m_scene, "shading.occlusion_grid", "gather grid G");
    key_widget(m_scene, "shading.occlusion_gather", "gather");
    key_widget(m_scene, "shading.occlusion_light", "light (view x, y, z)", "%.2f");
  }
}

void Viewer::draw_render_panel() {
  RenderSettings& r = m_scene.render;
  int size[2] = {r.width, r.height};
  if (ImGui::InputInt2("image size", size, ImGuiInputTextFlags_EnterReturnsTrue)) {
    r.width = std::clamp(size[0], 1, k_max_image_size);
    r.height = std::clamp(size[1], 1, k_max_image_size);
  }
  ImGui::Checkbox("image size follows the window", &m_layout.follow_window);
  const double resolved = resolve_slice_distance(m_scene, *m_volume);
  drag_double("slice distance", r.slice_distance, resolved / 50.0, 0.0, 100.0 * m_volume->geometry.min_spacing());
  ImGui::SameLine();
  ImGui::TextDisabled("(%.3g)", resolved);
  float scale = static_cast<float>(m_quality.image_scale);
  if (ImGui::SliderFloat("image scale", &scale, 0.1f, 1.0f, "%.2f")) m_quality.image_scale = scale;
  float moving = static_cast<float>(m_quality.interactive_scale);
  if (ImGui::SliderFloat("scale while moving", &moving, 0.1f, 1.0f, "%.2f")) m_quality.interactive_scale = moving;
  float slices = static_cast<float>(m_quality.interactive_slices);
  if (ImGui::SliderFloat("slice distance x while moving", &slices, 1.0f, 8.0f, "%.1f"))
    m_quality.interactive_slices = slices;
  ImGui::Checkbox("pre-integrate while moving", &m_quality.interactive_preintegrated);
  float budget_ms = static_cast<float>(1000.0 * m_quality.moving_budget);
  if (ImGui::SliderFloat("frame budget while moving (ms)", &budget_ms, 0.0f, 1000.0f, "%.0f")) {
    m_quality.moving_budget = budget_ms / 1000.0;
    if (m_quality.moving_budget <= 0.0) m_quality.moving = {};
  }
  ImGui::TextDisabled("moving: slice distance x%.2f, resolution x%.2f further", m_quality.moving.slices,
                      m_quality.moving.scale);
  ImGui::ColorEdit3("background", &r.background.r, ImGuiColorEditFlags_Float);
  key_widget(m_scene, "render.classification", "classification");
  key_widget(m_scene, "render.cull_occluded", "cull occluded back-set samples");
  key_widget(m_scene, "render.tonemap", "tone map");
  key_widget(m_scene, "render.exposure", "exposure", "%.2f");
  if (r.renderer == "gl") {
    key_widget(m_scene, "render.gl_half_float", "half-float buffers");
    key_widget(m_scene, "render.gl_hardware_filter", "hardware-filtered DOF taps");
    key_widget(m_scene, "render.gl_separable_blur", "separable DOF blur");
  }
  if (r.renderer == "reference") {
    key_widget(m_scene, "render.lens_samples", "lens samples");
    // 0 takes every pixel to `lens samples`; above it, adaptive sampling (design.md §6)
    key_widget(m_scene, "render.lens_noise", "lens noise (0: off)", "%.4f");
  }
}

void Viewer::draw_series_panel() {
  const int count = m_loader.frame_count();
  FramePlayback& p = m_playback;
  if (ImGui::Button(p.playing ? "pause (space)" : "play (space)")) p.playing = !p.playing;
  ImGui::SameLine();
  if (ImGui::ArrowButton("prev", ImGuiDir_Left)) show_frame(p.wanted - 1);
  ImGui::SameLine();
  if (ImGui::ArrowButton("next", ImGuiDir_Right)) show_frame(p.wanted + 1);
  int f = p.wanted;
  if (ImGui::SliderInt("frame", &f, 0, count - 1)) show_frame(f);
  float fps = static_cast<float>(p.fps);
  if (ImGui::SliderFloat("fps", &fps, 1.0f, 60.0f, "%.0f")) p.fps = fps;
  if (!m_loader.series().files.empty())
    ImGui::TextDisabled("%s", m_loader.series().files[static_cast<std::size_t>(p.shown)].c_str());
}

void Viewer::draw_files_panel() {
  const auto action = [&](const char* button, std::string& path, auto&& run) {
    ImGui::PushID(button);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 110.0f);
    ImGui::InputText("##path", &path);
    ImGui::SameLine();
    if (ImGui::Button(button, ImVec2(100.0f, 0.0f))) {
      try {
        run(path);
        m_status.show(fmt::format("{}: {}", button, path), m_now, 5.0);
      } catch (const std::exception& e) {
        m_status.show(e.what(), m_now, 5.0);
      }
    }
    ImGui::PopID();
  };
  action("open", m_panels.open_path, [&](const std::string& p) { open(p); });
  if (!ready()) return;
  action("save scene", m_panels.save_path, [&](const std::string& p) { save_scene(p); });
  action("screenshot", m_panels.shot_path, [&](const std::string& p) { screenshot(p); });
}

} // namespace focal::view

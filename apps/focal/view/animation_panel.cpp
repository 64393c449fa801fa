// The Animation panel: keyframes of the current state, scrubbing and preview, and export
// through `focal animate` in the background (docs/viewer.md "Animation").
#include <algorithm>
#include <exception>
#include <fstream>

#include <fmt/format.h>
#include <imgui.h>
#include <imgui_stdlib.h>
#include <nlohmann/json.hpp>

#include <focal/animation/animation_file.h>
#include <focal/animation/frame_scene.h>
#include <focal/core/error.h>
#include <focal/io/scene_file.h>

#include "viewer.h"

namespace focal::view {

namespace {
// A 4D file's frames are volume.frame; a numbered file sequence's are files (volume.path, a
// string no track can interpolate): its export keeps the current file.
bool four_d(const FrameLoader& loader) { return loader.frame_count() > 1 && loader.series().files.empty(); }
} // namespace

void Viewer::add_keyframe(double time) {
  if (!m_volume) throw InputError("viewer", "no scene loaded yet");
  if (!(time >= 0.0)) throw InputError("viewer", "keyframe", fmt::format("time must be >= 0, got {}", time));
  ViewerKeyframe key;
  key.time = time;
  key.camera = m_scene.camera;
  key.focus = m_focus_animation.value(m_now).value_or(resolve_focus(m_scene, *m_volume));
  key.rate = m_scene.dof.rate;
  key.frame = m_frame;
  insert_keyframe(m_keyframes, key);
}

void Viewer::remove_keyframe(std::size_t index) {
  if (index < m_keyframes.size()) m_keyframes.erase(m_keyframes.begin() + static_cast<std::ptrdiff_t>(index));
}

void Viewer::scrub(double time) {
  if (m_keyframes.empty()) throw InputError("viewer", "scrub", "add a keyframe first");
  const nlohmann::json doc = keyframes_to_animation(m_scene, m_keyframes, m_anim_fps, four_d(m_loader));
  const Animation anim = parse_animation(doc, "viewer animation");
  const Scene at = parse_scene(frame_scene_json(anim, time), "viewer animation", anim.base_dir);
  m_anim_time = time;
  m_focus_animation.cancel();
  m_scene.camera = at.camera;
  m_scene.dof.focus = at.dof.focus;
  m_scene.dof.rate = at.dof.rate;
  if (four_d(m_loader)) show_frame(at.volume.frame);
  camera_moved();
}

void Viewer::save_animation(const std::string& path) const {
  if (m_keyframes.empty()) throw InputError(path, "no keyframes to save (add one first)");
  const nlohmann::json doc = keyframes_to_animation(m_scene, m_keyframes, m_anim_fps, four_d(m_loader));
  parse_animation(doc, path); // what focal animate will read
  std::ofstream out(path);
  out << doc.dump(2) << "\n";
  if (!out) throw InputError(path, "cannot write the animation file");
}

void Viewer::export_animation(const std::string& animation, const std::string& output) {
  save_animation(animation);
  m_export_error.reset();
  m_export.start(animation, output);
}

void Viewer::update_animation() {
  if (m_previewing && !m_keyframes.empty()) {
    const double t = m_now - m_preview_start;
    if (t > m_keyframes.back().time) m_previewing = false;
    scrub(std::min(t, m_keyframes.back().time));
  }
  if (auto done = m_export.poll()) {
    show_message(done->message, 8.0);
    m_export_error = done->ok ? std::optional<std::string>() : done->message;
  }
}

void Viewer::draw_animation_panel() {
  const double end = m_keyframes.empty() ? 0.0 : m_keyframes.back().time;
  const auto guarded = [this](auto&& action) {
    try {
      action();
    } catch (const std::exception& e) {
      show_message(e.what(), 8.0);
    }
  };
  double t = m_anim_time;
  ImGui::SetNextItemWidth(160);
  ImGui::InputDouble("time (s)", &t, 0.5, 1.0, "%.2f");
  m_anim_time = std::max(0.0, t);
  ImGui::SameLine();
  if (ImGui::Button("Add keyframe")) guarded([&] { add_keyframe(m_anim_time); });
  for (std::size_t i = 0; i < m_keyframes.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::SmallButton("x")) {
      remove_keyframe(i);
      ImGui::PopID();
      break;
    }
    ImGui::SameLine();
    const ViewerKeyframe& k = m_keyframes[i];
    ImGui::Text("%.2f s  eye (%.0f, %.0f, %.0f)  R %.3g", k.time, k.camera.eye.x, k.camera.eye.y, k.camera.eye.z,
                k.rate);
    ImGui::PopID();
  }
  if (!m_keyframes.empty()) {
    float scrub_time = static_cast<float>(m_anim_time);
    if (ImGui::SliderFloat("scrub", &scrub_time, 0.0f, static_cast<float>(end), "%.2f s"))
      guarded([&] { scrub(scrub_time); });
    if (ImGui::Button(m_previewing ? "Stop" : "Preview")) {
      m_previewing = !m_previewing;
      m_preview_start = m_now;
    }
  }
  ImGui::SetNextItemWidth(120);
  ImGui::InputDouble("fps", &m_anim_fps, 1.0, 5.0, "%.0f");
  m_anim_fps = std::clamp(m_anim_fps, 1.0, 240.0);
  ImGui::InputText("animation file", &m_anim_path);
  ImGui::InputText("export to", &m_anim_output);
  if (ImGui::Button("Save animation")) guarded([&] { save_animation(m_anim_path); });
  ImGui::SameLine();
  if (m_export.running()) {
    ImGui::ProgressBar(static_cast<float>(m_export.progress()), ImVec2(-1, 0), "exporting");
  } else if (ImGui::Button("Export")) {
    guarded([&] { export_animation(m_anim_path, m_anim_output); });
  }
}

} // namespace focal::view

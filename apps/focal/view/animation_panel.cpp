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
  key.focus = m_interaction.focus.value(m_now).value_or(resolve_focus(m_scene, *m_volume));
  key.rate = m_scene.dof.rate;
  key.frame = m_playback.shown;
  insert_keyframe(m_animation.keys, key);
}

void Viewer::scrub(double time) {
  if (m_animation.keys.empty()) throw InputError("viewer", "scrub", "add a keyframe first");
  const nlohmann::json doc = keyframes_to_animation(m_scene, m_animation.keys, m_animation.fps, four_d(m_loader));
  const Animation anim = parse_animation(doc, "viewer animation");
  const Scene at = parse_scene(frame_scene_json(anim, time), "viewer animation", anim.base_dir);
  m_animation.time = time;
  m_interaction.focus.cancel();
  m_scene.camera = at.camera;
  m_scene.dof.focus = at.dof.focus;
  m_scene.dof.rate = at.dof.rate;
  if (four_d(m_loader)) show_frame(at.volume.frame);
  camera_moved();
}

void Viewer::save_animation(const std::string& path) const {
  if (m_animation.keys.empty()) throw InputError(path, "no keyframes to save (add one first)");
  const nlohmann::json doc = keyframes_to_animation(m_scene, m_animation.keys, m_animation.fps, four_d(m_loader));
  parse_animation(doc, path); // what focal animate will read
  std::ofstream out(path);
  out << doc.dump(2) << "\n";
  if (!out) throw InputError(path, "cannot write the animation file");
}

void Viewer::export_animation(const std::string& animation, const std::string& output) {
  save_animation(animation);
  m_animation.export_error.reset();
  m_animation.exporter.start(animation, output);
}

void Viewer::update_animation() {
  if (const auto t = m_animation.preview_time(m_now)) scrub(*t);
  if (auto done = m_animation.exporter.poll()) {
    show_message(done->message, 8.0);
    m_animation.export_error = done->ok ? std::optional<std::string>() : done->message;
  }
}

void Viewer::draw_animation_panel() {
  AnimationState& a = m_animation;
  const double end = a.end();
  const auto guarded = [this](auto&& action) {
    try {
      action();
    } catch (const std::exception& e) {
      show_message(e.what(), 8.0);
    }
  };
  double t = a.time;
  ImGui::SetNextItemWidth(160);
  ImGui::InputDouble("time (s)", &t, 0.5, 1.0, "%.2f");
  a.time = std::max(0.0, t);
  ImGui::SameLine();
  if (ImGui::Button("Add keyframe")) guarded([&] { add_keyframe(a.time); });
  for (std::size_t i = 0; i < a.keys.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    if (ImGui::SmallButton("x")) {
      remove_keyframe(i);
      ImGui::PopID();
      break;
    }
    ImGui::SameLine();
    const ViewerKeyframe& k = a.keys[i];
    ImGui::Text("%.2f s  eye (%.0f, %.0f, %.0f)  R %.3g", k.time, k.camera.eye.x, k.camera.eye.y, k.camera.eye.z,
                k.rate);
    ImGui::PopID();
  }
  if (!a.keys.empty()) {
    float scrub_time = static_cast<float>(a.time);
    if (ImGui::SliderFloat("scrub", &scrub_time, 0.0f, static_cast<float>(end), "%.2f s"))
      guarded([&] { scrub(scrub_time); });
    if (ImGui::Button(a.previewing ? "Stop" : "Preview")) a.toggle_preview(m_now);
  }
  ImGui::SetNextItemWidth(120);
  ImGui::InputDouble("fps", &a.fps, 1.0, 5.0, "%.0f");
  a.fps = std::clamp(a.fps, 1.0, 240.0);
  ImGui::InputText("animation file", &a.path);
  ImGui::InputText("export to", &a.output);
  if (ImGui::Button("Save animation")) guarded([&] { save_animation(a.path); });
  ImGui::SameLine();
  if (a.exporter.running()) {
    ImGui::ProgressBar(static_cast<float>(a.exporter.progress()), ImVec2(-1, 0), "exporting");
  } else if (ImGui::Button("Export")) {
    guarded([&] { export_animation(a.path, a.output); });
  }
}

} // namespace focal::view

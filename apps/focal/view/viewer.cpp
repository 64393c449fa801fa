// The viewer's commands and its frame: loading, time series, render scheduling with
// reduced quality while the camera moves, and refinement when it stops.
#include "viewer.h"

#include "../raw_options.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>
#include <imgui.h>
#include <nlohmann/json.hpp>

#include <focal/core/error.h>
#include <focal/frame/focal_plane.h>
#include <focal/frame/pick_focus.h>
#include <focal/io/image_io.h>
#include <focal/io/scene_file.h>

namespace focal::view {

Viewer::Viewer(const ViewerOptions& options)
    : m_options(options),
      m_loader(app::to_read_options(options.scene.read)), m_quality{options.image_scale, options.interactive_scale,
                                                                    options.interactive_slices,
                                                                    options.interactive_preintegrated,
                                                                    options.moving_budget} {
  m_interaction.autofocus = options.autofocus;
  m_panels.show_panels = !options.no_panels;
  m_loader.open(options.scene);
}

void Viewer::install(OpenedScene opened) {
  auto volume = std::make_shared<const Volume>(std::move(opened.loaded.volume));
  Scene scene = std::move(opened.loaded.scene);
  // the viewer works on an explicit camera and focus, so a saved scene renders the same
  scene.camera = resolve_camera(scene, *volume);
  scene.camera_fit.reset();
  if (!scene.dof.focus) scene.dof.focus = resolve_focus(scene, *volume);
  m_scene = std::move(scene);
  m_home_camera = m_scene.camera;
  m_volume = volume;
  m_histogram = opened.histogram;
  m_playback.reset(opened.series.initial_frame);
  m_loader.set_series(std::move(opened.series), LoadedFrame{volume, opened.histogram});
  m_interaction.focus.cancel();
  m_panels.tf = {};
  m_status.load_error.clear();
  const bool panels = m_panels.show_panels;
  if (!m_layout.window_sized && !m_options.window) // the image 1:1 beside the panel, within a typical screen
    m_layout.window_request =
        glm::ivec2(std::min(m_scene.render.width + (panels ? static_cast<int>(k_panel_width) : 0), 1800),
                   std::min(std::max(m_scene.render.height, panels ? 760 : 1), 1100));
  m_layout.window_sized = true;
  if (m_scene.render.renderer == "gl") {
    try {
      set_renderer("gl");
    } catch (const InputError& e) {
      m_use_gl = false;
      m_scene.render.renderer = "cpu";
      m_status.show(fmt::format("GL renderer unavailable, using the CPU: {}", e.message()), m_now, 8.0);
    }
  }
}

void Viewer::update_frames() {
  if (m_loader.opening()) {
    try {
      if (auto opened = m_loader.take_opened()) install(std::move(*opened));
    } catch (const std::exception& e) {
      m_status.load_error = e.what();
      if (!m_volume) m_status.first_load_failed = true;
    }
  }
  if (!ready() || m_loader.frame_count() <= 1) return;
  const int count = m_loader.frame_count();
  try {
    const int wanted = m_playback.want(m_now, count);
    if (auto f = m_loader.frame(wanted)) { // also pages in the frame after it
      if (wanted != m_playback.shown) {
        m_playback.show_wanted(m_now);
        m_volume = f->volume;
        m_histogram = f->histogram;
        m_scene.volume = m_loader.series().source(m_playback.shown);
      }
    }
  } catch (const std::exception& e) {
    m_status.load_error = e.what();
    m_playback.fail();
  }
}

void Viewer::orbit(double yaw_deg, double pitch_deg) {
  m_scene.camera = view::orbit(m_scene.camera, yaw_deg, pitch_deg);
  camera_moved();
}

void Viewer::pan(glm::dvec2 image_pixels) {
  m_scene.camera = view::pan(m_scene.camera, image_pixels, m_scene.render.height);
  camera_moved();
}

void Viewer::zoom(double factor) {
  if (!(factor > 0.0)) throw InputError("viewer", "zoom", fmt::format("factor must be > 0, got {}", factor));
  m_scene.camera = dolly(m_scene.camera, 1.0 / factor);
  camera_moved();
}

void Viewer::reset_camera() {
  m_scene.camera = m_home_camera;
  camera_moved();
}

void Viewer::standard_view(NamedView view) {
  if (!m_volume) return;
  const double aspect = static_cast<double>(m_scene.render.width) / m_scene.render.height;
  m_scene.camera = fit_camera(m_volume->geometry.world_corners(), view, m_scene.camera.fov_y, aspect);
  camera_moved();
}

bool Viewer::click_focus(glm::dvec2 px) {
  if (!m_volume) return false;
  const auto hit = pick_focus(m_scene, *m_volume, px.x, px.y);
  const glm::dvec3 from = m_interaction.focus.value(m_now).value_or(resolve_focus(m_scene, *m_volume));
  FocusMarker& marker = m_interaction.marker;
  marker.shown_at = m_now;
  marker.hit = hit.has_value();
  if (!hit) { // mark the miss on the current focal plane
    const View view = View::make(m_scene.camera, m_scene.render.width, m_scene.render.height);
    marker.world = view.to_world(view.pixel_dir(px.x, px.y) * view.depth(from));
    return false;
  }
  marker.world = *hit;
  DofSettings& dof = m_scene.dof;
  if (m_interaction.plane.active()) { // the third point tilts the plane onto the three
    const auto picked = m_interaction.plane.add(*hit);
    if (!picked) return true;
    const std::array<glm::dvec3, 3>& points = *picked;
    DofSettings trial = dof;
    trial.enabled = true;
    trial.focal_plane = points;
    try {
      glm::dvec3 focus = *hit;
      resolve_focal_plane(trial, View::make(m_scene.camera, m_scene.render.width, m_scene.render.height), focus);
    } catch (const InputError& e) { // the click hit; the plane it completes is refused
      show_message(e.what());
      return true;
    }
    m_interaction.focus.cancel();
    dof.focal_plane = points, dof.focus.reset(), dof.tilt_x = dof.tilt_y = 0.0;
    return true;
  }
  if (dof.focal_plane) { // move the three-point plane along its normal through the click
    auto& p = *dof.focal_plane;
    const glm::dvec3 n = glm::normalize(glm::cross(p[1] - p[0], p[2] - p[0]));
    const glm::dvec3 offset = glm::dot(*hit - p[0], n) * n;
    for (glm::dvec3& q : p) q += offset;
    return true;
  }
  m_interaction.focus.start(from, *hit, m_now);
  dof.focus = *hit;
  return true;
}

void Viewer::set(const std::string& key, const std::string& value) {
  const Scene before = m_scene;
  apply_override(m_scene, key + "=" + value);
  if (m_volume) {
    if (m_scene.camera_fit) {
      m_scene.camera = resolve_camera(m_scene, *m_volume);
      m_scene.camera_fit.reset();
      camera_moved();
    }
    if (!m_scene.dof.focus) m_scene.dof.focus = resolve_focus(m_scene, *m_volume);
  }
  if (key.rfind("dof.focus", 0) == 0) m_interaction.focus.cancel();
  if (m_scene.render.renderer != before.render.renderer) {
    const std::string wanted = m_scene.render.renderer;
    m_scene.render.renderer = before.render.renderer;
    set_renderer(wanted);
  }
  const VolumeSource &a = before.volume, &b = m_scene.volume;
  if (a.path != b.path || a.demo != b.demo) {
    m_loader.open(m_scene);
  } else if (a.frame != b.frame && m_loader.series().files.empty()) {
    m_scene.volume.frame = a.frame; // shown once loaded
    show_frame(b.frame);
  }
}

void Viewer::set_renderer(const std::string& name) {
  check_renderer_name(name, "viewer", "renderer");
  if (name == "gl") {
    if (const auto error = m_renders.ensure_gl()) throw InputError("viewer", "renderer", *error);
  }
  m_use_gl = name == "gl";
  m_scene.render.renderer = name;
}

void Viewer::open(const std::string& path) {
  app::SceneOptions options;
  options.input = path;
  options.demo = path == "demo";
  options.read.max_memory = m_options.scene.read.max_memory; // not the raw layout or frame of the first input
  m_loader.open(options);
}

void Viewer::show_frame(int frame) { m_playback.request(frame, m_loader.frame_count()); }

void Viewer::screenshot(const std::string& path) const {
  if (m_schedule.shown().empty()) throw InputError(path, "nothing rendered yet");
  write_image(path, m_schedule.shown());
}

void Viewer::save_scene(const std::string& path) const {
  if (!ready()) throw InputError(path, "no scene loaded yet");
  save_scene_file(m_scene, path);
}

double Viewer::focus_depth() const {
  if (!m_volume) return 0.0;
  const View view = View::make(m_scene.camera, m_scene.render.width, m_scene.render.height);
  return view.depth(resolve_focus(m_scene, *m_volume));
}

bool Viewer::interactive() const { return m_interaction.moving(m_now) || ImGui::IsAnyItemActive(); }

bool Viewer::idle() const {
  return ready() && !m_loader.opening() && !m_loader.busy_seconds() && m_playback.settled() && !interactive() &&
         !m_interaction.motion.autofocus_pending() && !m_renders.busy() &&
         m_schedule.shows(render_key(render_scene(false), m_use_gl, m_volume.get())); // now, not as of the last frame
}

std::optional<std::string> Viewer::failure() const {
  if (m_status.first_load_failed) return m_status.load_error;
  if (!m_schedule.render_error().empty() && m_schedule.shows_full()) return m_schedule.render_error();
  return std::nullopt;
}

Scene Viewer::render_scene(bool interactive) const {
  Scene s = m_scene;
  if (const auto f = m_interaction.focus.value(m_now)) s.dof.focus = *f;
  return view::render_scene(std::move(s), m_volume.get(), m_quality, interactive);
}

void Viewer::schedule_render() {
  if (!m_volume) return;
  const std::optional<Scene> moving = interactive() ? std::optional(render_scene(true)) : std::nullopt;
  if (auto job = m_schedule.next(render_scene(false), moving, m_volume, m_use_gl)) m_renders.submit(std::move(*job));
}

void Viewer::receive_render() {
  auto out = m_renders.poll();
  if (!out) return;
  // the moving frames' reduction follows their times (a full-quality frame is never reduced)
  if (out->moving && out->error.empty())
    m_quality.moving = adapt_moving(m_quality.moving, out->seconds, m_quality.moving_budget);
  if (m_schedule.receive(std::move(*out))) m_texture.upload(m_schedule.shown());
}

void Viewer::frame(double now) {
  m_now = now;
  update_frames();
  if (ready()) {
    handle_input();
    if (m_interaction.motion.take_autofocus(m_now, m_interaction.controller.dragging()))
      click_focus({0.5 * m_scene.render.width, 0.5 * m_scene.render.height});
  }
  update_animation();
  receive_render(); // before the panels, so that the header names the image drawn this frame
  if (m_panels.show_panels) draw_panels();
  schedule_render();
  draw_image();
}

} // namespace focal::view

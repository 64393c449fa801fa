#pragma once
// The viewer's state and the commands that change it. Mouse, keyboard, panels and script
// steps all go through these methods, so a script exercises what a user does.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include <focal/scene/scene.h>

#include "animation_export.h"
#include "camera_controller.h"
#include "focus_animator.h"
#include "frame_loader.h"
#include "image_texture.h"
#include "keyframes.h"
#include "render_service.h"
#include "tf_editor.h"
#include "viewer_options.h"

namespace focal::view {

/// Width of the panel column on the right of the window (ImGui units).
inline constexpr float k_panel_width = 380.0f;

/// Where the rendered image sits in the window (ImGui coordinates).
struct ImageRect {
  glm::dvec2 origin{0.0}, size{1.0};
  /// Window point → continuous pixel of an image `w`×`h`.
  glm::dvec2 to_image(glm::dvec2 window, int w, int h) const { return (window - origin) / size * glm::dvec2(w, h); }
};

class Viewer {
public:
  explicit Viewer(const ViewerOptions& options);

  /// One UI frame: loads, input, panels, render scheduling and drawing (between ImGui's
  /// NewFrame and Render). `now` is seconds (wall clock, or frames/30 in script mode).
  void frame(double now);

  // --- commands ---------------------------------------------------------------------
  void orbit(double yaw_deg, double pitch_deg);
  void pan(glm::dvec2 image_pixels);
  void zoom(double factor);
  void reset_camera();
  void standard_view(NamedView view);
  /// Click to focus at a pixel of the full-size image: pick_focus, animated. Returns
  /// false when the ray never reaches opacity 0.5 (the focus stays).
  bool click_focus(glm::dvec2 image_pixel);
  /// The next three click_focus calls tilt the plane of focus onto their three points
  /// (dof.focal_plane) instead of moving the focus.
  void pick_plane() {
    m_picking_plane = true;
    m_plane_clicks.clear();
  }
  /// `set KEY VALUE`: apply_override on the scene (InputError on a bad key or value).
  void set(const std::string& key, const std::string& value);
  /// Switches the renderer by name ("cpu", "gl", "reference"); InputError saying why when
  /// GL cannot run on this window.
  void set_renderer(const std::string& name);
  void set_autofocus(bool on) { m_autofocus = on; }
  void open(const std::string& path);
  void show_frame(int frame);
  void play(bool on) { m_playing = on; }
  /// Writes the last full-quality render (PNG or EXR by extension). Needs idle().
  void screenshot(const std::string& path) const;
  void save_scene(const std::string& path) const;

  // --- animation (animation_panel.cpp; docs/animation.md) ----------------------------------
  /// Keyframes the current camera, focus, R and time-series frame at `time` seconds
  /// (replacing a key at that time).
  void add_keyframe(double time);
  void remove_keyframe(std::size_t index);
  const std::vector<ViewerKeyframe>& keyframes() const { return m_keyframes; }
  /// Shows the animation's state at `time`, as `focal animate` renders it. Needs a keyframe.
  void scrub(double time);
  /// Writes the keyframes as an animation file. Needs a keyframe.
  void save_animation(const std::string& path) const;
  /// Saves the animation to `animation` and runs `focal animate` on it in the background.
  void export_animation(const std::string& animation, const std::string& output);
  /// An export started by export_animation is still running.
  bool exporting() const { return m_export.running(); }
  /// The last export's error message, once it has failed.
  const std::optional<std::string>& export_error() const { return m_export_error; }

  // --- state -------------------------------------------------------------------------
  /// A scene and its volume are loaded.
  bool ready() const { return m_volume != nullptr; }
  /// A scene or volume is being opened (the previous one stays on screen meanwhile).
  bool opening() const { return m_loader.opening(); }
  /// Nothing left to do: no load, animation, playback or refinement pending, and the shown
  /// image is the full-quality render of the current state.
  bool idle() const;
  /// Fatal for scripts: the first load failed, or the last render failed.
  std::optional<std::string> failure() const;
  double focus_depth() const;
  /// The header of the view panel: the renderer of the image shown (until the first image
  /// arrives, the one drawing it), the image size and its render time ("rendering..." before).
  std::string header_text() const;
  int current_frame() const { return m_frame; }
  const Scene& scene() const { return m_scene; }
  bool show_panels = true;
  bool show_focal_plane = false; ///< the plane of focus drawn over the image
  /// A window size the viewer asks for once (the image plus the panel after the first load).
  std::optional<glm::ivec2> take_window_request();
  /// Still animating, loading or rendering: the UI loop should not sleep.
  bool busy() const;
  /// A render or a load is running on a worker.
  bool rendering() const { return m_renders.busy() || m_loader.busy_seconds().has_value(); }
  /// Shows `text` over the image for a few seconds (errors of UI actions).
  void show_message(std::string text, double seconds = 6.0) {
    m_message = std::move(text);
    m_message_until = m_now + seconds;
  }

private:
  void install(OpenedScene opened);
  void update_frames();
  void handle_input();
  void schedule_render();
  void receive_render();
  void layout();
  void draw_image();
  void draw_overlays();
  void draw_panels();
  void draw_view_panel();
  void draw_dof_panel();
  void draw_lens_panel();
  void draw_focal_plane();
  void draw_shading_panel();
  void draw_render_panel();
  void draw_series_panel();
  void draw_files_panel();
  void draw_animation_panel();
  void update_animation();
  void camera_moved();
  bool interactive() const;
  Scene render_scene(bool interactive) const;
  std::string render_key(const Scene& scene, bool gl) const;

  ViewerOptions m_options;
  FrameLoader m_loader;
  RenderService m_renders;
  ImageTexture m_texture;
  CameraController m_controller;
  FocusAnimator m_focus_animation;
  FocusMarker m_marker;
  TfEditorState m_tf_state;

  Scene m_scene;        ///< the current scene: explicit camera, dof.focus set
  Camera m_home_camera; ///< for reset
  std::shared_ptr<const Volume> m_volume;
  std::shared_ptr<const VolumeHistogram> m_histogram;
  int m_frame = 0, m_wanted_frame = 0;
  bool m_playing = false;
  double m_fps = 10.0, m_next_frame_time = 0.0;
  bool m_use_gl = false;
  bool m_autofocus = false;
  std::vector<glm::dvec3> m_plane_clicks; ///< picking a plane through three clicked points
  bool m_picking_plane = false;
  double m_image_scale = 1.0;

  double m_now = 0.0, m_last_motion = -1e9;
  bool m_motion_pending_autofocus = false;
  ImageRect m_rect;
  glm::dvec2 m_area_origin{0.0}, m_area_size{1.0}; ///< the render area (window minus panel)
  std::optional<glm::ivec2> m_window_request;
  bool m_window_sized = false, m_follow_window = false;
  std::uint64_t m_next_id = 1, m_shown_id = 0;
  std::string m_submitted_key, m_shown_key, m_full_key;
  std::map<std::uint64_t, std::string> m_key_of_job;
  Image m_shown; ///< the last finished render shown
  double m_render_seconds = 0.0;
  std::string m_render_backend;
  std::string m_render_error, m_load_error, m_message;
  double m_message_until = 0.0;
  std::string m_open_path, m_save_path = "scene.json", m_shot_path = "screenshot.png";
  bool m_first_load_failed = false;
  std::vector<ViewerKeyframe> m_keyframes;
  double m_anim_time = 0.0, m_anim_fps = 24.0, m_preview_start = 0.0;
  bool m_previewing = false;
  std::string m_anim_path = "animation.json", m_anim_output = "animation.mp4";
  AnimationExport m_export;
  std::optional<std::string> m_export_error;
};

} // namespace focal::view

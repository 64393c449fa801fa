#pragma once
// The viewer's state and the commands that change it. Mouse, keyboard, panels and script
// steps all go through these methods, so a script exercises what a user does.
#include <memory>
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include <focal/scene/scene.h>

#include "animation_state.h"
#include "frame_loader.h"
#include "frame_playback.h"
#include "image_layout.h"
#include "image_texture.h"
#include "interaction.h"
#include "panel_state.h"
#include "render_schedule.h"
#include "render_service.h"
#include "script_target.h"
#include "viewer_options.h"
#include "viewer_status.h"

namespace focal::view {

class Viewer final : public ScriptTarget {
public:
  explicit Viewer(const ViewerOptions& options);

  /// One UI frame: loads, input, panels, render scheduling and drawing (between ImGui's
  /// NewFrame and Render). `now` is seconds (wall clock, or frames/30 in script mode).
  void frame(double now);

  // --- commands (ScriptTarget) ---------------------------------------------------------
  void orbit(double yaw_deg, double pitch_deg) override;
  void pan(glm::dvec2 image_pixels) override;
  void zoom(double factor) override;
  void reset_camera() override;
  void standard_view(NamedView view) override;
  /// Click to focus at a pixel of the full-size image: pick_focus, animated. Returns
  /// false when the ray never reaches opacity 0.5 (the focus stays).
  bool click_focus(glm::dvec2 image_pixel) override;
  /// The next three click_focus calls tilt the plane of focus onto their three points
  /// (dof.focal_plane) instead of moving the focus.
  void pick_plane() override { m_interaction.plane.start(); }
  void set_show_focal_plane(bool on) override { m_panels.show_focal_plane = on; }
  /// `set KEY VALUE`: apply_override on the scene (InputError on a bad key or value).
  void set(const std::string& key, const std::string& value) override;
  /// Switches the renderer by name ("cpu", "gl", "reference"); InputError saying why when
  /// GL cannot run on this window.
  void set_renderer(const std::string& name) override;
  void set_autofocus(bool on) override { m_interaction.autofocus = on; }
  void open(const std::string& path) override;
  void show_frame(int frame) override;
  void play(bool on) override { m_playback.playing = on; }
  /// Writes the last full-quality render (PNG or EXR by extension). Needs idle().
  void screenshot(const std::string& path) const override;
  void save_scene(const std::string& path) const override;

  // --- animation (animation_panel.cpp; docs/animation.md) ----------------------------------
  /// Keyframes the current camera, focus, R and time-series frame at `time` seconds
  /// (replacing a key at that time).
  void add_keyframe(double time) override;
  void remove_keyframe(std::size_t index) override { m_animation.remove(index); }
  const std::vector<ViewerKeyframe>& keyframes() const { return m_animation.keys; }
  /// Shows the animation's state at `time`, as `focal animate` renders it. Needs a keyframe.
  void scrub(double time) override;
  /// Writes the keyframes as an animation file. Needs a keyframe.
  void save_animation(const std::string& path) const override;
  /// Saves the animation to `animation` and runs `focal animate` on it in the background.
  void export_animation(const std::string& animation, const std::string& output) override;
  /// An export started by export_animation is still running.
  bool exporting() const override { return m_animation.exporter.running(); }
  /// The last export's error message, once it has failed.
  std::optional<std::string> export_error() const override { return m_animation.export_error; }

  // --- state (ScriptTarget) ------------------------------------------------------------
  /// A scene and its volume are loaded.
  bool ready() const override { return m_volume != nullptr; }
  /// A scene or volume is being opened (the previous one stays on screen meanwhile).
  bool opening() const override { return m_loader.opening(); }
  /// Nothing left to do: no load, animation, playback or refinement pending, and the shown
  /// image is the full-quality render of the current state.
  bool idle() const override;
  /// Fatal for scripts: the first load failed, or the last render failed.
  std::optional<std::string> failure() const override;
  double focus_depth() const override;
  /// The header of the view panel: the renderer of the image shown (until the first image
  /// arrives, the one drawing it), the image size and its render time ("rendering..." before).
  std::string header_text() const override;
  int current_frame() const override { return m_playback.shown; }
  glm::ivec2 image_size() const override { return {m_scene.render.width, m_scene.render.height}; }
  const Scene& scene() const { return m_scene; }
  /// A window size the viewer asks for once (the image plus the panel after the first load).
  std::optional<glm::ivec2> take_window_request();
  /// Still animating, loading or rendering: the UI loop should not sleep.
  bool busy() const;
  /// A render or a load is running on a worker.
  bool rendering() const { return m_renders.busy() || m_loader.busy_seconds().has_value(); }
  /// Shows `text` over the image for a few seconds (errors of UI actions).
  void show_message(std::string text, double seconds = 6.0) { m_status.show(std::move(text), m_now, seconds); }

private:
  void install(OpenedScene opened);
  void update_frames();
  void handle_input();
  void handle_keys();
  void schedule_render();
  void receive_render();
  void layout();
  void draw_image();
  void draw_overlays();
  void draw_focus_marker();
  void draw_status_lines();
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
  void camera_moved() { m_interaction.camera_moved(m_now); }
  bool interactive() const;
  /// The scene to render now, at full quality or reduced while `interactive`.
  Scene render_scene(bool interactive) const;

  // the scene and its volume
  ViewerOptions m_options;
  Scene m_scene;        ///< the current scene: explicit camera, dof.focus set
  Camera m_home_camera; ///< for reset
  std::shared_ptr<const Volume> m_volume;
  std::shared_ptr<const VolumeHistogram> m_histogram;
  FrameLoader m_loader;
  FramePlayback m_playback;
  // rendering
  RenderService m_renders;
  RenderSchedule m_schedule;
  RenderQuality m_quality;
  bool m_use_gl = false;
  ImageTexture m_texture;
  // the user
  double m_now = 0.0; ///< seconds, as given to frame()
  Interaction m_interaction;
  ImageLayout m_layout;
  PanelState m_panels;
  ViewerStatus m_status;
  AnimationState m_animation;
};

} // namespace focal::view

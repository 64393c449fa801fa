#pragma once
// What a script drives: the viewer's commands and the state its waits and checks read. The
// viewer implements it; the script runner sees only this, so its steps are tested without a
// window (tests/viewer/script_runner_test.cpp).
#include <cstddef>
#include <optional>
#include <string>

#include <glm/vec2.hpp>

#include <focal/camera/camera.h>

namespace focal::view {

class ScriptTarget {
public:
  virtual ~ScriptTarget() = default;

  // --- state ---------------------------------------------------------------------------
  /// A scene and its volume are loaded.
  virtual bool ready() const = 0;
  /// A scene or volume is being opened.
  virtual bool opening() const = 0;
  /// Nothing left to do: the shown image is the full-quality render of the current state.
  virtual bool idle() const = 0;
  /// Fatal for scripts: the first load failed, or the last render failed.
  virtual std::optional<std::string> failure() const = 0;
  virtual int current_frame() const = 0;
  /// The full-size image, pixels (scene render.width × render.height).
  virtual glm::ivec2 image_size() const = 0;
  virtual double focus_depth() const = 0;
  virtual std::string header_text() const = 0;
  virtual bool exporting() const = 0;
  virtual std::optional<std::string> export_error() const = 0;

  // --- commands ------------------------------------------------------------------------
  virtual void orbit(double yaw_deg, double pitch_deg) = 0;
  virtual void pan(glm::dvec2 image_pixels) = 0;
  virtual void zoom(double factor) = 0;
  virtual void reset_camera() = 0;
  virtual void standard_view(NamedView view) = 0;
  /// False when the ray of the pixel never reaches opacity 0.5.
  virtual bool click_focus(glm::dvec2 image_pixel) = 0;
  virtual void pick_plane() = 0;
  virtual void set_show_focal_plane(bool on) = 0;
  virtual void set(const std::string& key, const std::string& value) = 0;
  virtual void set_renderer(const std::string& name) = 0;
  virtual void set_autofocus(bool on) = 0;
  virtual void open(const std::string& path) = 0;
  virtual void show_frame(int frame) = 0;
  virtual void play(bool on) = 0;
  virtual void screenshot(const std::string& path) const = 0;
  virtual void save_scene(const std::string& path) const = 0;
  virtual void add_keyframe(double time) = 0;
  virtual void remove_keyframe(std::size_t index) = 0;
  virtual void scrub(double time) = 0;
  virtual void save_animation(const std::string& path) const = 0;
  virtual void export_animation(const std::string& animation, const std::string& output) = 0;
};

} // namespace focal::view

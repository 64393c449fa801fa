#pragma once
// Camera motion of the viewer: orbit about the target, pan in the image plane, dolly
// towards the target. Pure functions on focal::Camera, so the script steps and the mouse
// share one code path; the focus point is world space and is not touched (paper §4:
// its view depth z_f follows the camera, so the focus stays on the object).
#include <glm/vec2.hpp>

#include <focal/camera/camera.h>

namespace focal::view {

/// Rotates the eye about the target as if the volume were grabbed and turned with the
/// mouse: `yaw_deg` about the camera's up axis (positive: the volume turns right, the eye
/// moves left), then `pitch_deg` about its right axis (positive: the eye moves up).
Camera orbit(const Camera& camera, double yaw_deg, double pitch_deg);

/// Moves eye and target together so the target plane slides by (dx, dy) pixels of an image
/// `image_height` pixels high (positive dx: content follows the mouse to the right).
Camera pan(const Camera& camera, glm::dvec2 pixels, int image_height);

/// Scales the eye–target distance by `factor` (< 1 moves closer); kept above a small minimum.
Camera dolly(const Camera& camera, double factor);

/// An orthonormal up vector (the one View::make uses) for the camera.
glm::dvec3 true_up(const Camera& camera);

/// Which mouse drag does what (README "Viewer"): left orbit, middle or shift+left pan,
/// wheel zoom, right or ctrl+left click to focus.
enum class DragMode { none, orbit, pan };

/// Mouse-drag state in window coordinates; degrees per pixel for orbit.
class CameraController {
public:
  /// Starts a drag at `mouse` in `mode`.
  void begin(DragMode mode, glm::dvec2 mouse);
  /// Applies the motion since the last call to `camera`; returns true when it changed.
  bool drag(Camera& camera, glm::dvec2 mouse, int image_height, double display_scale);
  void end() { m_mode = DragMode::none; }
  bool dragging() const { return m_mode != DragMode::none; }
  DragMode mode() const { return m_mode; }

  double degrees_per_pixel = 0.4;

private:
  DragMode m_mode = DragMode::none;
  glm::dvec2 m_last{0.0};
};

} // namespace focal::view

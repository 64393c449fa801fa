#pragma once
// The viewer's interaction state: the mouse drag, the focus glide and its marker, the
// three-point plane pick, and when the camera last moved (for the refinement and autofocus
// that follow once it settles).
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "camera_controller.h"
#include "focus_animator.h"

namespace focal::view {

/// No input for this long: render at full quality (and autofocus), seconds.
inline constexpr double k_settle_seconds = 0.25;

/// Picking a plane of focus through three clicked points.
class PlanePicker {
public:
  /// The next three points make the plane (forgetting any picked before).
  void start() {
    m_active = true;
    m_points.clear();
  }
  void cancel() { m_active = false; }
  bool active() const { return m_active; }
  /// Points picked so far.
  std::size_t count() const { return m_points.size(); }
  /// Adds a picked point; the third returns the three and ends the pick.
  std::optional<std::array<glm::dvec3, 3>> add(glm::dvec3 point);

private:
  bool m_active = false;
  std::vector<glm::dvec3> m_points;
};

/// When the camera last moved, and whether an autofocus is owed once it settles.
class CameraMotion {
public:
  /// The camera moved at `now`; `autofocus`: refocus on the image centre once it settles.
  void moved(double now, bool autofocus) {
    m_last = now;
    m_pending_autofocus = autofocus;
  }
  /// Moved less than k_settle_seconds ago.
  bool settling(double now) const { return now - m_last < k_settle_seconds; }
  bool autofocus_pending() const { return m_pending_autofocus; }
  /// True once when the owed autofocus is due: no drag, and settled.
  bool take_autofocus(double now, bool dragging);

private:
  double m_last = -1e9;
  bool m_pending_autofocus = false;
};

struct Interaction {
  CameraController controller;
  FocusAnimator focus;
  FocusMarker marker;
  PlanePicker plane;
  CameraMotion motion;
  bool autofocus = false; ///< refocus on the image centre after camera moves

  /// The camera moved at `now` (a drag, a script step, a scrub).
  void camera_moved(double now) { motion.moved(now, autofocus && !plane.active()); }
  /// Dragging, settling or gliding: render at reduced quality.
  bool moving(double now) const { return controller.dragging() || motion.settling(now) || focus.active(now); }
};

} // namespace focal::view

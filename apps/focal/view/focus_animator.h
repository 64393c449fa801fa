#pragma once
// Smooth focus changes: the world-space focus point is interpolated over ~0.3 s
// with smoothstep easing, so the focal plane glides to the clicked object instead of
// jumping; a marker shows where the click landed for a moment.
#include <optional>

#include <glm/vec3.hpp>

namespace focal::view {

class FocusAnimator {
public:
  /// Starts gliding from `from` to `to` at time `now` (seconds).
  void start(glm::dvec3 from, glm::dvec3 to, double now, double duration = 0.3);
  /// The focus at `now` while gliding; nullopt when no animation runs (then the scene's
  /// dof.focus holds the target already).
  std::optional<glm::dvec3> value(double now) const;
  bool active(double now) const { return m_active && now < m_start + m_duration; }
  /// Ends the animation (e.g. when the user types a focus by hand).
  void cancel() { m_active = false; }
  glm::dvec3 target() const { return m_to; }

private:
  bool m_active = false;
  glm::dvec3 m_from{0.0}, m_to{0.0};
  double m_start = 0.0, m_duration = 0.3;
};

/// Where the last click-to-focus landed, shown for `duration` seconds.
struct FocusMarker {
  glm::dvec3 world{0.0};
  double shown_at = -1e9;
  double duration = 1.2;
  bool hit = true; ///< false: the ray missed (drawn as a cross)
  /// 1 → 0 over the marker's life; 0 when hidden.
  float fade(double now) const;
};

} // namespace focal::view

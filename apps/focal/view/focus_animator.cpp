#include "focus_animator.h"

#include <algorithm>

namespace focal::view {

void FocusAnimator::start(glm::dvec3 from, glm::dvec3 to, double now, double duration) {
  m_from = from;
  m_to = to;
  m_start = now;
  m_duration = std::max(duration, 1e-6);
  m_active = true;
}

std::optional<glm::dvec3> FocusAnimator::value(double now) const {
  if (!m_active) return std::nullopt;
  const double t = std::clamp((now - m_start) / m_duration, 0.0, 1.0);
  if (t >= 1.0) return std::nullopt;
  const double eased = t * t * (3.0 - 2.0 * t); // smoothstep: no jerk at either end
  return m_from + (m_to - m_from) * eased;
}

float FocusMarker::fade(double now) const {
  const double age = now - shown_at;
  if (age < 0.0 || age > duration) return 0.0f;
  return static_cast<float>(1.0 - age / duration);
}

} // namespace focal::view

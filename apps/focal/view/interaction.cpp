#include "interaction.h"

namespace focal::view {

std::optional<std::array<glm::dvec3, 3>> PlanePicker::add(glm::dvec3 point) {
  m_points.push_back(point);
  if (m_points.size() < 3) return std::nullopt;
  m_active = false;
  const std::array<glm::dvec3, 3> points{m_points[0], m_points[1], m_points[2]};
  m_points.clear();
  return points;
}

bool CameraMotion::take_autofocus(double now, bool dragging) {
  if (!m_pending_autofocus || dragging || settling(now)) return false;
  m_pending_autofocus = false;
  return true;
}

} // namespace focal::view

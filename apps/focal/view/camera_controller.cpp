#include "camera_controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace focal::view {

namespace {

// Rodrigues' rotation of v about the unit axis by `degrees`.
glm::dvec3 rotate(glm::dvec3 v, glm::dvec3 axis, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  const double c = std::cos(a), s = std::sin(a);
  return v * c + glm::cross(axis, v) * s + axis * glm::dot(axis, v) * (1.0 - c);
}

} // namespace

glm::dvec3 true_up(const Camera& camera) {
  const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, camera.up));
  return glm::cross(right, forward);
}

Camera orbit(const Camera& camera, double yaw_deg, double pitch_deg) {
  Camera out = camera;
  glm::dvec3 up = true_up(camera);
  glm::dvec3 offset = camera.eye - camera.target;
  // negative angles: the volume follows the mouse (eye moves left for a drag to the right)
  offset = rotate(offset, up, -yaw_deg);
  const glm::dvec3 right = glm::normalize(glm::cross(-offset, up));
  offset = rotate(offset, right, -pitch_deg);
  up = rotate(up, right, -pitch_deg);
  out.eye = camera.target + offset;
  out.up = glm::normalize(up);
  return out;
}

Camera pan(const Camera& camera, glm::dvec2 pixels, int image_height) {
  const double distance = glm::length(camera.target - camera.eye);
  const double tan_half = std::tan(camera.fov_y * std::numbers::pi / 360.0);
  // world length of one pixel on the target plane (docs/design.md §1: pixels = length·s/z)
  const double per_pixel = distance * tan_half / (0.5 * std::max(image_height, 1));
  const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::dvec3 up = glm::cross(right, forward);
  const glm::dvec3 shift = (-pixels.x * right + pixels.y * up) * per_pixel;
  Camera out = camera;
  out.eye += shift;
  out.target += shift;
  return out;
}

Camera dolly(const Camera& camera, double factor) {
  const glm::dvec3 offset = camera.eye - camera.target;
  const double distance = glm::length(offset);
  const double next = std::max(distance * factor, 1e-3 * std::max(distance, 1e-6));
  Camera out = camera;
  out.eye = camera.target + offset * (next / distance);
  return out;
}

void CameraController::begin(DragMode mode, glm::dvec2 mouse) {
  m_mode = mode;
  m_last = mouse;
}

bool CameraController::drag(Camera& camera, glm::dvec2 mouse, int image_height, double display_scale) {
  const glm::dvec2 delta = mouse - m_last;
  m_last = mouse;
  if (m_mode == DragMode::none || (delta.x == 0.0 && delta.y == 0.0)) return false;
  if (m_mode == DragMode::orbit)
    camera = orbit(camera, delta.x * degrees_per_pixel, delta.y * degrees_per_pixel);
  else // window pixels → image pixels, so the content follows the mouse exactly
    camera = pan(camera, delta * display_scale, image_height);
  return true;
}

} // namespace focal::view

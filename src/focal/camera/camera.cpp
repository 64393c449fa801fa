#include <focal/camera/camera.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace focal {

View View::make(const Camera& camera, int width, int height) {
  View v;
  v.eye = camera.eye;
  const glm::dvec3 forward = glm::normalize(camera.target - camera.eye);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, camera.up));
  const glm::dvec3 up = glm::cross(right, forward);
  // rows of the rotation are the view axes expressed in world space
  v.world_to_view_rot = glm::transpose(glm::dmat3(right, up, -forward));
  v.width = width;
  v.height = height;
  v.tan_half_fov = std::tan(camera.fov_y * std::numbers::pi / 360.0);
  v.aspect = static_cast<double>(width) / static_cast<double>(height);
  v.pixels_per_unit = (height * 0.5) / v.tan_half_fov;
  v.shift_x = camera.shift_x;
  v.shift_y = camera.shift_y;
  return v;
}

View View::halved() const {
  // pixel_dir maps continuous x to view x = 2x·T·a/W − T·a·(1 − 2·shift_x); the coarse view
  // must map x/2 to the same, and likewise y (T = tan_half_fov, a = aspect)
  View v = *this;
  v.width = (width + 1) / 2;
  v.height = (height + 1) / 2;
  v.tan_half_fov = tan_half_fov * 2.0 * v.height / height;
  v.aspect = static_cast<double>(v.width) / v.height;
  v.shift_x = 0.5 - 0.5 * (tan_half_fov * aspect) / (v.tan_half_fov * v.aspect) * (1.0 - 2.0 * shift_x);
  v.shift_y = -0.5 + 0.5 * tan_half_fov / v.tan_half_fov * (1.0 + 2.0 * shift_y);
  v.pixels_per_unit = pixels_per_unit / 2.0;
  return v;
}

glm::dvec3 View::to_world(glm::dvec3 view) const { return eye + glm::transpose(world_to_view_rot) * view; }

glm::dvec3 View::pixel_dir(double x, double y) const {
  // a shift of s image widths moves the window by 2s in normalised device coordinates
  const double ndc_x = 2.0 * (x + 0.5) / width - 1.0 + 2.0 * shift_x;
  const double ndc_y = 1.0 - 2.0 * (y + 0.5) / height + 2.0 * shift_y;
  return {ndc_x * tan_half_fov * aspect, ndc_y * tan_half_fov, -1.0};
}

glm::dvec2 View::project(glm::dvec3 p) const {
  const double z = -p.z;
  const double ndc_x = p.x / (z * tan_half_fov * aspect) - 2.0 * shift_x;
  const double ndc_y = p.y / (z * tan_half_fov) - 2.0 * shift_y;
  // inverse of pixel_dir with the +0.5 centre convention: continuous coordinate of centres
  return {(ndc_x + 1.0) * 0.5 * width, (1.0 - ndc_y) * 0.5 * height};
}

glm::dvec2 View::optical_centre() const { return project({0.0, 0.0, -1.0}); }

Camera fit_camera(const std::array<glm::dvec3, 8>& corners, NamedView view, double fov_y, double aspect) {
  glm::dvec3 center(0.0);
  for (const auto& c : corners) center += c / 8.0;
  glm::dvec3 dir{0.0, 1.0, 0.0}, up{0.0, 0.0, 1.0}; // dir: from the target towards the eye
  switch (view) {
  case NamedView::anterior: dir = {0, 1, 0}; break;
  case NamedView::posterior: dir = {0, -1, 0}; break;
  case NamedView::left: dir = {-1, 0, 0}; break;
  case NamedView::right: dir = {1, 0, 0}; break;
  case NamedView::superior: dir = {0, 0, 1}, up = {0, 1, 0}; break;
  case NamedView::inferior: dir = {0, 0, -1}, up = {0, 1, 0}; break;
  }
  // the nearest eye distance at which every corner projects inside the image (5 % margin)
  const glm::dvec3 right = glm::normalize(glm::cross(-dir, up));
  const glm::dvec3 true_up = glm::cross(right, -dir);
  const double tan_y = std::tan(fov_y * std::numbers::pi / 360.0) * 0.95;
  const double tan_x = tan_y * aspect;
  double distance = 0.0;
  for (const auto& c : corners) {
    const glm::dvec3 d = c - center;
    const double toward = glm::dot(d, dir);
    distance = std::max(
        {distance, toward + std::abs(glm::dot(d, right)) / tan_x, toward + std::abs(glm::dot(d, true_up)) / tan_y});
  }
  Camera cam;
  cam.target = center;
  cam.eye = center + dir * distance;
  cam.up = up;
  cam.fov_y = fov_y;
  return cam;
}

} // namespace focal

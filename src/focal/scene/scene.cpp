#include <focal/scene/scene.h>

namespace focal {

Camera resolve_camera(const Scene& scene, const Volume& volume) {
  if (!scene.camera_fit) return scene.camera;
  const double aspect = static_cast<double>(scene.render.width) / scene.render.height;
  Camera fitted = fit_camera(volume.geometry.world_corners(), *scene.camera_fit, scene.camera.fov_y, aspect);
  fitted.shift_x = scene.camera.shift_x;
  fitted.shift_y = scene.camera.shift_y;
  return fitted;
}

glm::dvec3 resolve_focus(const Scene& scene, const Volume& volume) {
  return scene.dof.focus ? *scene.dof.focus : volume.geometry.world_center();
}

double resolve_slice_distance(const Scene& scene, const Volume& volume) {
  return scene.render.slice_distance > 0.0 ? scene.render.slice_distance : 0.5 * volume.geometry.min_spacing();
}

double resolve_reference_length(const Scene& scene, const Volume& volume) {
  const auto& l = scene.transfer_function.reference_length;
  return l && *l > 0.0 ? *l : volume.geometry.min_spacing();
}

} // namespace focal

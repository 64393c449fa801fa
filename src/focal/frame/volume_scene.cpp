#include <focal/frame/volume_scene.h>

#include <algorithm>
#include <cmath>

#include <focal/frame/pick_focus.h>

namespace focal {

Scene default_scene_base(const VolumeSource& source) {
  Scene scene;
  scene.volume = source;
  scene.camera_fit = NamedView::anterior;
  scene.shading.model = ShadingModel::phong;
  scene.dof.enabled = true;
  scene.dof.mode = DofMode::calibrated;
  return scene;
}

std::vector<TfPoint> default_tf_points(const ValueRange& range) {
  const double lo = range.min, hi = range.max;
  return {{lo + 0.25 * (hi - lo), {1, 1, 1, 0}}, {hi, {1, 1, 1, 0.6f}}};
}

std::optional<glm::dvec3> centre_focus(const Scene& scene, const Volume& volume) {
  return pick_focus(scene, volume, 0.5 * scene.render.width, 0.5 * scene.render.height);
}

double default_rate(const Scene& scene, const Volume& volume) {
  const View view = View::make(resolve_camera(scene, volume), scene.render.width, scene.render.height);
  const double z_f = view.depth(resolve_focus(scene, volume));
  // ρ = R·|z − z_f|·s/z (pixels); the largest ρ per unit R over the corners in front of the camera
  double per_rate = 0.0;
  for (const glm::dvec3& corner : volume.geometry.world_corners()) {
    const double z = view.depth(corner);
    if (z > 0.0) per_rate = std::max(per_rate, std::abs(z - z_f) * view.pixels_per_unit / z);
  }
  if (per_rate <= 0.0) return 0.0;
  return k_default_blur_fraction * scene.render.height / per_rate;
}

void complete_scene_for_volume(Scene& scene, const Volume& volume, VolumeDefaults which) {
  if (which.transfer_function) scene.transfer_function.tf1d.points = default_tf_points(volume.range);
  if (which.focus)
    if (const auto focus = centre_focus(scene, volume)) scene.dof.focus = *focus;
  if (which.rate) scene.dof.rate = default_rate(scene, volume);
}

Scene default_scene_for_volume(const Volume& volume, const VolumeSource& source) {
  Scene scene = default_scene_base(source);
  complete_scene_for_volume(scene, volume);
  return scene;
}

} // namespace focal

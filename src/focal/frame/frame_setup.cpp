#include <focal/frame/frame_setup.h>

#include <cmath>
#include <fmt/format.h>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <focal/core/check.h>
#include <focal/core/error.h>
#include <focal/frame/occlusion_cone.h>
#include <focal/scene/scene_keys.h>

namespace focal {

namespace {
void require(bool ok, const char* parameter, const std::string& message) {
  if (!ok) throw InputError("render", parameter, message);
}
bool finite3(glm::dvec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The DOF filters of a frame whose view, plan, plane, mode, grid and lens rate are set: the
// per-slice radii (fronto-parallel plane) or the tilted schedule.
void set_dof_filters(FrameSetup& f) {
  const double aperture = f.lens.rate * f.plan.focus_depth; // a = R·z_f
  if (f.plane.tilted()) {
    f.filters = tilted_filters(f.plan, f.view, f.plane, aperture, f.mode, f.grid);
    return;
  }
  DofSettings lens_dof;
  lens_dof.mode = f.mode;
  lens_dof.grid = f.grid;
  lens_dof.rate = f.lens.rate;
  SliceFilters& filters = f.filters.emplace<SliceFilters>(slice_filters(f.plan, lens_dof, f.view.pixels_per_unit,
                                                                        k_calibrated_merge_variance,
                                                                        k_calibrated_merge_fraction, f.blur_levels));
  // A CoC wider than the image blurs a slice over all of it already; clamping ρ_k and the
  // grid radius at the image diagonal changes no visible result but keeps the filter
  // offsets finite (a huge R, or slices just in front of a camera inside the volume,
  // where ρ = R·|z − z_f|·s/z grows without bound).
  const double diagonal = std::hypot(double(f.view.width), double(f.view.height));
  bool clamped = false;
  for (auto* list : {&filters.radius, &filters.dilation})
    for (double& rho : *list)
      if (!(rho <= diagonal)) rho = diagonal, clamped = true;
  if (clamped)
    f.warnings.push_back(fmt::format("dof.R: the circle of confusion of some slices exceeds the image diagonal "
                                     "({:.0f} pixels) and is clamped to it",
                                     diagonal));
}
} // namespace

double gradient_magnitude_limit(const Volume& volume) {
  const double span = volume.range.max - volume.range.min;
  return std::sqrt(3.0) * (span > 0.0 ? span : 1.0) / (2.0 * volume.geometry.min_spacing());
}

double pixel_dir_length(const View& view, double x, double y) { return glm::length(view.pixel_dir(x, y)); }

namespace {
SampleShading sample_shading(const Scene& scene, const Volume& volume, const TfLut& lut) {
  SampleShading s;
  s.settings = scene.shading;
  s.phong = scene.shading.model == ShadingModel::phong;
  s.tf_2d = lut.is_2d();
  s.needs_gradient = s.phong || s.tf_2d;
  s.precomputed_gradients = s.needs_gradient && scene.shading.gradients == GradientMode::precomputed;
  s.reference_length = resolve_reference_length(scene, volume);
  const double span = volume.range.max - volume.range.min;
  s.min_gradient = k_min_gradient_fraction * (span > 0.0 ? span : 1.0) / volume.geometry.min_spacing();
  s.gradient_to_world = glm::inverse(glm::transpose(volume.geometry.direction));
  return s;
}
} // namespace

FrameSetup prepare_frame(const Scene& scene, const Volume& volume) {
  // every key's own range (the key table: the same check as the scene reader's)
  SceneKeys::builtin().validate(scene, "render");
  const auto& r = scene.render;
  require(volume.geometry.voxel_count() > 0, "volume", "the volume has no voxels");
  const Camera camera = resolve_camera(scene, volume);
  require(finite3(camera.eye) && finite3(camera.target) && finite3(camera.up), "camera",
          "eye, target and up must be finite");
  require(glm::length(camera.target - camera.eye) > 0.0, "camera.eye", "must differ from camera.target");
  require(glm::length(glm::cross(camera.target - camera.eye, camera.up)) >
              1e-9 * glm::length(camera.target - camera.eye),
          "camera.up", "must not be parallel to the view direction");
  const auto& dof = scene.dof;

  FrameSetup f;
  f.view = View::make(camera, r.width, r.height);
  f.focus = resolve_focus(scene, volume);
  require(finite3(f.focus), "dof.focus", "must be finite");
  if (dof.enabled) f.plane = resolve_focal_plane(dof, f.view, f.focus); // three points move the focus
  double focus_depth = f.view.depth(f.focus);
  if (!(focus_depth > 0.0) && !dof.enabled) {
    // without DOF the focus only anchors the slices: anchor them at the view depth of the
    // volume's centre instead of rejecting a focus the user does not use
    f.focus = volume.geometry.world_center();
    focus_depth = std::max(f.view.depth(f.focus), 1e-9);
  }
  require(focus_depth > 0.0, "dof.focus",
          fmt::format("is behind the camera (view depth {:.4g}); focus on a point in front of it", focus_depth));
  if (!f.plane.tilted()) f.plane = FocalPlane{focus_depth, 0.0, 0.0};
  const double delta = resolve_slice_distance(scene, volume);
  f.plan = plan_slices(f.view, volume.geometry, focus_depth, delta, k_max_slices);
  f.dof = dof.enabled;
  f.mode = dof.mode;
  f.grid = dof.grid;
  f.lens = describe_lens(dof, f.plan.focus_depth, camera.fov_y);
  f.cull_occluded = r.cull_occluded;
  f.blur_levels = r.cull_occluded ? 0 : r.blur_levels;
  f.coarse_shading = r.coarse_shading;
  if (f.dof) set_dof_filters(f);
  if (f.dof) f.chromatic = {dof.axial_ca, dof.lateral_ca};
  f.reference = {r.lens_samples, r.lens_noise, r.seed, dof.aperture};
  f.gl = {r.gl_half_float, r.gl_hardware_filter, r.gl_separable_blur};
  f.lut = make_tf_lut(scene.transfer_function, volume.range.min, volume.range.max, gradient_magnitude_limit(volume));
  if (r.classification == Classification::preintegrated) f.preint = make_preintegrated_tf(f.lut);
  if (scene.shading.occlusion != OcclusionModel::none) {
    const double tilt = occlusion_light_tilt(scene.shading);
    require(tilt + scene.shading.occlusion_angle < 90.0, "shading.occlusion_light",
            fmt::format("is {:.4g}° from the view axis: with shading.occlusion_angle {:.4g}° the cone must stay "
                        "under 90° from it (the viewer's side of every slice)",
                        tilt, scene.shading.occlusion_angle));
  }
  f.shading = sample_shading(scene, volume, f.lut);
  f.shading.preintegrated = !f.preint.empty();
  return f;
}

FrameSetup without_blur_levels(const FrameSetup& frame) {
  FrameSetup f = frame;
  f.blur_levels = 0;
  if (f.dof) {
    set_dof_filters(f);
    f.warnings = frame.warnings; // the same CoCs, the same clamping
  }
  return f;
}

FrameSetup channel_frame(const FrameSetup& frame, const Volume& volume, int channel) {
  FOCAL_CHECK(channel >= 0 && channel < 3);
  const double sign = 1.0 - channel; // red +1, green 0, blue −1
  const double scale = 1.0 + sign * frame.chromatic.axial;
  FrameSetup f = frame;
  f.channel = {channel, 1.0 + sign * frame.chromatic.lateral};
  if (scale == 1.0) return f;
  const double aperture = frame.lens.rate * frame.plan.focus_depth;
  f.focus = f.view.eye + scale * (frame.focus - f.view.eye);
  f.plane = frame.plane.scaled(scale);
  f.plan = plan_slices(f.view, volume.geometry, frame.plan.focus_depth * scale, frame.plan.delta, k_max_slices);
  f.lens.rate = aperture / f.plan.focus_depth; // the same aperture focused elsewhere
  f.warnings.clear();
  set_dof_filters(f);
  return f;
}

} // namespace focal

#pragma once
// Everything a render needs besides the voxels: the typed form of a scene file.
#include <optional>
#include <string>

#include <focal/camera/camera.h>
#include <focal/scene/dof_settings.h>
#include <focal/scene/render_settings.h>
#include <focal/scene/shading_settings.h>
#include <focal/volume/transfer_function.h>
#include <focal/volume/volume.h>

namespace focal {

/// Where the voxels come from.
struct VolumeSource {
  std::string path;  ///< file or DICOM folder; empty with `demo`
  int frame = 0;     ///< frame of a time series
  bool demo = false; ///< the built-in procedural demo volume
};

struct Scene {
  VolumeSource volume;
  TransferFunction transfer_function;
  ShadingSettings shading;
  Camera camera;
  /// When set, the camera is fitted to the volume from this side at render time
  /// (camera.fov_y is kept; eye/target/up are replaced).
  std::optional<NamedView> camera_fit;
  DofSettings dof;
  RenderSettings render;
};

/// The camera to use for `volume`: scene.camera, or the fit when camera_fit is set.
Camera resolve_camera(const Scene& scene, const Volume& volume);
/// The focus point in world space: dof.focus, or the volume's centre.
glm::dvec3 resolve_focus(const Scene& scene, const Volume& volume);
/// Slice distance in world units: render.slice_distance or half the smallest spacing (docs/design.md §3).
double resolve_slice_distance(const Scene& scene, const Volume& volume);
/// Reference length ℓ_ref: transfer_function.reference_length or the smallest spacing.
double resolve_reference_length(const Scene& scene, const Volume& volume);

} // namespace focal

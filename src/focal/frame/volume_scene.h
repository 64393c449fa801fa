#pragma once
// The scene a bare volume opens with (`focal render VOLUME`, `focal view VOLUME`,
// focal.Scene.for_volume): what every front end shows before the user has chosen anything.
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include <focal/scene/scene.h>
#include <focal/volume/volume.h>

namespace focal {

/// Largest circle of confusion of the default lens, as a fraction of the image height: the
/// blur of the volume's corner farthest from the focal plane (docs/design.md §4, ρ).
inline constexpr double k_default_blur_fraction = 0.015;

/// A bare volume's settings that do not depend on its voxels: Phong shading, the camera
/// fitted from the anterior side, calibrated depth of field on (its focus and R are filled
/// in by focus_scene_on_volume once the camera and TF are final).
Scene default_scene_base(const VolumeSource& source);

/// The 1D TF points of a bare volume: a white ramp from transparent at a quarter of the
/// value range to alpha 0.6 at its maximum.
std::vector<TfPoint> default_tf_points(const ValueRange& range);

/// The centre pixel's focus point (the --focus-pixel rule, frame/pick_focus.h); nullopt
/// when that ray never reaches opacity 0.5.
std::optional<glm::dvec3> centre_focus(const Scene& scene, const Volume& volume);

/// The R whose circle of confusion at the volume's corner farthest from the focal plane is
/// k_default_blur_fraction of the image height, for the scene's camera and focus.
double default_rate(const Scene& scene, const Volume& volume);

/// What a scene for a volume leaves to the volume, and which of it to fill in.
struct VolumeDefaults {
  bool transfer_function = true; ///< default_tf_points (the TF's other keys are kept)
  bool focus = true;             ///< centre_focus (unchanged when the centre ray hits nothing)
  bool rate = true;              ///< default_rate
};

/// Fills in the chosen defaults of `scene` for `volume`, in order TF, focus, R (the focus
/// depends on the TF, R on the focus).
void complete_scene_for_volume(Scene& scene, const Volume& volume, VolumeDefaults which = {});

/// default_scene_base completed for `volume`: what `focal render VOLUME` renders.
Scene default_scene_for_volume(const Volume& volume, const VolumeSource& source = {});

} // namespace focal

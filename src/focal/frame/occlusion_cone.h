#pragma once
// The light cone of directional occlusion shading (Schott et al. 2009; docs/design.md §2.1),
// shared by the slice renderer's gather and the reference's Monte Carlo estimate: a cone of
// half-angle θ around the direction from a sample toward the light (the eye, or a light on
// the viewer's side: multidirectional occlusion, Šoltészová et al. 2010), whose transmittance
// to the volume's edge scales the sample's colour.
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <focal/scene/shading_settings.h>

namespace focal {

struct OcclusionCone {
  bool enabled = false;     ///< shading.occlusion is not none
  double tan_theta = 0.0;   ///< tan θ: the cone's radius per unit distance along its axis
  double path_factor = 1.0; ///< c̄: the mean path length through a slab, over the cone, per unit thickness
  float strength = 1.0f;    ///< the colour is scaled by 1 − strength·(1 − O)
  bool rays = false;        ///< shading.occlusion_gather is rays: one buffer per tap
  /// The light's offset from a pixel's ray toward the eye, per unit of view depth (x right,
  /// y up): shading.occlusion_light's (x/z, y/z); zero for the headlight. The cone's axis at a
  /// sample at view depth z on the ray dir (z = −1, §1) is −dir + (shear, 0).
  glm::dvec2 shear{0.0};
  /// The gather's taps, in pixel axes (x right, y down) and in units of tan θ per unit of view
  /// depth: where the cone's rays through the cell centres of a G×G grid over the unit disk
  /// (clipped to it) cross the slice one unit nearer the eye, relative to the pixel's ray. The
  /// unit disk's points themselves for the headlight; offset and stretched toward a light.
  /// Scaled by the disk's radius per slice, Δ·tan θ in pixels.
  std::vector<glm::vec2> taps;
};

/// The cone of `settings` (disabled when shading.occlusion is none).
OcclusionCone occlusion_cone(const ShadingSettings& settings);

/// The angle between shading.occlusion_light and the view axis toward the viewer, degrees:
/// the cone reaches the image plane (and the gather is undefined) unless it plus θ is < 90°.
double occlusion_light_tilt(const ShadingSettings& settings);

/// The unit vectors perpendicular to the unit `axis` that the minimal rotation from +z to
/// `axis` takes +x and +y to: the disk's axes (x and y themselves for the headlight).
void cone_basis(glm::dvec3 axis, glm::dvec3& e1, glm::dvec3& e2);

/// c̄ for a cone of radius t per unit distance, its rays spread uniformly over the disk they
/// cross at unit distance: the mean of √(1 + ρ²) over the disk of radius t,
/// 2((1 + t²)^{3/2} − 1) / (3t²).
double cone_path_factor(double tan_theta);

/// c̄ for the same cone around the unit `axis` (view space, z toward the viewer): the mean over
/// its rays d of |d| / d_z, the path length through a slab parallel to the slices per unit of
/// its thickness (a midpoint rule in ρ² and φ; cone_path_factor when the axis is +z).
double cone_path_factor(double tan_theta, glm::dvec3 axis);

/// The closed form of the transmittance of a homogeneous slab of optical thickness τ (along
/// its normal) averaged over that cone's rays when its axis is the slab's normal:
/// the mean of exp(−τ√(1 + ρ²)) over the disk, 2/t² · ∫₀ᵗ exp(−τ√(1 + ρ²)) ρ dρ
/// = 2/(t²τ²) · [(1 + τ)e^{−τ} − (1 + τs)e^{−τs}] with s = √(1 + t²).
double slab_cone_transmittance(double tau, double tan_theta);

/// The colour factor of an occlusion O under `strength`: 1 − strength·(1 − O).
inline float occlusion_factor(float o, float strength) { return 1.0f - strength * (1.0f - o); }

} // namespace focal

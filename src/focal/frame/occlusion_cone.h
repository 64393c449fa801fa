#pragma once
// The light cone of directional occlusion shading (Schott et al. 2009; docs/design.md §2.1),
// shared by the slice renderer's gather and the reference's Monte Carlo estimate: a cone of
// half-angle θ around the direction from a sample toward the eye (the headlight), whose
// transmittance to the volume's edge scales the sample's colour.
#include <vector>

#include <glm/vec2.hpp>

#include <focal/scene/shading_settings.h>

namespace focal {

struct OcclusionCone {
  bool enabled = false;     ///< shading.occlusion is not none
  double tan_theta = 0.0;   ///< tan θ: the cone's radius per unit distance along its axis
  double path_factor = 1.0; ///< c̄: the mean path length through a slab, over the cone, per unit thickness
  float strength = 1.0f;    ///< the colour is scaled by 1 − strength·(1 − O)
  /// The gather's taps: the cell centres of a G×G grid over [−1, 1]² inside the unit disk,
  /// scaled by the disk's radius per slice.
  std::vector<glm::vec2> taps;
};

/// The cone of `settings` (disabled when shading.occlusion is none).
OcclusionCone occlusion_cone(const ShadingSettings& settings);

/// c̄ for a cone of radius t per unit distance, its rays spread uniformly over the disk they
/// cross at unit distance: the mean of √(1 + ρ²) over the disk of radius t,
/// 2((1 + t²)^{3/2} − 1) / (3t²).
double cone_path_factor(double tan_theta);

/// The closed form of the transmittance of a homogeneous slab of optical thickness τ (along
/// its normal) averaged over that cone's rays when its axis is the slab's normal:
/// the mean of exp(−τ√(1 + ρ²)) over the disk, 2/t² · ∫₀ᵗ exp(−τ√(1 + ρ²)) ρ dρ
/// = 2/(t²τ²) · [(1 + τ)e^{−τ} − (1 + τs)e^{−τs}] with s = √(1 + t²).
double slab_cone_transmittance(double tau, double tan_theta);

/// The colour factor of an occlusion O under `strength`: 1 − strength·(1 − O).
inline float occlusion_factor(float o, float strength) { return 1.0f - strength * (1.0f - o); }

} // namespace focal

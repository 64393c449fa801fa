#pragma once
// The ground truth of directional occlusion shading (docs/design.md §2.1, §6): for a sample,
// rays through the cone of half-angle θ around the direction toward the eye (the pinhole:
// occlusion belongs to the sample and the headlight, not to the lens) or toward the light
// that OcclusionCone::shear offsets from it, each marched to the
// volume's edge, their transmittances averaged. This is the continuous model the slice
// renderer's gather approximates (one attenuation per slice, a disk mean per slice).
#include <cstdint>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include <focal/frame/frame_setup.h>
#include <focal/frame/occlusion_cone.h>
#include <focal/frame/sample_shader.h>
#include <focal/kernels/shade_span.h>

namespace focal::reference {

class ConeOcclusion {
public:
  /// At most this many rays per sample (a batch of the SIMD kernel's points).
  static constexpr int k_max_rays = 64;

  /// `rays` per sample, stratified over the disk the cone crosses at unit distance (uniform
  /// there: the distribution the slice gather's disk mean stands for).
  ConeOcclusion(const FrameSetup& frame, const Volume& volume, const SampleShader& shader, int rays);

  /// O at the sample at index coordinates `index`, `to_sample` = the sample's world position
  /// minus the eye; `key` seeds its rays (a different key per sample).
  [[nodiscard]] float operator()(glm::vec3 index, glm::vec3 to_sample, std::uint64_t key) const;

  [[nodiscard]] const OcclusionCone& cone() const { return m_cone; }

private:
  /// The cone's axis at a sample (world) under a light off the view axis.
  [[nodiscard]] glm::dvec3 light_axis(glm::vec3 to_sample) const;

  const VolumeGeometry& m_geometry;
  SpanShader m_unlit;
  OcclusionCone m_cone;
  int m_rays;
  std::uint64_t m_seed;
  double m_step;         ///< world distance between the samples along a ray (Δ)
  glm::dvec3 m_lo, m_hi; ///< index box the rays are marched through (occupied cells)
  glm::dmat3 m_to_index; ///< world vector → index vector
  glm::dmat3 m_world_to_view;
  bool m_visible = true;
};

} // namespace focal::reference

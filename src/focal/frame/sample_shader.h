#pragma once
// Classification and shading of one sample (docs/design.md §2): value → TF → opacity
// correction → Blinn-Phong or emission-absorption → premultiplied RGBA. The one scalar
// definition every backend shares: the CPU traversals (and, sample for sample, their SIMD
// kernel), the thin-lens reference and the focus picker call it; the GL shader reads the
// same FrameSetup::shading constants (backends/gl/frame_uniforms.cpp).
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

#include <focal/frame/frame_setup.h>
#include <focal/frame/shading.h>
#include <focal/volume/gradient_field.h>
#include <focal/volume/occupancy_grid.h>
#include <focal/volume/volume_sampler.h>

namespace focal {

class SampleShader {
public:
  /// `precomputed` gradients and the `occupancy` grid are optional (nullptr: on the fly,
  /// no empty-space skipping).
  SampleShader(const FrameSetup& frame, const Volume& volume, const GradientField* precomputed,
               const OccupancyGrid* occupancy = nullptr)
      : m_sampler(volume), m_lut(frame.lut), m_shading(frame.shading), m_precomputed(precomputed),
        m_occupancy(occupancy), m_min_gradient(static_cast<float>(frame.shading.min_gradient)),
        m_inv_reference_length(static_cast<float>(1.0 / frame.shading.reference_length)) {}

  const VolumeSampler& sampler() const { return m_sampler; }
  const TfLut& lut() const { return m_lut; }
  /// The frame's constants, as the SIMD kernel and the GL uniforms take them.
  const SampleShading& shading() const { return m_shading; }
  const GradientField* precomputed() const { return m_precomputed; }
  const OccupancyGrid* occupancy() const { return m_occupancy; }
  float min_gradient() const { return m_min_gradient; }
  float inv_reference_length() const { return m_inv_reference_length; }

  /// The premultiplied sample at index coordinates u for a segment of `segment_length`
  /// world units, lit from unit world direction `to_light` (towards the eye / lens).
  /// Zero outside the box and for NaN/Inf data.
  glm::vec4 shade(glm::vec3 u, glm::vec3 to_light, float segment_length) const {
    return shade_lazy(
        u, [&] { return to_light; }, segment_length);
  }

  /// The same, with the light direction computed by `to_light()` only for a visible Phong
  /// sample (most samples are transparent: the normalisation is wasted on them).
  template <class LightFn> glm::vec4 shade_lazy(glm::vec3 u, LightFn&& to_light, float segment_length) const {
    if (!m_sampler.inside(u)) return glm::vec4(0.0f);
    if (m_occupancy && !m_occupancy->occupied(u)) return glm::vec4(0.0f);
    const float v = m_sampler.value(u);
    if (!std::isfinite(v)) return glm::vec4(0.0f);
    glm::vec4 tf(0.0f);
    if (!m_shading.tf_2d) {
      tf = m_lut.lookup(v);
      if (tf.a <= 0.0f) return glm::vec4(0.0f);
    }
    glm::vec3 grad(0.0f);
    float grad_len = 0.0f;
    if (m_shading.needs_gradient) {
      const glm::vec3 gi = m_precomputed ? m_precomputed->gradient(u) : m_sampler.gradient(u);
      grad = glm::vec3(m_shading.gradient_to_world * glm::dvec3(gi));
      grad_len = glm::length(grad);
      if (!std::isfinite(grad_len)) grad_len = 0.0f, grad = glm::vec3(0.0f);
    }
    if (m_shading.tf_2d) {
      tf = m_lut.lookup(v, grad_len);
      if (tf.a <= 0.0f) return glm::vec4(0.0f);
    }
    // opacity correction: α = 1 − (1 − α_tf)^(ℓ/ℓ_ref)
    const float alpha = tf.a >= 1.0f ? 1.0f : 1.0f - std::pow(1.0f - tf.a, segment_length * m_inv_reference_length);
    glm::vec3 colour(tf);
    if (m_shading.phong) {
      const bool has_normal = grad_len > m_min_gradient;
      const float n_dot_l = has_normal ? glm::dot(grad, to_light()) / grad_len : 0.0f;
      const auto [diffuse, specular] = phong_terms(m_shading.settings, n_dot_l, has_normal);
      colour = colour * diffuse + glm::vec3(specular);
    }
    return glm::vec4(colour * alpha, alpha);
  }

private:
  VolumeSampler m_sampler;
  const TfLut& m_lut;
  SampleShading m_shading;
  const GradientField* m_precomputed;
  const OccupancyGrid* m_occupancy;
  float m_min_gradient;
  float m_inv_reference_length;
};

} // namespace focal

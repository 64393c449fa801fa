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
        m_occupancy(occupancy), m_preint(frame.shading.preintegrated ? &frame.preint : nullptr),
        m_eye_index(glm::vec3(volume.geometry.world_to_index(frame.view.eye))),
        m_first_centre(static_cast<float>(frame.lut.first_centre())),
        m_min_gradient(static_cast<float>(frame.shading.min_gradient)),
        m_inv_reference_length(static_cast<float>(1.0 / frame.shading.reference_length)) {}

  const VolumeSampler& sampler() const { return m_sampler; }
  const TfLut& lut() const { return m_lut; }
  /// The frame's constants, as the SIMD kernel and the GL uniforms take them.
  const SampleShading& shading() const { return m_shading; }
  const GradientField* precomputed() const { return m_precomputed; }
  const OccupancyGrid* occupancy() const { return m_occupancy; }
  /// The integral functions of pre-integrated classification, or nullptr (post-classified).
  const PreintegratedTf* preint() const { return m_preint; }
  /// The eye in index coordinates: a slice's sample and the previous slice's on the same ray
  /// are u and eye + s·(u − eye), s = 1 − Δ/z.
  glm::vec3 eye_index() const { return m_eye_index; }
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
    return classify_and_light(u, to_light, segment_length, [&](float v, float grad_len) {
      return m_shading.tf_2d ? m_lut.lookup(v, grad_len) : m_lut.lookup(v);
    });
  }

  /// The segment from index coordinates `u_front` (the previous slice, nearer the eye) to `u`
  /// (this slice's sample), pre-integrated where preint() is set (PreintegratedTf::integrate)
  /// over the values at its two ends and halfway (where u_front is outside the box or a value
  /// not finite: linear from the back value), lit with the gradient where its emission is
  /// centred (a 2D TF: halfway, where its gradient magnitude is taken); otherwise
  /// shade_lazy(u, …). Zero where u is outside the box.
  template <class LightFn>
  glm::vec4 shade_segment(glm::vec3 u_front, glm::vec3 u, LightFn&& to_light, float segment_length) const {
    if (m_preint == nullptr) return shade_lazy(u, to_light, segment_length);
    if (!m_sampler.inside(u)) return glm::vec4(0.0f);
    const bool front_inside = m_sampler.inside(u_front);
    if (m_occupancy && !m_occupancy->occupied(u) && !(front_inside && m_occupancy->occupied(u_front)))
      return glm::vec4(0.0f);
    const float v = m_sampler.value(u);
    if (!std::isfinite(v)) return glm::vec4(0.0f);
    const float c_back = coord(v);
    float c_front = c_back, c_mid = c_back;
    const glm::vec3 mid = front_inside ? 0.5f * (u_front + u) : u;
    if (front_inside) {
      const float vf = m_sampler.value(u_front), vm = m_sampler.value(mid);
      if (std::isfinite(vf)) c_front = coord(vf);
      c_mid = std::isfinite(vm) ? coord(vm) : 0.5f * (c_front + c_back);
    }
    glm::vec3 grad(0.0f);
    float grad_len = 0.0f;
    if (m_shading.tf_2d) grad = world_gradient(mid, grad_len);
    const PreintegratedTf::Segment s = m_preint->integrate(c_front, c_mid, c_back, grad_len * m_lut.gradient_scale,
                                                           segment_length * m_inv_reference_length);
    if (!(s.alpha > 0.0f)) return glm::vec4(0.0f);
    glm::vec3 colour = s.colour;
    if (m_shading.phong) {
      if (!m_shading.tf_2d) grad = world_gradient(front_inside ? u_front + s.centroid * (u - u_front) : u, grad_len);
      const bool has_normal = grad_len > m_min_gradient;
      const float n_dot_l = has_normal ? glm::dot(grad, to_light()) / grad_len : 0.0f;
      const auto [diffuse, specular] = phong_terms(m_shading.settings, n_dot_l, has_normal);
      colour = colour * diffuse + glm::vec3(specular);
    }
    return glm::vec4(colour * s.alpha, s.alpha);
  }

private:
  // The world gradient at index coordinates `at` and its length (zero where not finite).
  glm::vec3 world_gradient(glm::vec3 at, float& grad_len) const {
    const glm::vec3 gi = m_precomputed ? m_precomputed->gradient(at) : m_sampler.gradient(at);
    glm::vec3 grad = glm::vec3(m_shading.gradient_to_world * glm::dvec3(gi));
    grad_len = glm::length(grad);
    if (!std::isfinite(grad_len)) grad_len = 0.0f, grad = glm::vec3(0.0f);
    return grad;
  }

  // the TF bin coordinate, as the SIMD kernel computes it (from the first bin's centre)
  float coord(float v) const { return (v - m_first_centre) * m_lut.value_scale + 0.5f; }

  // Steps 1–5 of docs/design.md §2 at u, the TF entry from tf(value, |∇v|).
  template <class LightFn, class TfFn>
  glm::vec4 classify_and_light(glm::vec3 u, LightFn&& to_light, float segment_length, TfFn&& tf_of) const {
    const float v = m_sampler.value(u);
    if (!std::isfinite(v)) return glm::vec4(0.0f);
    glm::vec4 tf(0.0f);
    if (!m_shading.tf_2d) {
      tf = tf_of(v, 0.0f);
      if (tf.a <= 0.0f) return glm::vec4(0.0f);
    }
    glm::vec3 grad(0.0f);
    float grad_len = 0.0f;
    if (m_shading.needs_gradient) grad = world_gradient(u, grad_len);
    if (m_shading.tf_2d) {
      tf = tf_of(v, grad_len);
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

  VolumeSampler m_sampler;
  const TfLut& m_lut;
  SampleShading m_shading;
  const GradientField* m_precomputed;
  const OccupancyGrid* m_occupancy;
  const PreintegratedTf* m_preint;
  glm::vec3 m_eye_index;
  float m_first_centre;
  float m_min_gradient;
  float m_inv_reference_length;
};

} // namespace focal

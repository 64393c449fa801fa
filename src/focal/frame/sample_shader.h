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
  /// (this slice's sample), pre-integrated where preint() is set; otherwise shade_lazy(u, …).
  /// Zero where u is outside the box. The segment is clipped to the box (its front where
  /// u_front is outside), and where the next slice's sample on the ray, 2u − u_front, is
  /// outside, the part of the next segment inside the box is composited behind it (a tail
  /// piece), so the box's faces cut the integral where they lie, not at a slice. Its pieces
  /// (preint_pieces) run linearly through the values at the front, halfway and the back; a 1D
  /// TF's segment is lit with the gradient where its emission is centred, a 2D TF's pieces each
  /// take the TF row and light of the gradient there, piecewise linear through the gradients at
  /// the front, halfway and the back (the tail: the back's).
  template <class LightFn>
  glm::vec4 shade_segment(glm::vec3 u_front, glm::vec3 u, LightFn&& to_light, float segment_length) const {
    if (m_preint == nullptr) return shade_lazy(u, to_light, segment_length);
    if (!m_sampler.inside(u)) return glm::vec4(0.0f);
    const glm::vec3 step = u - u_front;
    const float at0 = 1.0f - m_sampler.inside_fraction(u, u_front); // where the front enters the box
    const float tail = m_sampler.inside_fraction(u, u + step) < 1.0f ? m_sampler.inside_fraction(u, u + step) : 0.0f;
    const glm::vec3 hi = m_sampler.upper();
    const glm::vec3 front = glm::clamp(u_front + at0 * step, glm::vec3(0.0f), hi);
    const glm::vec3 end = glm::clamp(u + tail * step, glm::vec3(0.0f), hi);
    if (m_occupancy && !m_occupancy->occupied(u) && !m_occupancy->occupied(front) &&
        !(tail > 0.0f && m_occupancy->occupied(end)))
      return glm::vec4(0.0f);
    const float v = m_sampler.value(u);
    if (!std::isfinite(v)) return glm::vec4(0.0f);
    const glm::vec3 mid = 0.5f * (front + u);
    const float c_back = coord(v), vf = m_sampler.value(front), vm = m_sampler.value(mid);
    const float c_front = std::isfinite(vf) ? coord(vf) : c_back;
    const float c_mid = std::isfinite(vm) ? coord(vm) : 0.5f * (c_front + c_back);
    const float ratio = segment_length * m_inv_reference_length;
    PreintegratedTf::Piece pieces[k_preint_pieces + 1];
    preint_pieces(c_front, c_mid, c_back, ratio * (1.0f - at0), at0, pieces);
    int count = k_preint_pieces;
    if (tail > 0.0f) {
      const float ve = m_sampler.value(end);
      PreintegratedTf::Piece& p = pieces[count++];
      p.coord0 = c_back, p.coord1 = std::isfinite(ve) ? coord(ve) : c_back;
      p.ratio = ratio * tail, p.at = 1.0f + 0.5f * tail;
    }
    if (m_shading.tf_2d) light_pieces(front, mid, u, to_light, pieces, count);
    const PreintegratedTf::Segment s = m_preint->composite(pieces, count);
    if (!(s.alpha > 0.0f)) return glm::vec4(0.0f);
    glm::vec3 colour = s.colour;
    if (m_shading.phong && !m_shading.tf_2d) {
      float grad_len = 0.0f;
      const glm::vec3 grad = world_gradient(glm::clamp(u_front + s.centroid * step, glm::vec3(0.0f), hi), grad_len);
      const bool has_normal = grad_len > m_min_gradient;
      const float n_dot_l = has_normal ? glm::dot(grad, to_light()) / grad_len : 0.0f;
      const auto [diffuse, specular] = phong_terms(m_shading.settings, n_dot_l, has_normal);
      colour = colour * diffuse + glm::vec3(specular);
    }
    return glm::vec4(colour * s.alpha, s.alpha);
  }

private:
  // A 2D TF's pieces: the gradient coordinate and (Phong) light of each from the gradient at
  // its centre, piecewise linear through the gradients at the front, halfway and the back
  // (their magnitudes for the TF row; the tail piece takes the back's).
  template <class LightFn>
  void light_pieces(glm::vec3 front, glm::vec3 mid, glm::vec3 back, LightFn&& to_light, PreintegratedTf::Piece* pieces,
                    int count) const {
    glm::vec3 g[3];
    float len[3];
    g[0] = world_gradient(front, len[0]), g[1] = world_gradient(mid, len[1]), g[2] = world_gradient(back, len[2]);
    glm::vec3 l(0.0f);
    if (m_shading.phong) l = to_light();
    for (int k = 0; k < count; ++k) {
      // the piece's centre in halves of the segment: 2·(k + ½)/pieces, the tail at the back
      const float h = k < k_preint_pieces ? 2.0f * (static_cast<float>(k) + 0.5f) / k_preint_pieces : 2.0f;
      const int i = h < 1.0f ? 0 : 1;
      const float t = h - static_cast<float>(i);
      const glm::vec3 grad = g[i] + t * (g[i + 1] - g[i]);
      pieces[k].gradient_coord = (len[i] + t * (len[i + 1] - len[i])) * m_lut.gradient_scale;
      if (!m_shading.phong) continue;
      const float grad_len = glm::length(grad);
      const bool has_normal = grad_len > m_min_gradient;
      const float n_dot_l = has_normal ? glm::dot(grad, l) / grad_len : 0.0f;
      const auto [diffuse, specular] = phong_terms(m_shading.settings, n_dot_l, has_normal);
      pieces[k].diffuse = diffuse, pieces[k].specular = specular;
    }
  }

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

#pragma once
// Classification and shading of one sample (DESIGN §2): value → TF → opacity correction →
// Blinn-Phong or emission-absorption → premultiplied RGBA.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/vec4.hpp>

#include <focal/backends/cpu/occupancy_grid.h>
#include <focal/backends/cpu/volume_sampler.h>
#include <focal/render/frame_setup.h>
#include <focal/render/shading.h>

namespace focal::cpu {

class SampleShader {
public:
  /// `precomputed` gradients and the `occupancy` grid are optional (nullptr: on the fly,
  /// no empty-space skipping).
  SampleShader(const FrameSetup& frame, const ShadingSettings& shading, const Volume& volume,
               const GradientField* precomputed, const OccupancyGrid* occupancy = nullptr)
      : m_sampler(volume), m_lut(frame.lut), m_shading(shading), m_precomputed(precomputed), m_occupancy(occupancy),
        m_gradient_to_world(frame.gradient_to_world), m_min_gradient(static_cast<float>(frame.min_gradient)),
        m_inv_reference_length(static_cast<float>(1.0 / frame.reference_length)),
        m_phong(shading.model == ShadingModel::phong), m_tf_2d(frame.lut.is_2d()) {}

  const VolumeSampler& sampler() const { return m_sampler; }
  const TfLut& lut() const { return m_lut; }
  const ShadingSettings& shading() const { return m_shading; }
  const GradientField* precomputed() const { return m_precomputed; }
  const OccupancyGrid* occupancy() const { return m_occupancy; }
  const glm::dmat3& gradient_to_world() const { return m_gradient_to_world; }
  float min_gradient() const { return m_min_gradient; }
  float inv_reference_length() const { return m_inv_reference_length; }
  bool phong() const { return m_phong; }
  bool tf_2d() const { return m_tf_2d; }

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
    if (!m_tf_2d) {
      tf = m_lut.lookup(v);
      if (tf.a <= 0.0f) return glm::vec4(0.0f);
    }
    glm::vec3 grad(0.0f);
    float grad_len = 0.0f;
    if (m_phong || m_tf_2d) {
      const glm::vec3 gi = m_precomputed ? m_precomputed->gradient(u) : m_sampler.gradient(u);
      grad = glm::vec3(m_gradient_to_world * glm::dvec3(gi));
      grad_len = glm::length(grad);
      if (!std::isfinite(grad_len)) grad_len = 0.0f, grad = glm::vec3(0.0f);
    }
    if (m_tf_2d) {
      tf = m_lut.lookup(v, grad_len);
      if (tf.a <= 0.0f) return glm::vec4(0.0f);
    }
    // opacity correction: α = 1 − (1 − α_tf)^(ℓ/ℓ_ref)
    const float alpha = tf.a >= 1.0f ? 1.0f : 1.0f - std::pow(1.0f - tf.a, segment_length * m_inv_reference_length);
    glm::vec3 colour(tf);
    if (m_phong) {
      const bool has_normal = grad_len > m_min_gradient;
      const float n_dot_l = has_normal ? glm::dot(grad, to_light()) / grad_len : 0.0f;
      const auto [diffuse, specular] = phong_terms(m_shading, n_dot_l, has_normal);
      colour = colour * diffuse + glm::vec3(specular);
    }
    return glm::vec4(colour * alpha, alpha);
  }

private:
  VolumeSampler m_sampler;
  const TfLut& m_lut;
  ShadingSettings m_shading;
  const GradientField* m_precomputed;
  const OccupancyGrid* m_occupancy;
  glm::dmat3 m_gradient_to_world;
  float m_min_gradient;
  float m_inv_reference_length;
  bool m_phong, m_tf_2d;
};

/// Index coordinates and light direction along one image row of one slice: both are
/// affine/constant in x, so a row is walked with additions only (float: 512 steps of a
/// 256-voxel axis lose ~1e-5 voxel).
struct RowWalk {
  glm::vec3 u0{0.0f}, du{0.0f};     ///< index coordinates at x = 0 and per pixel
  glm::vec3 dir0{0.0f}, ddir{0.0f}; ///< world ray direction (unnormalised) at x = 0 and per pixel

  glm::vec3 index(int x) const { return u0 + static_cast<float>(x) * du; }
  /// Unit direction from the sample towards the eye.
  glm::vec3 to_eye(int x) const { return -glm::normalize(dir0 + static_cast<float>(x) * ddir); }
};

/// The same over a whole slice (a plane at one view depth): index coordinates and ray
/// direction are affine in the pixel (x, y), so each row's walk is a few additions (in double)
/// instead of the camera and volume transforms.
struct SliceWalk {
  glm::dvec3 u00{0.0}, du{0.0}, dv{0.0};           ///< index coordinates at pixel (0, 0), per x, per y
  glm::dvec3 dir00{0.0}, ddir_x{0.0}, ddir_y{0.0}; ///< world ray direction at (0, 0), per x, per y

  SliceWalk() = default;
  SliceWalk(const View& view, const VolumeGeometry& geometry, double depth) {
    const auto at = [&](double x, double y) { return view.to_world(depth * view.pixel_dir(x, y)); };
    const glm::dvec3 w00 = at(0.0, 0.0), w10 = at(1.0, 0.0), w01 = at(0.0, 1.0);
    u00 = geometry.world_to_index(w00);
    du = geometry.world_to_index(w10) - u00, dv = geometry.world_to_index(w01) - u00;
    dir00 = w00 - view.eye, ddir_x = w10 - w00, ddir_y = w01 - w00;
  }
  RowWalk row(int y) const {
    const double yd = y;
    return {glm::vec3(u00 + yd * dv), glm::vec3(du), glm::vec3(dir00 + yd * ddir_y), glm::vec3(ddir_x)};
  }
};

} // namespace focal::cpu

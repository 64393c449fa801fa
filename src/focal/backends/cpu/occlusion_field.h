#pragma once
// Directional occlusion for the CPU slice traversals (docs/design.md §2.1): O of every slice,
// computed before any shading by one opacity-only sweep front to back (TF lookup and the
// disk gather, no gradient, no lighting) and stored at reduced resolution, so that each
// traversal (no DOF, the DOF front set eye → focal, the back set far → focal, tilted) reads
// the O of a slice in any order. O belongs to the volume sample and the light cone toward the
// pinhole eye, not to the lens: the sweep is the same with and without DOF.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/vec4.hpp>

#include <focal/frame/frame_setup.h>
#include <focal/frame/occlusion_cone.h>
#include <focal/frame/occlusion_planes.h>
#include <focal/frame/sample_shader.h>

namespace focal::cpu {

class OcclusionField {
public:
  /// The stored planes take at most this many bytes: the resolution drops (factor f) until
  /// they fit, so the memory is bounded whatever the slice count and image size.
  static constexpr std::size_t k_max_bytes = k_occlusion_max_bytes;
  /// The finest plane: one texel per pixel (O holds the self-shadowing of surfaces, which is
  /// as sharp as they are: one texel per 2 × 2 pixels costs the demo 5–21 dB against the
  /// reference at θ = 5–45°).
  static constexpr int k_min_factor = 1;

  /// The sweep for `frame` (frame.shading.settings.occlusion must not be none). Storage is
  /// kept between calls on the same object.
  void compute(const FrameSetup& frame, const SampleShader& shader, const VolumeGeometry& geometry);

  /// Scales the colour of samples out[0, x1 − x0) (pixels [x0, x1) of row y of slice k,
  /// premultiplied) by the slice's occlusion there, 1 − strength·(1 − O); α stays.
  void attenuate(int k, int y, int x0, int x1, glm::vec4* out) const;

  /// O of slice k at pixel (x, y) (bilinear between texels).
  [[nodiscard]] float at(int k, double x, double y) const;

  [[nodiscard]] int factor() const { return m_factor; }
  /// The stored planes' bytes (and the rays gather's buffers): 8 bits a texel, which moves a pixel by at most half an
  /// 8-bit step (each sample's colour by 0.5/255 of itself, and the samples' weights sum to ≤ 1).
  [[nodiscard]] std::size_t bytes() const { return m_planes.size() + m_rays.size() * sizeof(float); }

private:
  /// The rays gather: each tap's buffer takes `factor` ((1 − α)^c̄ of this slice) and moves
  /// along its ray to the next slice; `o` becomes their mean, and `store(y0, y1)` is called on
  /// each band of its rows once they are done.
  void advance_rays(float radius, const std::vector<float>& factor, std::vector<float>& o,
                    const std::function<void(std::int64_t, std::int64_t)>& store);

  const std::uint8_t* plane(int k) const {
    return m_planes.data() + static_cast<std::size_t>(k - m_first - 1) * m_texels;
  }

  OcclusionCone m_cone;
  int m_factor = k_min_factor, m_width = 0, m_height = 0;
  std::size_t m_texels = 0;
  int m_first = 0;       ///< slices k ≤ m_first see O = 1 (nothing in front of them is visible)
  int m_stored = 0;      ///< planes of slices m_first + 1 … m_first + m_stored are stored
  float m_origin = 0.0f; ///< (f − 1)/2: the pixel coordinate of texel 0's centre
  std::vector<std::uint8_t> m_planes;
  std::vector<float> m_rays; ///< the rays gather's buffers: two halves of one plane per tap
  int m_ray_half = 0;        ///< the half that holds this slice's
};

} // namespace focal::cpu

#pragma once
// The reference's rays (docs/design.md §6): each pixel's lens rays marched front to back
// through the slice depths, a segment of up to 64 pixels at a time (those of a round still
// sampling, in row-major order), their samples shaded by the SIMD kernel (kernels/shade_span.h)
// at positions given one by one (each pixel's ray has its own lens point, so a segment's
// samples share no affine walk).
#include <cstdint>

#include <glm/vec4.hpp>

#include <focal/backends/reference/cone_occlusion.h>
#include <focal/backends/reference/lens_sampling.h>
#include <focal/frame/frame_setup.h>
#include <focal/kernels/shade_span.h>

namespace focal::reference {

/// How a pixel's lens samples are drawn: `fixed`, stratified over a grid of the requested
/// count (LensGrid); `progressive`, any prefix stratified (ProgressiveLens), for adaptive
/// sampling that stops a pixel after a power of two.
enum class LensSequence { fixed, progressive };

/// What one pixel's rays gave so far.
struct PixelSamples {
  glm::vec4 sum{0.0f};   ///< premultiplied colours of its rays, summed
  glm::vec4 half{0.0f};  ///< the sum over its first `half_count` rays (adaptive sampling's noise estimate)
  int count = 0;         ///< rays traced
  int half_count = 0;    ///< rays in `half`
  float near = INFINITY; ///< nearest and farthest view depth at which a ray had a visible sample
  float far = 0.0f;
};

class LensTracer {
public:
  /// Pixels are at most k_segment per call.
  static constexpr int k_segment = 64;

  /// `samples`: the lens samples per pixel of a `fixed` sequence (LensGrid of that count).
  /// `occlusion`: each visible sample's colour scaled by its Monte Carlo occlusion, or nullptr.
  LensTracer(const FrameSetup& frame, const Volume& volume, const SampleShader& shader, LensSequence sequence,
             int samples, const ConeOcclusion* occlusion = nullptr);

  /// Lens samples [s0, s1) of the n ≤ k_segment pixels `index` (row-major pixel indices),
  /// added to pixels[index[i]]; the sum over the first `half_at` samples goes to half too.
  void trace(const std::uint32_t* index, int n, int s0, int s1, int half_at, PixelSamples* pixels) const;

  /// Lens samples a `fixed` sequence draws per pixel (at least the requested count).
  int fixed_count() const { return m_grid.count(); }
  /// View depth of the plane of focus along pixel (x, y)'s ray.
  double focus_depth(int x, int y) const;
  /// CoC radius in pixels of a point at view depth z seen by pixel (x, y).
  double coc_pixels(int x, int y, double z) const;

private:
  struct Segment;
  void trace_sample(const std::uint32_t* index, int n, int s, Segment& seg, PixelSamples* pixels) const;

  const FrameSetup& m_frame;
  const ConeOcclusion* m_occlusion;
  const View& m_view;
  const VolumeGeometry& m_geometry;
  SpanShader m_span;
  LensSequence m_sequence;
  LensGrid m_grid{1};
  std::uint64_t m_seed;
  bool m_gaussian;
  bool m_span_preintegrated; ///< segments pre-integrated between slices (SamplePoints::front)
  double m_aperture;         ///< lens radius a = R·z_f, view units; 0: a pinhole
  glm::dvec3 m_lo, m_hi;     ///< the box of occupied cells, index space (occupied_box)
  bool m_visible = true;     ///< any cell occupied
  glm::dvec2 m_centre;
  double m_inv_scale;
};

} // namespace focal::reference

#pragma once
// Shading of a run of pixels along one row of one slice: the hot loop of every CPU
// traversal. With SIMD enabled (kernels/simd.h) the pixels go through a Highway kernel, a
// batch of 4–16 at a time on the widest instruction set the CPU has; otherwise, and for
// volumes too large for 32-bit gather indices, through SampleShader one pixel at a time.
// Both give the same samples up to float rounding (tests/kernels/shade_span_test.cpp).
#include <cstddef>

#include <glm/vec4.hpp>

#include <focal/frame/sample_shader.h>
#include <focal/frame/slice_walk.h>

namespace focal {

/// Which pixels of a span need no sample: pixel x0 + i is skipped (sample zero) where
/// values[stride·i] ≥ threshold — e.g. the accumulated α of an RGBA row (stride 4) for early
/// termination. No values: nothing is skipped.
struct SkipTest {
  const float* values = nullptr;
  int stride = 4;
  float threshold = 0.0f;
};

/// Pixels [lo, hi) of a span: every non-zero sample lies inside (the range may be wider).
struct VisibleRange {
  int lo = 0, hi = 0;
  [[nodiscard]] bool empty() const { return hi <= lo; }
};

/// Samples at positions given one by one instead of along a row (the reference's lens rays,
/// which share no affine walk), as arrays per coordinate: each readable up to the sample count
/// rounded up to a multiple of k_lanes_max (the kernel loads whole vectors).
struct SamplePoints {
  static constexpr int k_lanes_max = 16;
  const float* index[3] = {};     ///< index coordinates of each sample
  const float* to_sample[3] = {}; ///< world vector from the eye to the sample (its light comes the other way)
  /// Pre-integrated classification: index coordinates of each sample's segment's front end (the
  /// same ray on the previous slice); nullptr: post-classified whatever the shader says.
  const float* front[3] = {};
};

namespace detail {

/// Everything the SIMD kernel reads, as plain values (built from a SampleShader and a RowWalk).
struct ShadeSpanArgs {
  const std::byte* voxels;                      ///< as stored, x fastest, VoxelBuffer::k_padding bytes past the end
  VoxelType voxel_type;                         ///< uint8, int8, uint16, int16 or float32
  float voxel_scale, voxel_offset;              ///< data units = stored·scale + offset
  int nx, ny, nz, sy, sz;                       ///< dims and strides (voxel count < 2³¹)
  float hi[3];                                  ///< last voxel centre per axis
  float inv_2h[3];                              ///< 1 / (2·spacing)
  const std::int32_t* occupancy;                ///< flags per macro cell, or nullptr
  int cells[3];                                 ///< macro cells per axis
  const float* lut;                             ///< RGBA per bin, value fastest
  int value_bins, gradient_bins;                ///< gradient_bins > 1: 2D TF
  float value_min, value_scale, gradient_scale; ///< value_min: TfLut::first_centre (bin coordinate 0.5)
  float visible_lo, visible_hi;                 ///< TfLut::visible_coords
  const std::int32_t* gradients;                ///< precomputed, packed (GradientField), or nullptr (on the fly)
  float gradient_step[3];                       ///< GradientField::step()
  float to_world[9];                            ///< index gradient → world, row major
  float min_gradient, inv_reference_length;
  bool phong;
  float ambient, diffuse, specular, shininess;
  bool row_runs;                  ///< 8- or 16-bit voxels and a walk along x: batches may lie in one voxel row (RowRun)
  int x0;                         ///< first pixel of the span
  float u0[3], du[3];             ///< index coordinates at pixel x = 0 and per pixel
  float dir0[3], ddir[3];         ///< world ray direction at pixel x = 0 and per pixel
  const float* points[3] = {};    ///< SamplePoints::index, or nullptr (the walk above)
  const float* to_sample[3] = {}; ///< SamplePoints::to_sample
  // pre-integrated classification (PreintegratedTf), when preint_node is set
  const float* preint_prefix = nullptr;              ///< PreintegratedTf::prefix, 4 floats per node
  const float* preint_node = nullptr;                ///< PreintegratedTf::node
  const std::uint32_t* preint_visible = nullptr;     ///< PreintegratedTf::visible
  const std::uint32_t* preint_visible_any = nullptr; ///< PreintegratedTf::visible_any
  const std::int32_t* preint_row = nullptr;          ///< PreintegratedTf::row_start
  float uf0[3] = {}, duf[3] = {}; ///< the segments' front ends: index coordinates at x = 0, per pixel
  const float* front[3] = {};     ///< SamplePoints::front, or nullptr (the walk uf0, duf)
};

} // namespace detail

/// shade_span for one shader, whose constants (volume, TF, lighting) go into the kernel's
/// arguments once: a frame shades ~10⁵ spans.
class SpanShader {
public:
  explicit SpanShader(const SampleShader& shader);

  /// Shades pixels [x0, x1) of the slice row `walk`: out[i] is the premultiplied sample of
  /// pixel x0 + i, zero when transparent or skipped. seg[i] is that pixel's segment length.
  /// Returns the pixels (x0 ≤ lo ≤ hi ≤ x1) outside which every sample is zero.
  VisibleRange operator()(const RowWalk& walk, int x0, int x1, const float* seg, SkipTest skip, glm::vec4* out) const;

  /// The same for `count` samples at `points`: out[i] is sample i, the skip test and the
  /// returned range count from sample 0.
  VisibleRange operator()(const SamplePoints& points, int count, const float* seg, SkipTest skip, glm::vec4* out) const;

  /// The same shader without lighting, for passes that need the samples' opacity alone (which
  /// lighting does not change): a 1D TF then needs no gradient. The SIMD path only; the scalar
  /// fallback still lights.
  [[nodiscard]] SpanShader opacity_only() const {
    SpanShader unlit = *this;
    unlit.m_args.phong = false;
    return unlit;
  }

private:
  const SampleShader& m_shader;
  detail::ShadeSpanArgs m_args{};
  bool m_fits_32_bits = false; ///< gather indices and byte offsets fit 32 bits (else the scalar path)
  float m_run_step = 0.0f;     ///< RowRun needs |du.x| below this (its load holds 14 8-bit or 12 16-bit voxels)
};

/// Do a volume's gather indices (one per voxel) and byte offsets (voxels × their bytes, read
/// as 4-byte words) fit the SIMD kernel's signed 32-bit lanes? Otherwise SpanShader takes the
/// scalar path.
bool simd_offsets_fit(glm::ivec3 dims, VoxelType type);

/// SpanShader(shader)(walk, x0, x1, seg, skip, out), for a single span.
inline VisibleRange shade_span(const SampleShader& shader, const RowWalk& walk, int x0, int x1, const float* seg,
                               SkipTest skip, glm::vec4* out) {
  return SpanShader(shader)(walk, x0, x1, seg, skip, out);
}

} // namespace focal

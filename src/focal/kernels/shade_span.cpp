// shade_span: SampleShader::shade_lazy for a run of pixels, as one Highway kernel compiled
// for each x86 target (foreach_target re-includes this file once per target) and
// dispatched at run time. Same steps and order as SampleShader (docs/design.md §2); every lane
// whose sample is known to be zero is masked off, and a batch stops as soon as all are. The
// voxel side is voxel_fetch-inl.h, the TF lookups and lighting shade_stage-inl.h; this file
// holds the batches, the queues of lanes left after the cheap tests, and SpanShader.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "focal/kernels/shade_span.cpp" // NOLINT
#include <hwy/foreach_target.h>                           // IWYU pragma: keep

#include <algorithm>
#include <cmath>

#include <hwy/highway.h>

#include <focal/kernels/preint_stage-inl.h>
#include <focal/kernels/shade_span.h>
#include <focal/kernels/shade_stage-inl.h>
#include <focal/kernels/voxel_fetch-inl.h>

HWY_BEFORE_NAMESPACE();
namespace focal::HWY_NAMESPACE {
namespace {

using namespace voxel_fetch; // NOLINT(google-build-using-namespace): the kernel's own fragments
using namespace shade_stage; // NOLINT(google-build-using-namespace)

// Lanes that passed every test but the expensive ones (TF lookup, gradient, colour, opacity
// correction, lighting), compacted so that stage runs on full vectors: visible samples are
// sparse along a slice row (about half the lanes of a batch with one).
struct Queue {
  static constexpr int k_capacity = 2 * HWY_MAX_BYTES / sizeof(float);
  HWY_ALIGN std::int32_t index[k_capacity]; ///< pixel, from the span's first
  HWY_ALIGN float ux[k_capacity], uy[k_capacity], uz[k_capacity];
  HWY_ALIGN float coord[k_capacity];   ///< the value's TF bin coordinate, (v − value_min)·value_scale
  HWY_ALIGN float coord_f[k_capacity]; ///< pre-integrated: the segment's front value's
  HWY_ALIGN float coord_m[k_capacity]; ///< pre-integrated: its middle value's
  HWY_ALIGN float coord_e[k_capacity]; ///< pre-integrated: its tail's end value's (coord: none)
  /// pre-integrated: the front end (the previous slice's sample), where the segment enters
  /// the box and the tail's length, as fractions of the segment (SampleShader::shade_segment)
  HWY_ALIGN float fx[k_capacity], fy[k_capacity], fz[k_capacity], at0[k_capacity], tail[k_capacity];
  int size = 0;
};

// Lanes of a 2D TF with non-zero opacity, waiting for colour and lighting: the 2D lookup
// needs the gradient, and about two in three lanes that reach it are transparent there, so
// they are compacted a second time before the rest (12 of the 2D lookup's 16 gathers).
struct LitQueue {
  static constexpr int k_capacity = Queue::k_capacity;
  HWY_ALIGN std::int32_t index[k_capacity];
  HWY_ALIGN float coord[k_capacity], alpha_tf[k_capacity], grad_len[k_capacity];
  HWY_ALIGN float gx[k_capacity], gy[k_capacity], gz[k_capacity];
  int size = 0;
};

// Colour and lighting of the first `count` lanes of the 2D TF's lit queue.
HWY_INLINE void light_queued(const Shading& sh, const LitQueue& q, int count, int* visible) {
  const D d;
  const QueueLanes l = queue_lanes(sh, q.index, count);
  const auto load = [&](const float* array) { return hn::IfThenElseZero(l.m, hn::Load(d, array)); };
  const V grad_len = load(q.grad_len);
  const Bins2D bins = bins_2d(sh.a, load(q.coord), grad_len);
  light(sh, l.index, l.m, channel_2d(sh.a.lut, bins, 0), channel_2d(sh.a.lut, bins, 1), channel_2d(sh.a.lut, bins, 2),
        load(q.alpha_tf), load(q.gx), load(q.gy), load(q.gz), grad_len, count, q.index, visible);
}

// One array of a queue and the vector whose lanes go onto it.
struct Column {
  V v;
  float* array;
};

// Appends the lanes m of `index` and of each column at position `size` of their queue arrays
// (Compress packs them at the front; the full vector is stored) and returns how many.
template <class... Columns>
HWY_INLINE int push_lanes(M m, int size, VI index, std::int32_t* indices, const Columns&... columns) {
  const D d;
  const DI di;
  hn::StoreU(hn::Compress(index, hn::RebindMask(di, m)), di, indices + size);
  (hn::StoreU(hn::Compress(columns.v, m), d, columns.array + size), ...);
  return static_cast<int>(hn::CountTrue(d, m));
}

// Moves a queue's entries past the first `lanes` to its front.
template <class... Arrays> HWY_INLINE void shift_queue(int lanes, std::int32_t* index, Arrays*... arrays) {
  const D d;
  const DI di;
  hn::Store(hn::LoadU(di, index + lanes), di, index);
  (hn::Store(hn::LoadU(d, arrays + lanes), d, arrays), ...);
}

using preint_stage::in_box;

// Shades the first `count` (≤ lanes) queued lanes and writes their samples to out; widens
// visible[0, 1) (span indices) to those that may be visible. With a 2D TF the lanes left
// after its lookup go on to `lit` instead (light_queued finishes them), pre-integrated after
// their gradients on to `segments` (preint_stage::light_segments).
template <VoxelType T>
HWY_INLINE void shade_queued(const Shading& sh, const Queue& q, int count, LitQueue& lit,
                             preint_stage::SegmentQueue& segments, int* visible) {
  const D d;
  const DI di;
  const detail::ShadeSpanArgs& a = sh.a;
  const V zero = hn::Zero(d);
  const QueueLanes l = queue_lanes(sh, q.index, count);
  M m = l.m;
  const V ux = hn::IfThenElseZero(m, hn::Load(d, q.ux)), uy = hn::IfThenElseZero(m, hn::Load(d, q.uy));
  const V uz = hn::IfThenElseZero(m, hn::Load(d, q.uz)), coord = hn::IfThenElseZero(m, hn::Load(d, q.coord));
  V alpha_tf = zero, tv = zero;
  VI v0 = hn::Zero(di), v1 = v0;
  if (sh.preint) { // the segment (SampleShader::shade_segment)
    const auto load = [&](const float* array) { return hn::IfThenElseZero(m, hn::Load(d, array)); };
    preint_stage::SegmentIn in{load(q.coord_f),
                               load(q.coord_m),
                               coord,
                               load(q.coord_e),
                               load(q.at0),
                               load(q.tail),
                               hn::Mul(hn::GatherIndex(d, sh.seg, l.index), hn::Set(d, a.inv_reference_length))};
    const V step[3] = {hn::Sub(ux, load(q.fx)), hn::Sub(uy, load(q.fy)), hn::Sub(uz, load(q.fz))};
    const V back[3] = {ux, uy, uz};
    const auto clamped = [&](V at, int k) { // the point at fraction `at` of the segment, in the box
      return hn::Min(hn::Max(hn::MulAdd(hn::Sub(at, hn::Set(d, 1.0f)), step[k], back[k]), zero), hn::Set(d, a.hi[k]));
    };
    if (sh.tf_2d) {
      preint_stage::queue_2d<T>(sh, l.m, l.index, in, step, back, segments, visible);
      return;
    }
    V r, g, b, centroid, gx = zero, gy = zero, gz = zero, grad_len = zero;
    preint_stage::integrate(a, l.m, in, nullptr, nullptr, r, g, b, alpha_tf, centroid);
    m = hn::And(m, hn::Gt(alpha_tf, zero));
    if (hn::AllFalse(d, m)) return;
    if (a.phong)
      world_gradient<T>(a, cell_at(a, clamped(centroid, 0), clamped(centroid, 1), clamped(centroid, 2)), l.m, gx, gy,
                        gz, grad_len);
    light(sh, l.index, m, r, g, b, alpha_tf, gx, gy, gz, grad_len, count, q.index, visible);
    return;
  }
  if (!sh.tf_2d) { // the 1D opacity before the gradient: a transparent lane needs none
    lut_axis(coord, a.value_bins, v0, v1, tv);
    alpha_tf = lut_channel(a.lut, v0, v1, tv, 3);
    m = hn::And(m, hn::Gt(alpha_tf, zero));
    if (hn::AllFalse(d, m)) return; // the span's pixels are zero already
  }
  V gx = zero, gy = zero, gz = zero, grad_len = zero;
  if (sh.needs_gradient) world_gradient<T>(a, cell_at(a, ux, uy, uz), l.m, gx, gy, gz, grad_len);
  if (!sh.tf_2d) {
    light(sh, l.index, m, lut_channel(a.lut, v0, v1, tv, 0), lut_channel(a.lut, v0, v1, tv, 1),
          lut_channel(a.lut, v0, v1, tv, 2), alpha_tf, gx, gy, gz, grad_len, count, q.index, visible);
    return;
  }
  alpha_tf = channel_2d(a.lut, bins_2d(a, coord, grad_len), 3);
  m = hn::And(m, hn::Gt(alpha_tf, zero));
  if (hn::AllFalse(d, m)) return;
  lit.size += push_lanes(m, lit.size, l.index, lit.index, Column{coord, lit.coord}, Column{alpha_tf, lit.alpha_tf},
                         Column{grad_len, lit.grad_len}, Column{gx, lit.gx}, Column{gy, lit.gy}, Column{gz, lit.gz});
  const int lanes = static_cast<int>(hn::Lanes(d));
  if (lit.size >= lanes) {
    light_queued(sh, lit, lanes, visible);
    lit.size -= lanes;
    shift_queue(lanes, lit.index, lit.coord, lit.alpha_tf, lit.grad_len, lit.gx, lit.gy, lit.gz);
  }
}

// Index coordinates of a batch's samples: from `points` when given, else the walk u0 + x·du.
struct Position {
  V x, y, z;
};
HWY_INLINE Position batch_position(const detail::ShadeSpanArgs& a, const float* const* points, const float* u0,
                                   const float* du, VI iota, int i) {
  const D d;
  const DI di;
  if (points[0] != nullptr)
    return {hn::LoadU(d, points[0] + i), hn::LoadU(d, points[1] + i), hn::LoadU(d, points[2] + i)};
  const V xf = hn::ConvertTo(d, hn::Add(iota, hn::Set(di, a.x0 + i)));
  return {hn::MulAdd(xf, hn::Set(d, du[0]), hn::Set(d, u0[0])), hn::MulAdd(xf, hn::Set(d, du[1]), hn::Set(d, u0[1])),
          hn::MulAdd(xf, hn::Set(d, du[2]), hn::Set(d, u0[2]))};
}

// Whether the macro cell (OccupancyGrid) of each sample may be visible.
HWY_INLINE M occupied(const detail::ShadeSpanArgs& a, V x, V y, V z) {
  const D d;
  const DI di;
  const auto cell_axis = [&](V u, int cells) {
    return hn::Min(hn::ShiftRight<MinMaxGrid::k_cell_shift>(hn::ConvertTo(di, u)), hn::Set(di, cells - 1));
  };
  const VI cell =
      hn::Add(hn::Mul(hn::Add(hn::Mul(cell_axis(z, a.cells[2]), hn::Set(di, a.cells[1])), cell_axis(y, a.cells[1])),
                      hn::Set(di, a.cells[0])),
              cell_axis(x, a.cells[0]));
  return hn::RebindMask(d, hn::Ne(hn::GatherIndex(di, a.occupancy, cell), hn::Zero(di)));
}

// The shininess as a whole exponent for pow_whole, or 0 (pow01).
unsigned whole_shininess(float shininess) {
  return shininess >= 1.0f && shininess <= 255.0f && shininess == std::floor(shininess)
             ? static_cast<unsigned>(shininess)
             : 0U;
}

template <VoxelType T>
void shade_span_typed(const detail::ShadeSpanArgs& a, int count, const float* seg, const float* skip_values,
                      int skip_stride, float skip_threshold, float* out, int* visible) {
  const D d;
  const DI di;
  const int lanes = static_cast<int>(hn::Lanes(d));
  const V zero = hn::Zero(d);
  const bool tf_2d = a.gradient_bins > 1;
  // Highway 1.0's Iota builds the vector through the stack (a store-forwarding stall per
  // call): build it once and add the batch's first index.
  const VI iota = hn::Iota(di, 0);
  const bool preint = a.preint_node != nullptr;
  const Shading shading{a, seg, out, tf_2d, a.phong || tf_2d, preint, whole_shininess(a.shininess), iota};
  Queue q;
  LitQueue lit;
  preint_stage::SegmentQueue segments;
  visible[0] = count, visible[1] = 0;
  for (int i = 0; i < count; i += lanes) {
    const int n = count - i < lanes ? count - i : lanes;
    const M valid = hn::RebindMask(d, hn::Lt(iota, hn::Set(di, n))); // FirstN builds an Iota on AVX2
    const Position back = batch_position(a, a.points, a.u0, a.du, iota, i);
    V ux = back.x, uy = back.y, uz = back.z, fx = zero, fy = zero, fz = zero;
    if (preint) {
      const Position front = batch_position(a, a.front, a.uf0, a.duf, iota, i);
      fx = front.x, fy = front.y, fz = front.z;
    }
    M m = hn::And(valid, in_box(a, ux, uy, uz));
    const M m_box = m;
    if (skip_values != nullptr) {
      V skip;
      if (skip_stride == 1 && n == lanes) {
        skip = hn::LoadU(d, skip_values + i);
      } else {
        const VI lane_index = hn::IfThenElseZero(hn::RebindMask(di, valid), hn::Add(iota, hn::Set(di, i)));
        skip = hn::GatherIndex(d, skip_values, hn::Mul(lane_index, hn::Set(di, skip_stride)));
      }
      m = hn::And(m, hn::Lt(skip, hn::Set(d, skip_threshold)));
    }
    const auto finish_zero = [&] {
      if (n == lanes) { // four vector stores (a short `rep stos` costs more)
        for (int k = 0; k < 4; ++k) hn::StoreU(zero, d, out + 4 * i + k * lanes);
        return;
      }
      for (int k = 0; k < 4 * n; ++k) out[4 * i + k] = 0.0f;
    };
    if (hn::AllFalse(d, m)) {
      finish_zero();
      continue;
    }
    // every lane from here on reads memory: park the inactive ones on voxel 0 (a terminated
    // lane's voxel is a cache miss in a large volume), but where a RowRun may load the batch's
    // row only those outside the box (a run needs every lane's position)
    const M keep = a.row_runs ? m_box : m;
    ux = hn::IfThenElseZero(keep, ux), uy = hn::IfThenElseZero(keep, uy), uz = hn::IfThenElseZero(keep, uz);
    // pre-integrated: the segment clipped to the box (at0: where its front enters it) and the
    // tail, the part of the next segment inside the box where its sample 2u − front is outside
    V at0 = zero, tail = zero, cf[3] = {zero, zero, zero}, e[3] = {zero, zero, zero};
    M has_tail = hn::FirstN(d, 0);
    if (preint) preint_stage::clip(a, m, ux, uy, uz, fx, fy, fz, at0, tail, has_tail, cf, e);
    const bool any_tail = preint && !hn::AllFalse(d, has_tail);
    if (a.occupancy != nullptr) {
      M flag = occupied(a, ux, uy, uz);
      if (preint)
        flag = hn::Or(flag, hn::And(m, occupied(a, cf[0], cf[1], cf[2]))); // a segment ending in an empty cell
      if (any_tail) flag = hn::Or(flag, hn::And(has_tail, occupied(a, e[0], e[1], e[2])));
      m = hn::And(m, flag);
      if (hn::AllFalse(d, m)) {
        finish_zero();
        continue;
      }
    }
    const Cell cell = cell_at(a, ux, uy, uz);
    V corner[8];
    if (const RowRun run = row_run<T>(a, cell, m_box, false); run.ok) {
      corners_of_run<T>(a, cell, run, corner);
    } else {
      corners<T>(a, cell, corner);
    }
    V v = lerp8(corner, cell);
    m = hn::And(m, hn::IsFinite(v));
    v = hn::IfThenElseZero(m, v); // NaN/Inf data: transparent, and no NaN reaches an index
    // outside the TF's visible value range the opacity is zero at any gradient (the TF
    // lookup itself waits for the queue: most lanes here are transparent)
    // (from the first bin's centre, which is the data's minimum: exact in float there)
    const V coord = hn::MulAdd(hn::Sub(v, hn::Set(d, a.value_min)), hn::Set(d, a.value_scale), hn::Set(d, 0.5f));
    V coord_f = coord, coord_m = coord, coord_e = coord;
    if (preint) {
      m = hn::And(m, preint_stage::segment_coords<T>(a, m, ux, uy, uz, cf, e, has_tail, any_tail, coord, coord_f,
                                                     coord_m, coord_e));
    } else {
      // (written so that a NaN coordinate passes, as lut_axis sends NaN to bin 0: v = value_min
      // with an infinite value_scale, for a data range narrower than ~1e-36)
      m = hn::AndNot(hn::Or(hn::Lt(coord, hn::Set(d, a.visible_lo)), hn::Gt(coord, hn::Set(d, a.visible_hi))), m);
    }
    finish_zero(); // the shading stage writes the visible lanes
    if (hn::AllFalse(d, m)) continue;
    // queue the lanes left
    const VI pixel = hn::Add(iota, hn::Set(di, i));
    q.size += preint ? push_lanes(m, q.size, pixel, q.index, Column{ux, q.ux}, Column{uy, q.uy}, Column{uz, q.uz},
                                  Column{coord, q.coord}, Column{coord_f, q.coord_f}, Column{coord_m, q.coord_m},
                                  Column{coord_e, q.coord_e}, Column{fx, q.fx}, Column{fy, q.fy}, Column{fz, q.fz},
                                  Column{at0, q.at0}, Column{tail, q.tail})
                     : push_lanes(m, q.size, pixel, q.index, Column{ux, q.ux}, Column{uy, q.uy}, Column{uz, q.uz},
                                  Column{coord, q.coord});
    if (q.size >= lanes) {
      shade_queued<T>(shading, q, lanes, lit, segments, visible);
      q.size -= lanes;
      if (preint)
        shift_queue(lanes, q.index, q.ux, q.uy, q.uz, q.coord, q.coord_f, q.coord_m, q.coord_e, q.fx, q.fy, q.fz, q.at0,
                    q.tail);
      else
        shift_queue(lanes, q.index, q.ux, q.uy, q.uz, q.coord);
    }
  }
  if (q.size > 0) shade_queued<T>(shading, q, q.size, lit, segments, visible);
  if (lit.size > 0) light_queued(shading, lit, lit.size, visible);
  if (segments.size > 0) preint_stage::light_segments(shading, segments, segments.size, visible);
}

void shade_span_simd(const detail::ShadeSpanArgs& a, int count, const float* seg, const float* skip_values,
                     int skip_stride, float skip_threshold, float* out, int* visible) {
  visit_stored_type(a.voxel_type, [&](auto tag) {
    shade_span_typed<voxel_type_of<typename decltype(tag)::type>()>(a, count, seg, skip_values, skip_stride,
                                                                    skip_threshold, out, visible);
  });
}

} // namespace
} // namespace focal::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <cassert>

#include <focal/kernels/simd.h>

namespace focal {

HWY_EXPORT(shade_span_simd);

bool simd_offsets_fit(glm::ivec3 dims, VoxelType type) {
  // precomputed gradients are one 4-byte word per voxel, gathered by index like float voxels
  const double voxels = static_cast<double>(dims.x) * dims.y * dims.z;
  return voxels * static_cast<double>(voxel_size(type)) + 4.0 < 2147483647.0;
}

SpanShader::SpanShader(const SampleShader& shader) : m_shader(shader) {
  const VolumeSampler& sampler = shader.sampler();
  const glm::ivec3 dims = sampler.dims();
  m_fits_32_bits = simd_offsets_fit(dims, sampler.voxels().type());
  detail::ShadeSpanArgs& a = m_args;
  const VoxelBuffer& voxels = sampler.voxels();
  a.voxels = voxels.bytes(), a.voxel_type = voxels.type();
  a.voxel_scale = voxels.scale(), a.voxel_offset = voxels.offset();
  a.nx = dims.x, a.ny = dims.y, a.nz = dims.z, a.sy = dims.x, a.sz = dims.x * dims.y;
  for (int k = 0; k < 3; ++k) a.hi[k] = sampler.hi()[k], a.inv_2h[k] = sampler.inv_2h()[k];
  const OccupancyGrid* occupancy = shader.occupancy();
  if (occupancy != nullptr && !occupancy->empty()) {
    a.occupancy = occupancy->flags();
    for (int k = 0; k < 3; ++k) a.cells[k] = occupancy->cells()[k];
  }
  const TfLut& lut = shader.lut();
  a.lut = &lut.table.data()->x;
  a.value_bins = lut.value_bins, a.gradient_bins = lut.gradient_bins;
  a.value_min = static_cast<float>(lut.first_centre()), a.value_scale = lut.value_scale;
  a.gradient_scale = lut.gradient_scale;
  lut.visible_coords(a.visible_lo, a.visible_hi);
  if (const PreintegratedTf* p = shader.preint(); p != nullptr) {
    a.preint_prefix = &p->prefix.data()->x, a.preint_node = &p->node.data()->x, a.preint_row = p->row_start.data();
    a.preint_visible = p->visible.data(), a.preint_visible_any = p->visible_any.data();
  }
  if (const GradientField* g = shader.precomputed(); g != nullptr) {
    a.gradients = g->data();
    for (int k = 0; k < 3; ++k) a.gradient_step[k] = g->step()[k];
  }
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col)
      a.to_world[row * 3 + col] = static_cast<float>(shader.shading().gradient_to_world[col][row]);
  a.min_gradient = shader.min_gradient(), a.inv_reference_length = shader.inv_reference_length();
  a.phong = shader.shading().phong;
  const ShadingSettings& s = shader.shading().settings;
  a.ambient = s.ambient, a.diffuse = s.diffuse, a.specular = s.specular, a.shininess = s.shininess;
  const bool bytes = a.voxel_type == VoxelType::uint8 || a.voxel_type == VoxelType::int8;
  m_run_step = bytes ? 0.95f : (a.voxel_type == VoxelType::float32 ? 0.0f : 0.8f);
}

VisibleRange SpanShader::operator()(const RowWalk& walk, int x0, int x1, const float* seg, SkipTest skip,
                                    glm::vec4* out) const {
  if (x1 <= x0) return {};
  // the segments' front ends, on the previous slice: eye + s·(u − eye) with s = 1 − Δ/z, and
  // Δ/z = ℓ_p / |dir_p| (ℓ_p = Δ·|dir_p / z|) the same for every pixel of the slice
  const glm::vec3 eye = m_shader.eye_index();
  const float s = 1.0f - seg[0] / glm::length(walk.dir0 + static_cast<float>(x0) * walk.ddir);
  const RowWalk front{eye + s * (walk.u0 - eye), s * walk.du, walk.dir0, walk.ddir};
  if (!simd_enabled() || !m_fits_32_bits) {
    VisibleRange visible{x1, x0};
    for (int x = x0; x < x1; ++x) {
      const int i = x - x0;
      if (skip.values != nullptr && skip.values[static_cast<std::ptrdiff_t>(skip.stride) * i] >= skip.threshold) {
        out[i] = glm::vec4(0.0f);
        continue;
      }
      out[i] = m_shader.shade_segment(
          front.index(x), walk.index(x), [&] { return walk.to_eye(x); }, seg[i]);
      if (out[i].a > 0.0f) visible.lo = std::min(visible.lo, x), visible.hi = x + 1;
    }
    return visible.empty() ? VisibleRange{} : visible;
  }
  detail::ShadeSpanArgs a = m_args;
  a.x0 = x0;
  for (int k = 0; k < 3; ++k)
    a.u0[k] = walk.u0[k], a.du[k] = walk.du[k], a.dir0[k] = walk.dir0[k], a.ddir[k] = walk.ddir[k];
  for (int k = 0; k < 3; ++k) a.uf0[k] = front.u0[k], a.duf[k] = front.du[k];
  // a batch of 16 pixels moves less than a voxel across rows and its voxels fit the loads
  // along them (14 voxels of 8 bits, 12 of 16): most batches lie in one row (otherwise the
  // test per batch costs more than it finds)
  a.row_runs = std::abs(walk.du.x) < m_run_step && 16.0f * std::max(std::abs(walk.du.y), std::abs(walk.du.z)) < 1.0f;
  int visible[2];
  HWY_DYNAMIC_DISPATCH(shade_span_simd)(a, x1 - x0, seg, skip.values, skip.stride, skip.threshold, &out->x, visible);
  return visible[0] < visible[1] ? VisibleRange{x0 + visible[0], x0 + visible[1]} : VisibleRange{};
}

VisibleRange SpanShader::operator()(const SamplePoints& points, int count, const float* seg, SkipTest skip,
                                    glm::vec4* out) const {
  static_assert(SamplePoints::k_lanes_max * sizeof(float) >= HWY_MAX_BYTES, "SamplePoints pads a whole vector");
  if (count <= 0) return {};
  assert(points.index[0] && points.index[1] && points.index[2] && points.to_sample[0] && points.to_sample[1] &&
         points.to_sample[2]);
  if (!simd_enabled() || !m_fits_32_bits) {
    VisibleRange visible{count, 0};
    for (int i = 0; i < count; ++i) {
      if (skip.values != nullptr && skip.values[static_cast<std::ptrdiff_t>(skip.stride) * i] >= skip.threshold) {
        out[i] = glm::vec4(0.0f);
        continue;
      }
      const glm::vec3 u(points.index[0][i], points.index[1][i], points.index[2][i]);
      const glm::vec3 to_sample(points.to_sample[0][i], points.to_sample[1][i], points.to_sample[2][i]);
      const auto to_light = [&] { return -glm::normalize(to_sample); };
      out[i] = points.front[0] != nullptr
                   ? m_shader.shade_segment(glm::vec3(points.front[0][i], points.front[1][i], points.front[2][i]), u,
                                            to_light, seg[i])
                   : m_shader.shade_lazy(u, to_light, seg[i]);
      if (out[i].a > 0.0f) visible.lo = std::min(visible.lo, i), visible.hi = i + 1;
    }
    return visible.empty() ? VisibleRange{} : visible;
  }
  detail::ShadeSpanArgs a = m_args;
  a.x0 = 0;
  for (int k = 0; k < 3; ++k) a.points[k] = points.index[k], a.to_sample[k] = points.to_sample[k];
  for (int k = 0; k < 3; ++k) a.front[k] = points.front[k];
  if (points.front[0] == nullptr) a.preint_node = nullptr, a.preint_prefix = nullptr;
  a.row_runs = false; // no walk along a voxel row
  int visible[2];
  HWY_DYNAMIC_DISPATCH(shade_span_simd)(a, count, seg, skip.values, skip.stride, skip.threshold, &out->x, visible);
  return visible[0] < visible[1] ? VisibleRange{visible[0], visible[1]} : VisibleRange{};
}

} // namespace focal
#endif

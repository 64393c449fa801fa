// shade_span: SampleShader::shade_lazy for a run of pixels, as one Highway kernel compiled
// for each x86 target (foreach_target re-includes this file once per target) and
// dispatched at run time. Same steps and order as SampleShader (docs/design.md §2); every lane
// whose sample is known to be zero is masked off, and a batch stops as soon as all are.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "focal/kernels/shade_span.cpp" // NOLINT
#include <hwy/foreach_target.h>                           // IWYU pragma: keep

#include <algorithm>
#include <cmath>

#include <hwy/contrib/math/math-inl.h>
#include <hwy/highway.h>

#include <focal/kernels/shade_span.h>
#include <focal/kernels/voxel_fetch-inl.h>

HWY_BEFORE_NAMESPACE();
namespace focal::HWY_NAMESPACE {
namespace {

using namespace voxel_fetch; // NOLINT(google-build-using-namespace): the kernel's own fragment

// The TF table's bin pair and weight on one axis (TfLut::axis): NaN and out-of-range clamp.
HWY_INLINE void lut_axis(V bins_coord, int bins, VI& i0, VI& i1, V& t) {
  const D d;
  const DI di;
  V c = hn::Sub(bins_coord, hn::Set(d, 0.5f));
  c = hn::IfThenZeroElse(hn::IsNaN(c), c);
  c = hn::Min(hn::Max(c, hn::Zero(d)), hn::Set(d, static_cast<float>(bins - 1)));
  const VI last = hn::Set(di, bins - 1);
  i0 = hn::Min(hn::ConvertTo(di, c), last);
  i1 = hn::Min(hn::Add(i0, hn::Set(di, 1)), last);
  t = hn::Sub(c, hn::ConvertTo(d, i0));
}

HWY_INLINE V lut_channel(const float* lut, VI e0, VI e1, V t, int channel) {
  const D d;
  const DI di;
  const VI four = hn::Set(di, 4), ch = hn::Set(di, channel);
  return lerp(hn::GatherIndex(d, lut, hn::Add(hn::Mul(e0, four), ch)),
              hn::GatherIndex(d, lut, hn::Add(hn::Mul(e1, four), ch)), t);
}

// x^y for x in [0, 1] (0^y = 0), y > 0.
HWY_INLINE V pow01(V x, V y) {
  const D d;
  const M positive = hn::Gt(x, hn::Zero(d));
  const V safe = hn::IfThenElse(positive, x, hn::Set(d, 1.0f));
  return hn::IfThenElseZero(positive, hn::Exp(d, hn::Mul(y, hn::Log(d, safe))));
}

// x^e for x in [0, 1] and a whole e in [1, 255] by repeated squaring (a handful of
// multiplies instead of Exp(Log)): shininess is a whole number in most scenes.
HWY_INLINE V pow_whole(V x, unsigned e) {
  const D d;
  V result = hn::Set(d, 1.0f);
  for (V power = x; e != 0; e >>= 1, power = hn::Mul(power, power))
    if (e & 1U) result = hn::Mul(result, power);
  return result;
}

// Lanes that passed every test but the expensive ones (TF lookup, gradient, colour, opacity
// correction, lighting), compacted so that stage runs on full vectors: visible samples are
// sparse along a slice row (about half the lanes of a batch with one).
struct Queue {
  static constexpr int k_capacity = 2 * HWY_MAX_BYTES / sizeof(float);
  HWY_ALIGN std::int32_t index[k_capacity]; ///< pixel, from the span's first
  HWY_ALIGN float ux[k_capacity], uy[k_capacity], uz[k_capacity];
  HWY_ALIGN float coord[k_capacity]; ///< the value's TF bin coordinate, (v − value_min)·value_scale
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

struct Shading { // per-span constants of the shading stage
  const detail::ShadeSpanArgs& a;
  const float* seg;
  float* out;
  bool tf_2d, needs_gradient;
  unsigned whole_shininess;
  VI iota; ///< 0, 1, 2, … (Iota once per span: see shade_span_typed)
};

// The world gradient at the cell's samples (index gradient → world, zero where not finite).
template <VoxelType T>
HWY_INLINE void world_gradient(const detail::ShadeSpanArgs& a, const Cell& cell, M lanes, V& gx, V& gy, V& gz,
                               V& grad_len) {
  const D d;
  V ix, iy, iz;
  if (a.gradients != nullptr) {
    precomputed_gradient(a, cell, ix, iy, iz);
  } else {
    V corner[8], minus[4], plus[4];
    const RowRun run = row_run<T>(a, cell, lanes, true);
    corners_and_x_neighbours<T>(a, cell, run, corner, minus, plus);
    gradient_on_the_fly<T>(a, cell, run, corner, minus, plus, ix, iy, iz);
  }
  const float* t = a.to_world;
  gx = hn::MulAdd(hn::Set(d, t[0]), ix, hn::MulAdd(hn::Set(d, t[1]), iy, hn::Mul(hn::Set(d, t[2]), iz)));
  gy = hn::MulAdd(hn::Set(d, t[3]), ix, hn::MulAdd(hn::Set(d, t[4]), iy, hn::Mul(hn::Set(d, t[5]), iz)));
  gz = hn::MulAdd(hn::Set(d, t[6]), ix, hn::MulAdd(hn::Set(d, t[7]), iy, hn::Mul(hn::Set(d, t[8]), iz)));
  grad_len = hn::Sqrt(hn::MulAdd(gx, gx, hn::MulAdd(gy, gy, hn::Mul(gz, gz))));
  const M finite = hn::IsFinite(grad_len);
  gx = hn::IfThenElseZero(finite, gx), gy = hn::IfThenElseZero(finite, gy), gz = hn::IfThenElseZero(finite, gz);
  grad_len = hn::IfThenElseZero(finite, grad_len);
}

// The 2D TF's bins around (value, |∇|), the value as its bin coordinate: value bins v0, v1
// (weight tv) in gradient rows g0, g1 (weight tg).
struct Bins2D {
  VI e00, e01, e10, e11;
  V tv, tg;
};

HWY_INLINE Bins2D bins_2d(const detail::ShadeSpanArgs& a, V coord, V grad_len) {
  const D d;
  const DI di;
  VI v0, v1, g0, g1;
  Bins2D b;
  lut_axis(coord, a.value_bins, v0, v1, b.tv);
  lut_axis(hn::Mul(grad_len, hn::Set(d, a.gradient_scale)), a.gradient_bins, g0, g1, b.tg);
  const VI bins = hn::Set(di, a.value_bins);
  b.e00 = hn::Add(hn::Mul(g0, bins), v0), b.e01 = hn::Add(hn::Mul(g0, bins), v1);
  b.e10 = hn::Add(hn::Mul(g1, bins), v0), b.e11 = hn::Add(hn::Mul(g1, bins), v1);
  return b;
}

HWY_INLINE V channel_2d(const float* lut, const Bins2D& b, int ch) {
  return lerp(lut_channel(lut, b.e00, b.e01, b.tv, ch), lut_channel(lut, b.e10, b.e11, b.tv, ch), b.tg);
}

// The last stage of the lanes `m` (pixels `index` from the span's first): colour, opacity
// correction and lighting; writes their samples and widens visible[0, 1) to them.
HWY_INLINE void light(const Shading& sh, VI index, M m, V r, V g, V b, V alpha_tf, V gx, V gy, V gz, V grad_len,
                      int count, const std::int32_t* indices, int* visible) {
  const D d;
  const DI di;
  const detail::ShadeSpanArgs& a = sh.a;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  // opacity correction: α = 1 − (1 − α_tf)^(ℓ/ℓ_ref)
  const V ratio = hn::Mul(hn::GatherIndex(d, sh.seg, index), hn::Set(d, a.inv_reference_length));
  const M opaque = hn::Ge(alpha_tf, one);
  const V alpha = hn::IfThenElse(opaque, one, hn::Sub(one, pow01(hn::Sub(one, hn::Min(alpha_tf, one)), ratio)));
  if (a.phong) {
    const M has_normal = hn::Gt(grad_len, hn::Set(d, a.min_gradient));
    V lx, ly, lz;
    if (a.to_sample[0] != nullptr) {
      lx = hn::GatherIndex(d, a.to_sample[0], index), ly = hn::GatherIndex(d, a.to_sample[1], index);
      lz = hn::GatherIndex(d, a.to_sample[2], index);
    } else {
      const V xf = hn::ConvertTo(d, hn::Add(index, hn::Set(di, a.x0)));
      lx = hn::MulAdd(xf, hn::Set(d, a.ddir[0]), hn::Set(d, a.dir0[0]));
      ly = hn::MulAdd(xf, hn::Set(d, a.ddir[1]), hn::Set(d, a.dir0[1]));
      lz = hn::MulAdd(xf, hn::Set(d, a.ddir[2]), hn::Set(d, a.dir0[2]));
    }
    const V light_len = hn::Sqrt(hn::MulAdd(lx, lx, hn::MulAdd(ly, ly, hn::Mul(lz, lz))));
    // n·l with l = −dir/|dir|, n = ∇/|∇|; two-sided, so only |n·l| matters
    const V dot = hn::MulAdd(gx, lx, hn::MulAdd(gy, ly, hn::Mul(gz, lz)));
    const V safe_len = hn::IfThenElse(has_normal, hn::Mul(grad_len, light_len), one);
    const V n_dot_l = hn::IfThenElseZero(has_normal, hn::Abs(hn::Div(dot, safe_len)));
    const V diffuse = hn::IfThenElse(has_normal, hn::MulAdd(hn::Set(d, a.diffuse), n_dot_l, hn::Set(d, a.ambient)),
                                     hn::Set(d, a.ambient + a.diffuse));
    V specular = zero;
    if (a.specular > 0.0f) {
      const V highlight =
          sh.whole_shininess != 0 ? pow_whole(n_dot_l, sh.whole_shininess) : pow01(n_dot_l, hn::Set(d, a.shininess));
      specular = hn::IfThenElseZero(has_normal, hn::Mul(hn::Set(d, a.specular), highlight));
    }
    r = hn::MulAdd(r, diffuse, specular), g = hn::MulAdd(g, diffuse, specular);
    b = hn::MulAdd(b, diffuse, specular);
  }
  const V alpha_out = hn::IfThenElseZero(m, alpha);
  HWY_ALIGN float rgba[4 * HWY_MAX_BYTES / sizeof(float)] = {};
  hn::StoreInterleaved4(hn::Mul(r, alpha_out), hn::Mul(g, alpha_out), hn::Mul(b, alpha_out), alpha_out, d, rgba);
  for (int l = 0; l < count; ++l) std::copy_n(rgba + 4 * l, 4, sh.out + 4 * static_cast<std::ptrdiff_t>(indices[l]));
  // the queues keep the span's order: their first and last lanes bound the visible ones
  visible[0] = std::min(visible[0], indices[0]), visible[1] = std::max(visible[1], indices[count - 1] + 1);
}

// The first `count` (≤ lanes) entries of a queue: the mask of those lanes and their pixels.
struct QueueLanes {
  M m;
  VI index;
};

HWY_INLINE QueueLanes queue_lanes(const Shading& sh, const std::int32_t* index, int count) {
  const D d;
  const DI di;
  const M m = hn::RebindMask(d, hn::Lt(sh.iota, hn::Set(di, count)));
  return {m, hn::IfThenElseZero(hn::RebindMask(di, m), hn::Load(di, index))};
}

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

// Shades the first `count` (≤ lanes) queued lanes and writes their samples to out; widens
// visible[0, 1) (span indices) to those that may be visible. With a 2D TF the lanes left
// after its lookup go on to `lit` instead (light_queued finishes them).
template <VoxelType T>
HWY_INLINE void shade_queued(const Shading& sh, const Queue& q, int count, LitQueue& lit, int* visible) {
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

template <VoxelType T>
void shade_span_typed(const detail::ShadeSpanArgs& a, int count, const float* seg, const float* skip_values,
                      int skip_stride, float skip_threshold, float* out, int* visible) {
  const D d;
  const DI di;
  const int lanes = static_cast<int>(hn::Lanes(d));
  const V zero = hn::Zero(d);
  const bool tf_2d = a.gradient_bins > 1;
  const unsigned whole_shininess =
      a.shininess >= 1.0f && a.shininess <= 255.0f && a.shininess == std::floor(a.shininess)
          ? static_cast<unsigned>(a.shininess)
          : 0U;
  // Highway 1.0's Iota builds the vector through the stack (a store-forwarding stall per
  // call): build it once and add the batch's first index.
  const VI iota = hn::Iota(di, 0);
  const Shading shading{a, seg, out, tf_2d, a.phong || tf_2d, whole_shininess, iota};
  Queue q;
  LitQueue lit;
  visible[0] = count, visible[1] = 0;
  for (int i = 0; i < count; i += lanes) {
    const int n = count - i < lanes ? count - i : lanes;
    const M valid = hn::RebindMask(d, hn::Lt(iota, hn::Set(di, n))); // FirstN builds an Iota on AVX2
    V ux, uy, uz;
    if (a.points[0] != nullptr) {
      ux = hn::LoadU(d, a.points[0] + i), uy = hn::LoadU(d, a.points[1] + i), uz = hn::LoadU(d, a.points[2] + i);
    } else {
      const V xf = hn::ConvertTo(d, hn::Add(iota, hn::Set(di, a.x0 + i)));
      ux = hn::MulAdd(xf, hn::Set(d, a.du[0]), hn::Set(d, a.u0[0]));
      uy = hn::MulAdd(xf, hn::Set(d, a.du[1]), hn::Set(d, a.u0[1]));
      uz = hn::MulAdd(xf, hn::Set(d, a.du[2]), hn::Set(d, a.u0[2]));
    }
    M m = hn::And(valid, hn::And(hn::Ge(ux, zero), hn::And(hn::Ge(uy, zero), hn::Ge(uz, zero))));
    m = hn::And(m, hn::And(hn::Le(ux, hn::Set(d, a.hi[0])),
                           hn::And(hn::Le(uy, hn::Set(d, a.hi[1])), hn::Le(uz, hn::Set(d, a.hi[2])))));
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
    if (a.occupancy != nullptr) {
      const auto cell_axis = [&](V u, int cells) {
        return hn::Min(hn::ShiftRight<MinMaxGrid::k_cell_shift>(hn::ConvertTo(di, u)), hn::Set(di, cells - 1));
      };
      const VI cell = hn::Add(
          hn::Mul(hn::Add(hn::Mul(cell_axis(uz, a.cells[2]), hn::Set(di, a.cells[1])), cell_axis(uy, a.cells[1])),
                  hn::Set(di, a.cells[0])),
          cell_axis(ux, a.cells[0]));
      const VI flag = hn::GatherIndex(di, a.occupancy, cell);
      m = hn::And(m, hn::RebindMask(d, hn::Ne(flag, hn::Zero(di))));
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
    const V coord = hn::Mul(hn::Sub(v, hn::Set(d, a.value_min)), hn::Set(d, a.value_scale));
    // (written so that a NaN coordinate passes, as lut_axis sends NaN to bin 0: v = value_min
    // with an infinite value_scale, for a data range narrower than ~1e-36)
    m = hn::AndNot(hn::Or(hn::Lt(coord, hn::Set(d, a.visible_lo)), hn::Gt(coord, hn::Set(d, a.visible_hi))), m);
    finish_zero(); // the shading stage writes the visible lanes
    if (hn::AllFalse(d, m)) continue;
    // queue the lanes left
    q.size += push_lanes(m, q.size, hn::Add(iota, hn::Set(di, i)), q.index, Column{ux, q.ux}, Column{uy, q.uy},
                         Column{uz, q.uz}, Column{coord, q.coord});
    if (q.size >= lanes) {
      shade_queued<T>(shading, q, lanes, lit, visible);
      q.size -= lanes;
      shift_queue(lanes, q.index, q.ux, q.uy, q.uz, q.coord);
    }
  }
  if (q.size > 0) shade_queued<T>(shading, q, q.size, lit, visible);
  if (lit.size > 0) light_queued(shading, lit, lit.size, visible);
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

#include <focal/core/simd.h>

namespace focal {

HWY_EXPORT(shade_span_simd);

SpanShader::SpanShader(const SampleShader& shader) : m_shader(shader) {
  const VolumeSampler& sampler = shader.sampler();
  const glm::ivec3 dims = sampler.dims();
  // gather indices and byte offsets are 32-bit: voxels × max(3 gradient floats, voxel bytes)
  m_fits_32_bits = static_cast<double>(dims.x) * dims.y * dims.z * 4.0 < 2147483647.0;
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
  a.value_min = static_cast<float>(lut.value_min), a.value_scale = lut.value_scale;
  a.gradient_scale = lut.gradient_scale;
  lut.visible_coords(a.visible_lo, a.visible_hi);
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
  if (!simd_enabled() || !m_fits_32_bits) {
    VisibleRange visible{x1, x0};
    for (int x = x0; x < x1; ++x) {
      const int i = x - x0;
      if (skip.values != nullptr && skip.values[static_cast<std::ptrdiff_t>(skip.stride) * i] >= skip.threshold) {
        out[i] = glm::vec4(0.0f);
        continue;
      }
      out[i] = m_shader.shade_lazy(
          walk.index(x), [&] { return walk.to_eye(x); }, seg[i]);
      if (out[i].a > 0.0f) visible.lo = std::min(visible.lo, x), visible.hi = x + 1;
    }
    return visible.empty() ? VisibleRange{} : visible;
  }
  detail::ShadeSpanArgs a = m_args;
  a.x0 = x0;
  for (int k = 0; k < 3; ++k)
    a.u0[k] = walk.u0[k], a.du[k] = walk.du[k], a.dir0[k] = walk.dir0[k], a.ddir[k] = walk.ddir[k];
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
      out[i] = m_shader.shade_lazy(
          u, [&] { return -glm::normalize(to_sample); }, seg[i]);
      if (out[i].a > 0.0f) visible.lo = std::min(visible.lo, i), visible.hi = i + 1;
    }
    return visible.empty() ? VisibleRange{} : visible;
  }
  detail::ShadeSpanArgs a = m_args;
  a.x0 = 0;
  for (int k = 0; k < 3; ++k) a.points[k] = points.index[k], a.to_sample[k] = points.to_sample[k];
  a.row_runs = false; // no walk along a voxel row
  int visible[2];
  HWY_DYNAMIC_DISPATCH(shade_span_simd)(a, count, seg, skip.values, skip.stride, skip.threshold, &out->x, visible);
  return visible[0] < visible[1] ? VisibleRange{visible[0], visible[1]} : VisibleRange{};
}

} // namespace focal
#endif

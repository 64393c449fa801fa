// The shading stage of the kernel (shade_span.cpp), per Highway target: the TF lookups (a
// value's bin pair on one axis, the 2D TF's bins around (value, |∇|)), the world gradient,
// and the last step of a vector of lanes: colour, opacity correction and Phong lighting.
// Included once per target by shade_span.cpp (foreach_target), hence the toggled guard
// instead of #pragma once (as voxel_fetch-inl.h).
#if defined(FOCAL_KERNELS_SHADE_STAGE_INL_H_) == defined(HWY_TARGET_TOGGLE) // NOLINT
#ifdef FOCAL_KERNELS_SHADE_STAGE_INL_H_
#undef FOCAL_KERNELS_SHADE_STAGE_INL_H_
#else
#define FOCAL_KERNELS_SHADE_STAGE_INL_H_
#endif

#include <algorithm>
#include <cstddef>
#include <cstdint>

#include <hwy/contrib/math/math-inl.h>
#include <hwy/highway.h>

#include <focal/kernels/shade_span.h>
#include <focal/kernels/voxel_fetch-inl.h>

HWY_BEFORE_NAMESPACE();
namespace focal::HWY_NAMESPACE {
namespace shade_stage {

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

struct Shading { // per-span constants of the shading stage
  const detail::ShadeSpanArgs& a;
  const float* seg;
  float* out;
  bool tf_2d, needs_gradient, preint;
  unsigned whole_shininess;
  VI iota; ///< 0, 1, 2, … (Iota once per span: see shade_span_typed)
};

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

// The direction from the lanes' samples towards the eye / lens, unnormalised (its length in
// light_len): −(the ray's direction), from SamplePoints::to_sample or the walk's.
HWY_INLINE void light_direction(const Shading& sh, VI index, V& lx, V& ly, V& lz, V& light_len) {
  const D d;
  const DI di;
  const detail::ShadeSpanArgs& a = sh.a;
  if (a.to_sample[0] != nullptr) {
    lx = hn::GatherIndex(d, a.to_sample[0], index), ly = hn::GatherIndex(d, a.to_sample[1], index);
    lz = hn::GatherIndex(d, a.to_sample[2], index);
  } else {
    const V xf = hn::ConvertTo(d, hn::Add(index, hn::Set(di, a.x0)));
    lx = hn::MulAdd(xf, hn::Set(d, a.ddir[0]), hn::Set(d, a.dir0[0]));
    ly = hn::MulAdd(xf, hn::Set(d, a.ddir[1]), hn::Set(d, a.dir0[1]));
    lz = hn::MulAdd(xf, hn::Set(d, a.ddir[2]), hn::Set(d, a.dir0[2]));
  }
  light_len = hn::Sqrt(hn::MulAdd(lx, lx, hn::MulAdd(ly, ly, hn::Mul(lz, lz))));
}

// phong_terms lane by lane: the diffuse factor and the specular term of gradient (gx, gy, gz)
// of length grad_len lit from direction (lx, ly, lz) of length light_len.
HWY_INLINE void phong_factors(const Shading& sh, V gx, V gy, V gz, V grad_len, V lx, V ly, V lz, V light_len,
                              V& diffuse, V& specular) {
  const D d;
  const detail::ShadeSpanArgs& a = sh.a;
  const V one = hn::Set(d, 1.0f);
  const M has_normal = hn::Gt(grad_len, hn::Set(d, a.min_gradient));
  // n·l with l = −dir/|dir|, n = ∇/|∇|; two-sided, so only |n·l| matters
  const V dot = hn::MulAdd(gx, lx, hn::MulAdd(gy, ly, hn::Mul(gz, lz)));
  const V safe_len = hn::IfThenElse(has_normal, hn::Mul(grad_len, light_len), one);
  const V n_dot_l = hn::IfThenElseZero(has_normal, hn::Abs(hn::Div(dot, safe_len)));
  diffuse = hn::IfThenElse(has_normal, hn::MulAdd(hn::Set(d, a.diffuse), n_dot_l, hn::Set(d, a.ambient)),
                           hn::Set(d, a.ambient + a.diffuse));
  specular = hn::Zero(d);
  if (a.specular > 0.0f) {
    const V highlight =
        sh.whole_shininess != 0 ? pow_whole(n_dot_l, sh.whole_shininess) : pow01(n_dot_l, hn::Set(d, a.shininess));
    specular = hn::IfThenElseZero(has_normal, hn::Mul(hn::Set(d, a.specular), highlight));
  }
}

// The last stage of the lanes `m` (pixels `index` from the span's first): colour, opacity
// correction and lighting (none where `lit`: a 2D TF's pre-integrated pieces are lit each);
// writes their samples and widens visible[0, 1) to them.
HWY_INLINE void light(const Shading& sh, VI index, M m, V r, V g, V b, V alpha_tf, V gx, V gy, V gz, V grad_len,
                      int count, const std::int32_t* indices, int* visible, bool lit = false) {
  const D d;
  const detail::ShadeSpanArgs& a = sh.a;
  const V one = hn::Set(d, 1.0f);
  // opacity correction: α = 1 − (1 − α_tf)^(ℓ/ℓ_ref) (a pre-integrated segment's opacity is its own)
  V alpha = alpha_tf;
  if (!sh.preint) {
    const V ratio = hn::Mul(hn::GatherIndex(d, sh.seg, index), hn::Set(d, a.inv_reference_length));
    const M opaque = hn::Ge(alpha_tf, one);
    alpha = hn::IfThenElse(opaque, one, hn::Sub(one, pow01(hn::Sub(one, hn::Min(alpha_tf, one)), ratio)));
  }
  if (a.phong && !lit) {
    V lx, ly, lz, light_len, diffuse, specular;
    light_direction(sh, index, lx, ly, lz, light_len);
    phong_factors(sh, gx, gy, gz, grad_len, lx, ly, lz, light_len, diffuse, specular);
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

} // namespace shade_stage
} // namespace focal::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif // toggled guard

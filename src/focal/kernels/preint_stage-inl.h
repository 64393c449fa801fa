// The pre-integrated segment in the kernel (shade_span.cpp), per Highway target:
// PreintegratedTf::integrate lane by lane (the integral functions at the pieces' ends, each
// piece's mean, the pieces composited front to back) and the points along a segment where its
// values and its gradient are taken. Included once per target by shade_span.cpp
// (foreach_target), hence the toggled guard instead of #pragma once (as voxel_fetch-inl.h).
#if defined(FOCAL_KERNELS_PREINT_STAGE_INL_H_) == defined(HWY_TARGET_TOGGLE) // NOLINT
#ifdef FOCAL_KERNELS_PREINT_STAGE_INL_H_
#undef FOCAL_KERNELS_PREINT_STAGE_INL_H_
#else
#define FOCAL_KERNELS_PREINT_STAGE_INL_H_
#endif

#include <hwy/contrib/math/math-inl.h>
#include <hwy/highway.h>

#include <focal/kernels/shade_span.h>
#include <focal/kernels/shade_stage-inl.h>
#include <focal/kernels/voxel_fetch-inl.h>
#include <focal/volume/preintegrated_tf.h>

HWY_BEFORE_NAMESPACE();
namespace focal::HWY_NAMESPACE {
namespace preint_stage {

using namespace voxel_fetch; // NOLINT(google-build-using-namespace): the kernel's own fragments
using namespace shade_stage; // NOLINT(google-build-using-namespace)

// preint_node_coordinate: clamped, NaN → 0.
HWY_INLINE V node_coordinate(V coord, int bins) {
  const D d;
  V c = hn::Sub(coord, hn::Set(d, 0.5f));
  c = hn::IfThenZeroElse(hn::IsNaN(c), c);
  return hn::Min(hn::Max(c, hn::Zero(d)), hn::Set(d, static_cast<float>(bins - 1)));
}

// The 4 floats of entry e of a table of float quadruples.
HWY_INLINE void gather4(const float* table, VI e, V* out) {
  const D d;
  const DI di;
  const VI base = hn::Mul(e, hn::Set(di, 4));
  for (int c = 0; c < 4; ++c) out[c] = hn::GatherIndex(d, table, hn::Add(base, hn::Set(di, c)));
}

// PreintegratedTf::Point lane by lane.
struct Point {
  VI bin;
  V t, x; // x = bin + t
  V n0[4], n1[4], p0[4];
};

// PreintegratedTf::point at node coordinates x, the gradient rows from row0 and row1
// (elements) blended by tg (a 1D TF: one row, row1 unused).
HWY_INLINE Point point_at(const detail::ShadeSpanArgs& a, V x, VI row0, VI row1, V tg) {
  const DI di;
  Point p;
  p.x = x;
  p.bin = hn::Min(hn::ConvertTo(di, x), hn::Set(di, a.value_bins - 2));
  p.t = hn::Sub(x, hn::ConvertTo(D(), p.bin));
  const VI e = hn::Add(row0, p.bin), one = hn::Set(di, 1);
  gather4(a.preint_node, e, p.n0), gather4(a.preint_node, hn::Add(e, one), p.n1), gather4(a.preint_prefix, e, p.p0);
  if (a.gradient_bins > 1) {
    V n0[4], n1[4], p0[4];
    const VI e1 = hn::Add(row1, p.bin);
    gather4(a.preint_node, e1, n0), gather4(a.preint_node, hn::Add(e1, one), n1), gather4(a.preint_prefix, e1, p0);
    for (int c = 0; c < 4; ++c)
      p.n0[c] = lerp(p.n0[c], n0[c], tg), p.n1[c] = lerp(p.n1[c], n1[c], tg), p.p0[c] = lerp(p.p0[c], p0[c], tg);
  }
  return p;
}

// preint_run_mean: the mean (τ, τ·rgb) over the run between two points, in either order.
HWY_INLINE void run_mean(const Point& a, const Point& b, V* mean) {
  const D d;
  const M a_first = hn::Le(a.x, b.x);
  const auto pick = [&](V u, V w, bool low) {
    return low ? hn::IfThenElse(a_first, u, w) : hn::IfThenElse(a_first, w, u);
  };
  const VI lb = hn::IfThenElse(hn::RebindMask(DI(), a_first), a.bin, b.bin);
  const VI hb = hn::IfThenElse(hn::RebindMask(DI(), a_first), b.bin, a.bin);
  const V tl = pick(a.t, b.t, true), th = pick(a.t, b.t, false);
  const M same = hn::RebindMask(d, hn::Eq(lb, hb));
  const V one = hn::Set(d, 1.0f), half = hn::Set(d, 0.5f);
  const V run = hn::Add(hn::Sub(hn::ConvertTo(d, hb), hn::ConvertTo(d, lb)), hn::Sub(th, tl));
  const V inv_run = hn::Div(one, hn::IfThenElse(same, one, run));
  const V rest = hn::Sub(one, tl), mid_lo = hn::Mul(half, hn::Add(one, tl)), mid_hi = hn::Mul(half, th);
  const V within = hn::Mul(half, hn::Add(tl, th));
  for (int c = 0; c < 4; ++c) {
    const V l0 = pick(a.n0[c], b.n0[c], true), l1 = pick(a.n1[c], b.n1[c], true), lp = pick(a.p0[c], b.p0[c], true);
    const V h0 = pick(a.n0[c], b.n0[c], false), h1 = pick(a.n1[c], b.n1[c], false), hp = pick(a.p0[c], b.p0[c], false);
    const V whole = hn::Sub(hp, hn::MulAdd(half, hn::Add(l0, l1), lp));
    const V integral = hn::MulAdd(rest, lerp(l0, l1, mid_lo), hn::MulAdd(th, lerp(h0, h1, mid_hi), whole));
    mean[c] = hn::IfThenElse(same, lerp(l0, l1, within), hn::Mul(integral, inv_run));
  }
}

// PreintegratedTf::integrate: the segment of `ratio` reference lengths from TF bin coordinate
// coord_f through coord_m to coord_b (a 2D TF: at gradient magnitude grad_len) as straight
// colour r, g, b, opacity alpha and the centroid of its emission (0 front, 1 back).
HWY_INLINE void integrate(const detail::ShadeSpanArgs& a, V coord_f, V coord_m, V coord_b, V grad_len, V ratio, V& r,
                          V& g, V& b, V& alpha, V& centroid) {
  const D d;
  const DI di;
  constexpr int pieces = k_preint_pieces, half = pieces / 2;
  VI row0 = hn::Zero(di), row1 = row0;
  V tg = hn::Zero(d);
  if (a.gradient_bins > 1) {
    VI g0, g1;
    lut_axis(hn::Mul(grad_len, hn::Set(d, a.gradient_scale)), a.gradient_bins, g0, g1, tg);
    const VI bins = hn::Set(di, a.value_bins);
    row0 = hn::Mul(g0, bins), row1 = hn::Mul(g1, bins);
  }
  const V xf = node_coordinate(coord_f, a.value_bins), xm = node_coordinate(coord_m, a.value_bins);
  const V xb = node_coordinate(coord_b, a.value_bins);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  const V piece_ratio = hn::Mul(ratio, hn::Set(d, 1.0f / static_cast<float>(pieces)));
  V transmittance = one, cr = zero, cg = zero, cb = zero, weighted = zero;
  Point previous = point_at(a, xf, row0, row1, tg);
  for (int k = 0; k < pieces; ++k) {
    const int j = k + 1 <= half ? k + 1 : k + 1 - half;
    const V t = hn::Set(d, static_cast<float>(j) / static_cast<float>(half));
    const V x = k + 1 == half ? xm : k + 1 == pieces ? xb : k + 1 < half ? lerp(xf, xm, t) : lerp(xm, xb, t);
    const Point next = point_at(a, x, row0, row1, tg);
    V mean[4];
    run_mean(previous, next, mean);
    previous = next;
    const M positive = hn::Gt(mean[0], zero);
    const V share = hn::IfThenElseZero(positive, hn::Neg(hn::Expm1(d, hn::Neg(hn::Mul(mean[0], piece_ratio)))));
    const V w = hn::Mul(transmittance, share);
    const V scale = hn::Div(w, hn::IfThenElse(positive, mean[0], one));
    cr = hn::MulAdd(scale, mean[1], cr), cg = hn::MulAdd(scale, mean[2], cg), cb = hn::MulAdd(scale, mean[3], cb);
    weighted = hn::MulAdd(w, hn::Set(d, static_cast<float>(k) + 0.5f), weighted);
    transmittance = hn::Sub(transmittance, w);
  }
  alpha = hn::Sub(one, transmittance);
  const M visible = hn::Gt(alpha, zero);
  alpha = hn::IfThenElseZero(visible, alpha);
  const V safe = hn::IfThenElse(visible, alpha, one);
  const V inv = hn::Div(one, safe);
  r = hn::Mul(cr, inv), g = hn::Mul(cg, inv), b = hn::Mul(cb, inv);
  centroid = hn::IfThenElse(visible, hn::Div(weighted, hn::Mul(safe, hn::Set(d, static_cast<float>(pieces)))),
                            hn::Set(d, 0.5f));
}

} // namespace preint_stage
} // namespace focal::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif // toggled guard

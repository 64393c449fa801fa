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

// The gradient rows (their first nodes) and weight of a piece (a 1D TF: row 0); one: the two
// rows are one run of identical rows (PreintegratedTf::row_start) in every lane, so the blend
// between them is the first row itself.
struct Rows {
  VI row0, row1;
  V tg;
  bool one;
};

// PreintegratedTf::point at node coordinates x, the gradient rows blended by their weight (read
// once where they are one).
HWY_INLINE Point point_at(const detail::ShadeSpanArgs& a, V x, const Rows& rows) {
  const DI di;
  Point p;
  p.x = x;
  p.bin = hn::Min(hn::ConvertTo(di, x), hn::Set(di, a.value_bins - 2));
  p.t = hn::Sub(x, hn::ConvertTo(D(), p.bin));
  const VI e = hn::Add(rows.row0, p.bin), one = hn::Set(di, 1);
  gather4(a.preint_node, e, p.n0), gather4(a.preint_node, hn::Add(e, one), p.n1), gather4(a.preint_prefix, e, p.p0);
  if (!rows.one) {
    V n0[4], n1[4], p0[4];
    const VI e1 = hn::Add(rows.row1, p.bin);
    gather4(a.preint_node, e1, n0), gather4(a.preint_node, hn::Add(e1, one), n1), gather4(a.preint_prefix, e1, p0);
    for (int c = 0; c < 4; ++c) {
      p.n0[c] = lerp(p.n0[c], n0[c], rows.tg), p.n1[c] = lerp(p.n1[c], n1[c], rows.tg);
      p.p0[c] = lerp(p.p0[c], p0[c], rows.tg);
    }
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

// Inside the box spanned by the voxel centres.
HWY_INLINE M in_box(const detail::ShadeSpanArgs& a, V x, V y, V z) {
  const D d;
  const V zero = hn::Zero(d);
  return hn::And(
      hn::And(hn::Ge(x, zero), hn::And(hn::Ge(y, zero), hn::Ge(z, zero))),
      hn::And(hn::Le(x, hn::Set(d, a.hi[0])), hn::And(hn::Le(y, hn::Set(d, a.hi[1])), hn::Le(z, hn::Set(d, a.hi[2])))));
}

// VolumeSampler::inside_fraction lane by lane: from `from` (inside) towards `to`, the largest t
// in [0, 1] with from + t·(to − from) inside.
HWY_INLINE V inside_fraction(const detail::ShadeSpanArgs& a, const V* from, const V* to) {
  const D d;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  V t = one;
  for (int k = 0; k < 3; ++k) {
    const V hi = hn::Set(d, a.hi[k]), delta = hn::Sub(to[k], from[k]);
    const M below = hn::Lt(to[k], zero), above = hn::Gt(to[k], hi);
    const V safe = hn::IfThenElse(hn::Or(below, above), delta, one);
    const V bound = hn::IfThenElse(below, zero, hi);
    t = hn::IfThenElse(hn::Or(below, above), hn::Min(t, hn::Div(hn::Sub(bound, from[k]), safe)), t);
  }
  return hn::Max(t, zero);
}

// A segment as shade_queued hands it over (SampleShader::shade_segment): the TF bin coordinates
// at its (clipped) front, halfway and back, and at the tail's end; where its front enters the
// box (at0) and the tail's length (0: none) as fractions of the segment, its length in reference
// lengths.
struct SegmentIn {
  V coord_f, coord_m, coord_b, coord_e, at0, tail, ratio;
};

// The composite of PreintegratedTf::composite so far.
struct Composite {
  V transmittance, r, g, b, weighted;
};

// One piece from point p0 to p1 (PreintegratedTf::composite's loop body), `ratio` reference
// lengths, lit by diffuse, specular (null: unlit), centred at `at`.
HWY_INLINE void add_piece(const Point& p0, const Point& p1, V ratio, const V* lit, V at, Composite& c) {
  const D d;
  const V zero = hn::Zero(d);
  V mean[4];
  run_mean(p0, p1, mean);
  const M positive = hn::Gt(mean[0], zero);
  const V share = hn::IfThenElseZero(positive, hn::Neg(hn::Expm1(d, hn::Neg(hn::Mul(mean[0], ratio)))));
  const V w = hn::Mul(c.transmittance, share);
  V scale = hn::Div(w, hn::IfThenElse(positive, mean[0], hn::Set(d, 1.0f)));
  V spec = zero;
  if (lit != nullptr) scale = hn::Mul(scale, lit[0]), spec = hn::Mul(w, lit[1]);
  c.r = hn::MulAdd(scale, mean[1], hn::Add(c.r, spec)), c.g = hn::MulAdd(scale, mean[2], hn::Add(c.g, spec));
  c.b = hn::MulAdd(scale, mean[3], hn::Add(c.b, spec));
  c.weighted = hn::MulAdd(w, at, c.weighted);
  c.transmittance = hn::Sub(c.transmittance, w);
}

// The Rows of gradient magnitude grad_len in the lanes m (a 1D TF: row 0).
HWY_INLINE Rows rows_of(const detail::ShadeSpanArgs& a, M m, V grad_len) {
  const D d;
  const DI di;
  Rows rows{hn::Zero(di), hn::Zero(di), hn::Zero(d), true};
  if (a.gradient_bins <= 1) return rows;
  VI g0, g1;
  lut_axis(hn::Mul(grad_len, hn::Set(d, a.gradient_scale)), a.gradient_bins, g0, g1, rows.tg);
  rows.row0 = hn::GatherIndex(di, a.preint_row, g0), rows.row1 = hn::GatherIndex(di, a.preint_row, g1);
  rows.one = hn::AllTrue(d, hn::Or(hn::Not(m), hn::RebindMask(d, hn::Eq(rows.row0, rows.row1))));
  return rows;
}

// PreintegratedTf::composite of the segment's k_preint_pieces pieces (preint_pieces) and its tail,
// lanes m: straight colour r, g, b (lit where `lit` is given), opacity alpha and the centroid of
// its emission. A 1D TF (grad_len null): one row. A 2D TF: piece k (the tail: k_preint_pieces) at
// gradient magnitude grad_len[k], lit by lit[2k], lit[2k + 1]. A piece starts with the previous
// one's end point where both read one row, the same in every lane.
HWY_INLINE void integrate(const detail::ShadeSpanArgs& a, M m, const SegmentIn& in, const V* grad_len, const V* lit,
                          V& r, V& g, V& b, V& alpha, V& centroid) {
  const D d;
  constexpr int pieces = k_preint_pieces, half = pieces / 2;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  const V xf = node_coordinate(in.coord_f, a.value_bins), xm = node_coordinate(in.coord_m, a.value_bins);
  const V xb = node_coordinate(in.coord_b, a.value_bins);
  const V length = hn::Sub(one, in.at0);
  const V piece_ratio = hn::Mul(hn::Mul(in.ratio, length), hn::Set(d, 1.0f / static_cast<float>(pieces)));
  Composite c{one, zero, zero, zero, zero};
  const auto end = [&](int k) {
    const int j = k <= half ? k : k - half;
    const V t = hn::Set(d, static_cast<float>(j) / static_cast<float>(half));
    return k == 0 ? xf : k == half ? xm : k == pieces ? xb : k < half ? lerp(xf, xm, t) : lerp(xm, xb, t);
  };
  Point previous;
  VI previous_row = hn::Zero(DI());
  bool previous_one = false;
  const auto piece = [&](V x0, V x1, int k, V ratio, V at) {
    const Rows rows = rows_of(a, m, grad_len ? grad_len[k] : zero);
    const bool shared = previous_one && rows.one &&
                        hn::AllTrue(d, hn::Or(hn::Not(m), hn::RebindMask(d, hn::Eq(rows.row0, previous_row))));
    const Point p0 = shared ? previous : point_at(a, x0, rows);
    previous = point_at(a, x1, rows), previous_row = rows.row0, previous_one = rows.one;
    add_piece(p0, previous, ratio, lit ? lit + 2 * k : nullptr, at, c);
  };
  const auto at = [&](int k) {
    return hn::MulAdd(hn::Set(d, (static_cast<float>(k) + 0.5f) / static_cast<float>(pieces)), length, in.at0);
  };
  if (grad_len == nullptr) { // one row: every piece starts with the previous one's end
    const Rows rows = rows_of(a, m, zero);
    previous = point_at(a, xf, rows), previous_one = true;
    for (int k = 0; k < pieces; ++k) {
      const Point next = point_at(a, end(k + 1), rows);
      add_piece(previous, next, piece_ratio, nullptr, at(k), c);
      previous = next;
    }
  } else {
    for (int k = 0; k < pieces; ++k) piece(end(k), end(k + 1), k, piece_ratio, at(k));
  }
  if (!hn::AllFalse(d, hn::Gt(in.tail, zero))) // the next segment's part inside the box, where its sample is outside
    piece(xb, node_coordinate(in.coord_e, a.value_bins), pieces, hn::Mul(in.ratio, in.tail),
          hn::MulAdd(hn::Set(d, 0.5f), in.tail, one));
  alpha = hn::Sub(one, c.transmittance);
  const M visible = hn::Gt(alpha, zero);
  alpha = hn::IfThenElseZero(visible, alpha);
  const V safe = hn::IfThenElse(visible, alpha, one);
  const V inv = hn::Div(one, safe);
  r = hn::Mul(c.r, inv), g = hn::Mul(c.g, inv), b = hn::Mul(c.b, inv);
  centroid = hn::IfThenElse(visible, hn::Div(c.weighted, safe), hn::Set(d, 0.5f));
}

// SampleShader::shade_segment's clipping, lanes m: the segment from the front (fx, fy, fz; set
// to zero outside m) to u clipped to the box (at0: where it enters, front cf), and its tail to
// e, the part of the next segment inside the box where its sample 2u − front is outside (tail:
// its length as a fraction of the segment, 0 without; has_tail).
HWY_INLINE void clip(const detail::ShadeSpanArgs& a, M m, V ux, V uy, V uz, V& fx, V& fy, V& fz, V& at0, V& tail,
                     M& has_tail, V* cf, V* e) {
  const D d;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0f);
  const V u3[3] = {ux, uy, uz}, f3[3] = {fx, fy, fz};
  V next[3];
  for (int k = 0; k < 3; ++k) next[k] = hn::Sub(hn::Add(u3[k], u3[k]), f3[k]);
  fx = hn::IfThenElseZero(m, fx), fy = hn::IfThenElseZero(m, fy), fz = hn::IfThenElseZero(m, fz);
  if (hn::AllTrue(d, hn::Or(hn::Not(m), hn::And(in_box(a, fx, fy, fz), in_box(a, next[0], next[1], next[2]))))) {
    at0 = zero, tail = zero, has_tail = hn::FirstN(d, 0); // the common case: nothing to clip
    cf[0] = fx, cf[1] = fy, cf[2] = fz, e[0] = e[1] = e[2] = zero;
    return;
  }
  at0 = hn::IfThenElseZero(m, hn::Sub(one, inside_fraction(a, u3, f3)));
  const V te = inside_fraction(a, u3, next);
  has_tail = hn::And(m, hn::Lt(te, one));
  tail = hn::IfThenElseZero(has_tail, te);
  for (int k = 0; k < 3; ++k) {
    const V step = hn::Sub(u3[k], f3[k]), hi = hn::Set(d, a.hi[k]);
    cf[k] = hn::IfThenElseZero(m, hn::Min(hn::Max(hn::MulAdd(at0, step, f3[k]), zero), hi));
    e[k] = hn::IfThenElseZero(has_tail, hn::Min(hn::Max(hn::MulAdd(tail, step, u3[k]), zero), hi));
  }
}

// The TF bin coordinate of a pre-integrated segment's front end at (fx, fy, fz): the back's,
// `coord`, outside `front_in` or where the value is not finite.
template <VoxelType T> HWY_INLINE V front_coord(const detail::ShadeSpanArgs& a, V fx, V fy, V fz, M front_in, V coord) {
  const D d;
  const Cell cell = cell_at(a, fx, fy, fz);
  V corner[8];
  corners<T>(a, cell, corner);
  const V v = lerp8(corner, cell);
  const V c = hn::MulAdd(hn::Sub(v, hn::Set(d, a.value_min)), hn::Set(d, a.value_scale), hn::Set(d, 0.5f));
  return hn::IfThenElse(hn::And(front_in, hn::IsFinite(v)), c, coord);
}

// The nodes that runs between TF bin coordinates lo ≤ hi read: from lo's bin to the node after
// hi's bin (PreintegratedTf::point, preint_run_mean).
struct NodeRange {
  VI lo, hi;
};
HWY_INLINE NodeRange node_range(const detail::ShadeSpanArgs& a, V lo, V hi) {
  const DI di;
  const VI last_bin = hn::Set(di, a.value_bins - 2);
  return {hn::Min(hn::ConvertTo(di, node_coordinate(lo, a.value_bins)), last_bin),
          hn::Add(hn::Min(hn::ConvertTo(di, node_coordinate(hi, a.value_bins)), last_bin), hn::Set(di, 1))};
}

// Whether nodes lo … hi (elements of `table`, PreintegratedTf::visible) include one with τ > 0.
HWY_INLINE M reads_visible(const std::uint32_t* table, VI lo, VI hi) {
  const DI di;
  const auto* counts = reinterpret_cast<const std::int32_t*>(table); // NOLINT: counts below 2^16
  const VI upto = hn::ShiftRight<16>(hn::GatherIndex(di, counts, hi));
  const VI before = hn::And(hn::GatherIndex(di, counts, lo), hn::Set(di, 0xffff));
  return hn::RebindMask(D(), hn::Gt(upto, before));
}

// The TF bin coordinates of a clipped segment's front cf, middle and tail's end e (where not
// finite: from the back's, `coord`), and the lanes that may be visible: the pieces are linear
// between these, so none is where all lie on one side of the TF's visible range.
template <VoxelType T>
HWY_INLINE M segment_coords(const detail::ShadeSpanArgs& a, M m, V ux, V uy, V uz, const V* cf, const V* e, M has_tail,
                            bool any_tail, V coord, V& coord_f, V& coord_m, V& coord_e) {
  const D d;
  coord_f = front_coord<T>(a, cf[0], cf[1], cf[2], m, coord);
  const V half = hn::Set(d, 0.5f);
  const V mx = hn::Mul(half, hn::Add(ux, cf[0])), my = hn::Mul(half, hn::Add(uy, cf[1])),
          mz = hn::Mul(half, hn::Add(uz, cf[2]));
  coord_m = front_coord<T>(a, mx, my, mz, m, hn::Mul(half, hn::Add(coord_f, coord)));
  coord_e = any_tail ? front_coord<T>(a, e[0], e[1], e[2], has_tail, coord) : coord;
  const V lo = hn::Min(hn::Min(coord_m, coord_e), hn::Min(coord, coord_f));
  const V hi = hn::Max(hn::Max(coord_m, coord_e), hn::Max(coord, coord_f));
  const M in_range = hn::Not(hn::Or(hn::Lt(hi, hn::Set(d, a.visible_lo)), hn::Gt(lo, hn::Set(d, a.visible_hi))));
  const NodeRange nodes = node_range(a, lo, hi);
  const M read = reads_visible(a.preint_visible_any, nodes.lo, nodes.hi);
  return hn::And(in_range, hn::Or(read, hn::Or(hn::IsNaN(lo), hn::IsNaN(hi)))); // a NaN coordinate passes
}

// A 2D TF's pre-integrated segments with their gradients, waiting for the tables: about two in
// three that reach the gradients read only nodes transparent in their rows, so the rest are
// compacted before the table reads. Per lane: SegmentIn's fields, the gradient magnitudes and
// vectors at the clipped front, halfway and the back.
struct SegmentQueue {
  static constexpr int k_capacity = 2 * HWY_MAX_BYTES / sizeof(float), k_fields = 7 + 3 + 9;
  HWY_ALIGN std::int32_t index[k_capacity];
  HWY_ALIGN float field[k_fields][k_capacity];
  int size = 0;
};

// The gradient magnitude or component at piece k's centre (the tail, k = k_preint_pieces: the
// back's), piecewise linear through its values at the front, halfway and the back.
HWY_INLINE V piece_value(const V* at3, int k) {
  constexpr int pieces = k_preint_pieces;
  const float h = k < pieces ? 2.0f * (static_cast<float>(k) + 0.5f) / pieces : 2.0f;
  const int i = h < 1.0f ? 0 : 1;
  return lerp(at3[i], at3[i + 1], hn::Set(D(), h - static_cast<float>(i)));
}

// SampleShader::light_pieces for the first `count` queued segments: each piece at the gradient
// magnitude at its centre and (Phong) lit with the gradient there; writes their samples.
HWY_INLINE void light_segments(const Shading& sh, const SegmentQueue& q, int count, int* visible) {
  const D d;
  const detail::ShadeSpanArgs& a = sh.a;
  constexpr int pieces = k_preint_pieces;
  const QueueLanes l = queue_lanes(sh, q.index, count);
  const auto load = [&](int f) { return hn::IfThenElseZero(l.m, hn::Load(d, q.field[f])); };
  const SegmentIn in{load(0), load(1), load(2), load(3), load(4), load(5), load(6)};
  const V len[3] = {load(7), load(8), load(9)};
  V gv[3][3];
  for (int p = 0; p < 3; ++p)
    for (int k = 0; k < 3; ++k) gv[k][p] = load(10 + 3 * p + k);
  V grad_len[pieces + 1], lit[2 * (pieces + 1)];
  V lx = hn::Zero(d), ly = lx, lz = lx, light_len = lx;
  if (a.phong) light_direction(sh, l.index, lx, ly, lz, light_len);
  for (int k = 0; k <= pieces; ++k) {
    grad_len[k] = piece_value(len, k);
    if (!a.phong) continue;
    const V gx = piece_value(gv[0], k), gy = piece_value(gv[1], k), gz = piece_value(gv[2], k);
    const V glen = hn::Sqrt(hn::MulAdd(gx, gx, hn::MulAdd(gy, gy, hn::Mul(gz, gz))));
    phong_factors(sh, gx, gy, gz, glen, lx, ly, lz, light_len, lit[2 * k], lit[2 * k + 1]);
  }
  V r, g, b, alpha, centroid;
  integrate(a, l.m, in, grad_len, a.phong ? lit : nullptr, r, g, b, alpha, centroid);
  const V zero = hn::Zero(d);
  const M m = hn::And(l.m, hn::Gt(alpha, zero));
  if (!hn::AllFalse(d, m)) light(sh, l.index, m, r, g, b, alpha, zero, zero, zero, zero, count, q.index, visible, true);
}

// A 2D TF's pre-integrated segments, lanes `lanes` (SampleShader::light_pieces): the gradients at
// the clipped front, halfway and the back; the segments whose pieces read a node with τ > 0 in
// their gradient rows go on to q (light_segments finishes them; the others are zero already).
template <VoxelType T>
HWY_INLINE void queue_2d(const Shading& sh, M lanes, VI index, const SegmentIn& in, const V* step, const V* back,
                         SegmentQueue& q, int* visible) {
  const D d;
  const detail::ShadeSpanArgs& a = sh.a;
  constexpr int pieces = k_preint_pieces;
  V front[3], mid[3];
  for (int k = 0; k < 3; ++k) {
    front[k] =
        hn::Min(hn::Max(hn::MulAdd(in.at0, step[k], hn::Sub(back[k], step[k])), hn::Zero(d)), hn::Set(d, a.hi[k]));
    mid[k] = hn::Mul(hn::Set(d, 0.5f), hn::Add(front[k], back[k]));
  }
  V gv[3][3], len[3];
  world_gradient<T>(a, cell_at(a, front[0], front[1], front[2]), lanes, gv[0][0], gv[0][1], gv[0][2], len[0]);
  world_gradient<T>(a, cell_at(a, mid[0], mid[1], mid[2]), lanes, gv[1][0], gv[1][1], gv[1][2], len[1]);
  world_gradient<T>(a, cell_at(a, back[0], back[1], back[2]), lanes, gv[2][0], gv[2][1], gv[2][2], len[2]);
  // the nodes any piece reads (integrate: the tail's end only where there is a tail)
  const M has_tail = hn::Gt(in.tail, hn::Zero(d));
  const V ce = hn::IfThenElse(has_tail, in.coord_e, in.coord_b);
  const V lo = hn::Min(hn::Min(in.coord_f, in.coord_m), hn::Min(in.coord_b, ce));
  const V hi = hn::Max(hn::Max(in.coord_f, in.coord_m), hn::Max(in.coord_b, ce));
  const NodeRange nodes = node_range(a, lo, hi);
  M m = hn::Or(hn::IsNaN(lo), hn::IsNaN(hi));
  for (int k = 0; k <= pieces; ++k) {
    const Rows rows = rows_of(a, lanes, piece_value(len, k));
    const M row_read =
        hn::Or(reads_visible(a.preint_visible, hn::Add(rows.row0, nodes.lo), hn::Add(rows.row0, nodes.hi)),
               reads_visible(a.preint_visible, hn::Add(rows.row1, nodes.lo), hn::Add(rows.row1, nodes.hi)));
    m = hn::Or(m, k < pieces ? row_read : hn::And(has_tail, row_read));
  }
  m = hn::And(lanes, m);
  if (hn::AllFalse(d, m)) return;
  const DI di;
  hn::StoreU(hn::Compress(index, hn::RebindMask(di, m)), di, q.index + q.size);
  const V fields[SegmentQueue::k_fields] = {
      in.coord_f, in.coord_m, in.coord_b, in.coord_e, in.at0,   in.tail,  in.ratio, len[0],   len[1],  len[2],
      gv[0][0],   gv[0][1],   gv[0][2],   gv[1][0],   gv[1][1], gv[1][2], gv[2][0], gv[2][1], gv[2][2]};
  for (int f = 0; f < SegmentQueue::k_fields; ++f) hn::StoreU(hn::Compress(fields[f], m), d, q.field[f] + q.size);
  q.size += static_cast<int>(hn::CountTrue(d, m));
  const int lanes_n = static_cast<int>(hn::Lanes(d));
  if (q.size < lanes_n) return;
  light_segments(sh, q, lanes_n, visible);
  q.size -= lanes_n;
  hn::Store(hn::LoadU(di, q.index + lanes_n), di, q.index);
  for (float* f : q.field) hn::Store(hn::LoadU(d, f + lanes_n), d, f);
}

} // namespace preint_stage
} // namespace focal::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif // toggled guard

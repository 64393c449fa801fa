// shade_span: SampleShader::shade_lazy for a run of pixels, as one Highway kernel compiled
// for each x86 target (foreach_target re-includes this file once per target) and
// dispatched at run time. Same steps and order as SampleShader (DESIGN §2); every lane
// whose sample is known to be zero is masked off, and a batch stops as soon as all are.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "focal/backends/cpu/shade_span.cpp" // NOLINT
#include <hwy/foreach_target.h>                                // IWYU pragma: keep

#include <algorithm>
#include <cmath>

#include <hwy/contrib/math/math-inl.h>
#include <hwy/highway.h>

#include <focal/backends/cpu/shade_span.h>

HWY_BEFORE_NAMESPACE();
namespace focal::cpu::HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
using D = hn::ScalableTag<float>;
using DI = hn::RebindToSigned<D>;
using V = hn::Vec<D>;
using VI = hn::Vec<DI>;
using M = hn::Mask<D>;

// One axis of a trilinear fetch (trilinear_axis): c must lie in [0, n − 1].
HWY_INLINE void axis(V c, int n, VI& i0, VI& i1, V& f) {
  const D d;
  const DI di;
  const VI last = hn::Set(di, n - 1);
  i0 = hn::Min(hn::ConvertTo(di, c), last);
  i1 = hn::Min(hn::Add(i0, hn::Set(di, 1)), last);
  f = hn::Sub(c, hn::ConvertTo(d, i0));
}

HWY_INLINE V lerp(V a, V b, V t) { return hn::MulAdd(t, hn::Sub(b, a), a); }

// The 8 corners (voxel offsets) and weights of trilinear fetches at u.
struct Cell {
  VI r[8];             // x0y0z0 x1y0z0 x0y1z0 x1y1z0 x0y0z1 x1y0z1 x0y1z1 x1y1z1
  VI x0, y0, z0;       // the first voxel on each axis
  VI x1, ys[2], zs[2]; // the second x voxel; the two rows (·sy) and planes (·sz)
  V fx, fy, fz;
  M x_clamped; // x1 == x0 (the last voxel of a row)
};

HWY_INLINE Cell cell_at(const detail::ShadeSpanArgs& a, V ux, V uy, V uz) {
  const DI di;
  VI y1, z1;
  Cell c;
  axis(ux, a.nx, c.x0, c.x1, c.fx);
  axis(uy, a.ny, c.y0, y1, c.fy);
  axis(uz, a.nz, c.z0, z1, c.fz);
  const VI sy = hn::Set(di, a.sy), sz = hn::Set(di, a.sz);
  c.ys[0] = hn::Mul(c.y0, sy), c.ys[1] = hn::Mul(y1, sy), c.zs[0] = hn::Mul(c.z0, sz), c.zs[1] = hn::Mul(z1, sz);
  for (int i = 0; i < 8; ++i) c.r[i] = hn::Add(hn::Add(c.ys[(i >> 1) & 1], c.zs[i >> 2]), (i & 1) ? c.x1 : c.x0);
  c.x_clamped = hn::RebindMask(D(), hn::Eq(c.x1, c.x0));
  return c;
}

HWY_INLINE V lerp8(const V* p, const Cell& c) {
  const V c00 = lerp(p[0], p[1], c.fx), c10 = lerp(p[2], p[3], c.fx);
  const V c01 = lerp(p[4], p[5], c.fx), c11 = lerp(p[6], p[7], c.fx);
  return lerp(lerp(c00, c10, c.fy), lerp(c01, c11, c.fy), c.fz);
}

// Voxels r in data units, whatever their stored type: 8- and 16-bit voxels are fetched as
// 32-bit words at their byte offset (the buffer is padded) and masked or sign-extended.
template <VoxelType T> HWY_INLINE V fetch(const detail::ShadeSpanArgs& a, VI r) {
  const D d;
  const DI di;
  V v;
  if constexpr (T == VoxelType::float32) {
    v = hn::GatherIndex(d, reinterpret_cast<const float*>(a.voxels), r);
  } else {
    const auto* words = reinterpret_cast<const std::int32_t*>(a.voxels);
    if constexpr (T == VoxelType::uint8)
      v = hn::ConvertTo(d, hn::And(hn::GatherOffset(di, words, r), hn::Set(di, 0xFF)));
    else if constexpr (T == VoxelType::int8)
      v = hn::ConvertTo(d, hn::ShiftRight<24>(hn::ShiftLeft<24>(hn::GatherOffset(di, words, r))));
    else if constexpr (T == VoxelType::uint16)
      v = hn::ConvertTo(d, hn::And(hn::GatherOffset(di, words, hn::Add(r, r)), hn::Set(di, 0xFFFF)));
    else
      v = hn::ConvertTo(d, hn::ShiftRight<16>(hn::ShiftLeft<16>(hn::GatherOffset(di, words, hn::Add(r, r)))));
  }
  return hn::MulAdd(v, hn::Set(d, a.voxel_scale), hn::Set(d, a.voxel_offset));
}

// Voxels x0 and x0 + 1 of the 8- or 16-bit word w holding both (the first in the low bits), in
// data units; where x0 + 1 is past the row (`clamped`) both are voxel x0.
template <VoxelType T> HWY_INLINE void split_pair(const detail::ShadeSpanArgs& a, VI w, M clamped, V& v0, V& v1) {
  const D d;
  const DI di;
  VI lo, hi;
  if constexpr (T == VoxelType::uint8) {
    lo = hn::And(w, hn::Set(di, 0xFF)), hi = hn::And(hn::ShiftRight<8>(w), hn::Set(di, 0xFF));
  } else if constexpr (T == VoxelType::int8) {
    lo = hn::ShiftRight<24>(hn::ShiftLeft<24>(w)), hi = hn::ShiftRight<24>(hn::ShiftLeft<16>(w));
  } else if constexpr (T == VoxelType::uint16) {
    lo = hn::And(w, hn::Set(di, 0xFFFF)), hi = hn::And(hn::ShiftRight<16>(w), hn::Set(di, 0xFFFF));
  } else {
    lo = hn::ShiftRight<16>(hn::ShiftLeft<16>(w)), hi = hn::ShiftRight<16>(w);
  }
  const V scale = hn::Set(d, a.voxel_scale), offset = hn::Set(d, a.voxel_offset);
  v0 = hn::MulAdd(hn::ConvertTo(d, lo), scale, offset);
  v1 = hn::IfThenElse(clamped, v0, hn::MulAdd(hn::ConvertTo(d, hi), scale, offset));
}

// Voxels (x, y, z) and (x + 1, y, z) at offsets r0 and r1 = r0 + 1, in data units; where
// x + 1 is past the row (`clamped`, r1 = r0) both are voxel r0. 8- and 16-bit voxels come from
// one 32-bit word holding both, so a pair costs one gather instead of two.
template <VoxelType T>
HWY_INLINE void fetch_pair(const detail::ShadeSpanArgs& a, VI r0, VI r1, M clamped, V& v0, V& v1) {
  if constexpr (T == VoxelType::float32) {
    v0 = fetch<T>(a, r0), v1 = fetch<T>(a, r1);
  } else {
    const DI di;
    const auto* words = reinterpret_cast<const std::int32_t*>(a.voxels);
    constexpr bool bytes = T == VoxelType::uint8 || T == VoxelType::int8;
    split_pair<T>(a, hn::GatherOffset(di, words, bytes ? r0 : hn::Add(r0, r0)), clamped, v0, v1);
  }
}

// Trilinear interpolation of the packed precomputed gradients (GradientField): one 32-bit
// word per corner holds the three 10-bit components.
HWY_INLINE void precomputed_gradient(const detail::ShadeSpanArgs& a, const Cell& c, V& gx, V& gy, V& gz) {
  const D d;
  const DI di;
  V x[8], y[8], z[8];
  for (int i = 0; i < 8; ++i) {
    const VI w = hn::GatherIndex(di, a.gradients, c.r[i]);
    x[i] = hn::ConvertTo(d, hn::ShiftRight<22>(hn::ShiftLeft<22>(w)));
    y[i] = hn::ConvertTo(d, hn::ShiftRight<22>(hn::ShiftLeft<12>(w)));
    z[i] = hn::ConvertTo(d, hn::ShiftRight<22>(hn::ShiftLeft<2>(w)));
  }
  gx = hn::Mul(lerp8(x, c), hn::Set(d, a.gradient_step[0]));
  gy = hn::Mul(lerp8(y, c), hn::Set(d, a.gradient_step[1]));
  gz = hn::Mul(lerp8(z, c), hn::Set(d, a.gradient_step[2]));
}

template <VoxelType T> HWY_INLINE void corners(const detail::ShadeSpanArgs& a, const Cell& c, V* p) {
  for (int i = 0; i < 8; i += 2) fetch_pair<T>(a, c.r[i], c.r[i + 1], c.x_clamped, p[i], p[i + 1]);
}

// A batch of 8- or 16-bit voxels whose lanes share their cell's rows — the slice row runs
// along the volume's x axis, as in the axis-aligned views — and whose voxels lie within a
// few bytes of each other: each row's voxels then come from one 16-byte load at byte `base`
// of the row (8-bit; two overlapping loads, at base and base + 12, for 16-bit voxels) and a
// byte shuffle instead of a gather. The shuffles put voxels x0 and x0 + 1 in each 32-bit
// lane, as fetch_pair's gathered word (`pairs` from the first load, `pairs_b` from the
// second), and for 8-bit voxels `quads` the voxels x0 − 1 … x0 + 2 from max(x0 − 1, 0), as
// corners_and_x_neighbours' gathered word.
struct RowRun {
  bool ok = false;
  int base = 0;
  VI pairs, pairs_b, quads;
};

// The RowRun of the lanes `all_lanes` (it is ok only if that is every lane); with_quads: the
// x neighbours too (the gradient on the fly).
template <VoxelType T>
HWY_INLINE RowRun row_run(const detail::ShadeSpanArgs& a, const Cell& c, M all_lanes, bool with_quads) {
  RowRun run;
#if HWY_TARGET != HWY_SCALAR // one lane: no 16-byte shuffle
  if constexpr (T != VoxelType::float32) {
    const D d;
    const DI di;
    if (!a.row_runs || !hn::AllTrue(d, all_lanes)) return run;
    const VI row = hn::Add(c.ys[0], c.zs[0]);
    // byte k of a lane's word is byte b0 + k of a load; 0x80 selects zero
    const auto word = [&](VI b0, int bytes) {
      VI w = b0;
      for (int k = 1; k < 4; ++k)
        w = hn::Or(w, hn::ShiftLeftSame(k < bytes ? hn::Add(b0, hn::Set(di, k)) : hn::Set(di, 0x80), 8 * k));
      return w;
    };
    const auto in_run = [&](VI i, int last) { // every lane in one row, its first byte in [0, last]
      return hn::AllTrue(di, hn::And(hn::Eq(row, hn::Set(di, hn::GetLane(row))),
                                     hn::And(hn::Gt(i, hn::Set(di, -1)), hn::Lt(i, hn::Set(di, last + 1)))));
    };
    if constexpr (T == VoxelType::uint8 || T == VoxelType::int8) {
      // the first byte each lane reads and how many after it (x0, x0 + 1 or x0 − 1 … x0 + 2)
      const VI first = with_quads ? hn::Max(hn::Sub(c.x0, hn::Set(di, 1)), hn::Zero(di)) : c.x0;
      const int span = with_quads ? 3 : 1;
      const int lane0 = hn::GetLane(first);
      run.base = a.du[0] >= 0.0f ? lane0 : lane0 - (15 - span); // x runs up or down the lanes
      const VI i = hn::Sub(first, hn::Set(di, run.base));
      run.ok = run.base >= 0 && in_run(i, 15 - span);
      run.pairs = word(hn::Sub(c.x0, hn::Set(di, run.base)), 2);
      if (with_quads) run.quads = word(i, 4);
    } else {
      // a pair is 4 bytes at 2·x0: from the first load where it starts at byte ≤ 12, else
      // from the second (which starts 12 bytes later), so its first byte lies in [0, 24]
      const int lane0 = hn::GetLane(c.x0);
      const int base = a.du[0] >= 0.0f ? lane0 : lane0 - 12;
      const VI i = hn::ShiftLeft<1>(hn::Sub(c.x0, hn::Set(di, base)));
      run.base = 2 * base;
      run.ok = base >= 0 && in_run(i, 24);
      const auto first_load = hn::Lt(i, hn::Set(di, 13));
      const VI none = hn::Set(di, static_cast<std::int32_t>(0x80808080U));
      run.pairs = hn::IfThenElse(first_load, word(i, 4), none);
      run.pairs_b = hn::IfThenElse(first_load, none, word(hn::Sub(i, hn::Set(di, 12)), 4));
    }
  }
#endif
  (void)a, (void)c, (void)all_lanes, (void)with_quads;
  return run;
}

// The word of each lane's pair (or 8-bit quad) in the row that starts at voxel offset `row`
// (RowRun): `shuffle` picks from the first load, `shuffle_b` (16-bit pairs) from the second.
template <VoxelType T>
HWY_INLINE VI run_word(const detail::ShadeSpanArgs& a, const RowRun& run, int row, VI shuffle, VI shuffle_b) {
#if HWY_TARGET == HWY_SCALAR
  (void)a, (void)run, (void)row, (void)shuffle_b;
  return shuffle; // never called: row_run is never ok
#else
  const hn::Repartition<std::uint8_t, DI> du8;
  const DI di;
  constexpr bool bytes = T == VoxelType::uint8 || T == VoxelType::int8;
  const auto* p = reinterpret_cast<const std::uint8_t*>(a.voxels) + (bytes ? row : 2 * row) + run.base;
  const auto lookup = [&](const std::uint8_t* q, VI s) {
    return hn::BitCast(di, hn::TableLookupBytesOr0(hn::LoadDup128(du8, q), hn::BitCast(du8, s)));
  };
  if constexpr (bytes) {
    (void)shuffle_b;
    return lookup(p, shuffle);
  } else {
    return hn::Or(lookup(p, shuffle), lookup(p + 12, shuffle_b));
  }
#endif
}

// Voxels x0 and x0 + 1 of the row at voxel offset `row` for every lane of a RowRun.
template <VoxelType T>
HWY_INLINE void run_pair(const detail::ShadeSpanArgs& a, const Cell& c, const RowRun& run, int row, V& v0, V& v1) {
  split_pair<T>(a, run_word<T>(a, run, row, run.pairs, run.pairs_b), c.x_clamped, v0, v1);
}

template <VoxelType T>
HWY_INLINE void corners_of_run(const detail::ShadeSpanArgs& a, const Cell& c, const RowRun& run, V* p) {
  for (int r = 0; r < 4; ++r)
    run_pair<T>(a, c, run, hn::GetLane(c.ys[r & 1]) + hn::GetLane(c.zs[r >> 1]), p[2 * r], p[2 * r + 1]);
}

// The corners p and, per row of the cell (y0z0 y1z0 y0z1 y1z1), the voxels x0 − 1 and x0 + 2
// (clamped to the row) that the x central difference reads.
template <VoxelType T>
HWY_INLINE void corners_and_x_neighbours(const detail::ShadeSpanArgs& a, const Cell& c, const RowRun& run, V* p,
                                         V* minus, V* plus) {
  const D d;
  const DI di;
  const VI xm = hn::Max(hn::Sub(c.x0, hn::Set(di, 1)), hn::Zero(di));
  const M xp_clamped = hn::RebindMask(d, hn::Gt(hn::Add(c.x0, hn::Set(di, 2)), hn::Set(di, a.nx - 1)));
  if constexpr (T == VoxelType::uint8 || T == VoxelType::int8) {
    // one 32-bit word from x0 − 1 (x0 at the row's start) holds all four voxels
    const auto* words = reinterpret_cast<const std::int32_t*>(a.voxels);
    const VI shift = hn::ShiftLeft<3>(hn::Sub(c.x0, xm)); // x0's byte: 0 or 8 bits
    const V scale = hn::Set(d, a.voxel_scale), offset = hn::Set(d, a.voxel_offset);
    for (int r = 0; r < 4; ++r) {
      const VI row = hn::Add(c.ys[r & 1], c.zs[r >> 1]);
      const VI w = run.ok ? run_word<T>(a, run, hn::GetLane(row), run.quads, run.quads)
                          : hn::GatherOffset(di, words, hn::Add(row, xm));
      const auto voxel = [&](VI bits) {
        const VI byte = hn::ShiftRight<24>(hn::ShiftLeft<24>(hn::operator>>(w, bits)));
        return hn::MulAdd(hn::ConvertTo(d, T == VoxelType::uint8 ? hn::And(byte, hn::Set(di, 0xFF)) : byte), scale,
                          offset);
      };
      minus[r] = voxel(hn::Zero(di));
      p[2 * r] = voxel(shift);
      p[2 * r + 1] = hn::IfThenElse(c.x_clamped, p[2 * r], voxel(hn::Add(shift, hn::Set(di, 8))));
      plus[r] = hn::IfThenElse(xp_clamped, p[2 * r + 1], voxel(hn::Add(shift, hn::Set(di, 16))));
    }
  } else {
    if (run.ok) {
      corners_of_run<T>(a, c, run, p);
    } else {
      corners<T>(a, c, p);
    }
    const VI xp = hn::Min(hn::Add(c.x0, hn::Set(di, 2)), hn::Set(di, a.nx - 1));
    for (int r = 0; r < 4; ++r) {
      const VI row = hn::Add(c.ys[r & 1], c.zs[r >> 1]);
      minus[r] = fetch<T>(a, hn::Add(row, xm)), plus[r] = fetch<T>(a, hn::Add(row, xp));
    }
  }
}

// Central differences of trilinear values at u ± one voxel per axis, neighbours clamped to
// the box (VolumeSampler::gradient), from the cell's corners `p`, the x neighbours of its
// rows (corners_and_x_neighbours) and 16 more voxels instead of 48: at u + e_x the trilinear
// fetch reads voxels x0+1, x0+2 with the same weights, and x0+1 is a corner already
// (clamping the indices to the box is clamping the position).
template <VoxelType T>
HWY_INLINE void gradient_on_the_fly(const detail::ShadeSpanArgs& a, const Cell& c, const RowRun& run, const V* p,
                                    const V* minus, const V* plus, V& gx, V& gy, V& gz) {
  const D d;
  const DI di;
  const VI zero = hn::Zero(di), one = hn::Set(di, 1), two = hn::Set(di, 2);
  const auto below = [&](VI i0) { return hn::Max(hn::Sub(i0, one), zero); };
  const auto above = [&](VI i0, int n) { return hn::Min(hn::Add(i0, two), hn::Set(di, n - 1)); };
  const VI ym = hn::Mul(below(c.y0), hn::Set(di, a.sy)), yp = hn::Mul(above(c.y0, a.ny), hn::Set(di, a.sy));
  const VI zm = hn::Mul(below(c.z0), hn::Set(di, a.sz)), zp = hn::Mul(above(c.z0, a.nz), hn::Set(di, a.sz));
  V row[4], minus_x[4], plus_x[4]; // rows y0z0 y1z0 y0z1 y1z1, lerped along x
  for (int r = 0; r < 4; ++r) {
    row[r] = lerp(p[2 * r], p[2 * r + 1], c.fx);
    minus_x[r] = lerp(minus[r], p[2 * r], c.fx);
    plus_x[r] = lerp(p[2 * r + 1], plus[r], c.fx);
  }
  const auto yz = [&](const V* rows) { return lerp(lerp(rows[0], rows[1], c.fy), lerp(rows[2], rows[3], c.fy), c.fz); };
  gx = hn::Mul(hn::Sub(yz(plus_x), yz(minus_x)), hn::Set(d, a.inv_2h[0]));
  V below_y[2], above_y[2]; // rows y0−1 and y0+2 in planes z0, z1, lerped along x
  // voxels x0 and x1 of the row at offset y + z (one gather for 8- and 16-bit voxels)
  const auto row_pair = [&](VI y, VI z) {
    const VI offset = hn::Add(y, z);
    V v0, v1;
    if (run.ok) {
      run_pair<T>(a, c, run, hn::GetLane(offset), v0, v1);
    } else {
      fetch_pair<T>(a, hn::Add(offset, c.x0), hn::Add(offset, c.x1), c.x_clamped, v0, v1);
    }
    return lerp(v0, v1, c.fx);
  };
  for (int k = 0; k < 2; ++k) below_y[k] = row_pair(ym, c.zs[k]), above_y[k] = row_pair(yp, c.zs[k]);
  const V plus_y = lerp(lerp(row[1], above_y[0], c.fy), lerp(row[3], above_y[1], c.fy), c.fz);
  const V minus_y = lerp(lerp(below_y[0], row[0], c.fy), lerp(below_y[1], row[2], c.fy), c.fz);
  gy = hn::Mul(hn::Sub(plus_y, minus_y), hn::Set(d, a.inv_2h[1]));
  const auto plane = [&](VI z) { // planes z0−1 and z0+2, bilinear in x, y
    return lerp(row_pair(c.ys[0], z), row_pair(c.ys[1], z), c.fy);
  };
  const V plus_z = lerp(lerp(row[2], row[3], c.fy), plane(zp), c.fz);
  const V minus_z = lerp(plane(zm), lerp(row[0], row[1], c.fy), c.fz);
  gz = hn::Mul(hn::Sub(plus_z, minus_z), hn::Set(d, a.inv_2h[2]));
}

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
    const V xf = hn::ConvertTo(d, hn::Add(index, hn::Set(di, a.x0)));
    const M has_normal = hn::Gt(grad_len, hn::Set(d, a.min_gradient));
    const V lx = hn::MulAdd(xf, hn::Set(d, a.ddir[0]), hn::Set(d, a.dir0[0]));
    const V ly = hn::MulAdd(xf, hn::Set(d, a.ddir[1]), hn::Set(d, a.dir0[1]));
    const V lz = hn::MulAdd(xf, hn::Set(d, a.ddir[2]), hn::Set(d, a.dir0[2]));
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
    const V xf = hn::ConvertTo(d, hn::Add(iota, hn::Set(di, a.x0 + i)));
    V ux = hn::MulAdd(xf, hn::Set(d, a.du[0]), hn::Set(d, a.u0[0]));
    V uy = hn::MulAdd(xf, hn::Set(d, a.du[1]), hn::Set(d, a.u0[1]));
    V uz = hn::MulAdd(xf, hn::Set(d, a.du[2]), hn::Set(d, a.u0[2]));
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
  switch (a.voxel_type) {
  case VoxelType::uint8:
    return shade_span_typed<VoxelType::uint8>(a, count, seg, skip_values, skip_stride, skip_threshold, out, visible);
  case VoxelType::int8:
    return shade_span_typed<VoxelType::int8>(a, count, seg, skip_values, skip_stride, skip_threshold, out, visible);
  case VoxelType::uint16:
    return shade_span_typed<VoxelType::uint16>(a, count, seg, skip_values, skip_stride, skip_threshold, out, visible);
  case VoxelType::int16:
    return shade_span_typed<VoxelType::int16>(a, count, seg, skip_values, skip_stride, skip_threshold, out, visible);
  default:
    return shade_span_typed<VoxelType::float32>(a, count, seg, skip_values, skip_stride, skip_threshold, out, visible);
  }
}

} // namespace
} // namespace focal::cpu::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <focal/core/simd.h>

namespace focal::cpu {

HWY_EXPORT(shade_span_simd);

VisibleRange shade_span(const SampleShader& shader, const RowWalk& walk, int x0, int x1, const float* seg,
                        SkipTest skip, glm::vec4* out) {
  if (x1 <= x0) return {};
  const VolumeSampler& sampler = shader.sampler();
  const glm::ivec3 dims = sampler.dims();
  // gather indices and byte offsets are 32-bit: voxels × max(3 gradient floats, voxel bytes)
  const bool fits_32_bits = static_cast<double>(dims.x) * dims.y * dims.z * 4.0 < 2147483647.0;
  if (!simd_enabled() || !fits_32_bits) {
    VisibleRange visible{x1, x0};
    for (int x = x0; x < x1; ++x) {
      const int i = x - x0;
      if (skip.values != nullptr && skip.values[static_cast<std::ptrdiff_t>(skip.stride) * i] >= skip.threshold) {
        out[i] = glm::vec4(0.0f);
        continue;
      }
      out[i] = shader.shade_lazy(
          walk.index(x), [&] { return walk.to_eye(x); }, seg[i]);
      if (out[i].a > 0.0f) visible.lo = std::min(visible.lo, x), visible.hi = x + 1;
    }
    return visible.empty() ? VisibleRange{} : visible;
  }
  detail::ShadeSpanArgs a{};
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
      a.to_world[row * 3 + col] = static_cast<float>(shader.gradient_to_world()[col][row]);
  a.min_gradient = shader.min_gradient(), a.inv_reference_length = shader.inv_reference_length();
  a.phong = shader.phong();
  const ShadingSettings& s = shader.shading();
  a.ambient = s.ambient, a.diffuse = s.diffuse, a.specular = s.specular, a.shininess = s.shininess;
  a.x0 = x0;
  for (int k = 0; k < 3; ++k)
    a.u0[k] = walk.u0[k], a.du[k] = walk.du[k], a.dir0[k] = walk.dir0[k], a.ddir[k] = walk.ddir[k];
  // a batch of 16 pixels moves less than a voxel across rows and its voxels fit the loads
  // along them (14 voxels of 8 bits, 12 of 16): most batches lie in one row (otherwise the
  // test per batch costs more than it finds)
  const bool bytes = a.voxel_type == VoxelType::uint8 || a.voxel_type == VoxelType::int8;
  const float fits = bytes ? 0.95f : (a.voxel_type == VoxelType::float32 ? 0.0f : 0.8f);
  a.row_runs = std::abs(walk.du.x) < fits && 16.0f * std::max(std::abs(walk.du.y), std::abs(walk.du.z)) < 1.0f;
  int visible[2];
  HWY_DYNAMIC_DISPATCH(shade_span_simd)(a, x1 - x0, seg, skip.values, skip.stride, skip.threshold, &out->x, visible);
  return visible[0] < visible[1] ? VisibleRange{x0 + visible[0], x0 + visible[1]} : VisibleRange{};
}

} // namespace focal::cpu
#endif

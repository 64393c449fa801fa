// The voxel side of the shading kernel (shade_span.cpp), per Highway target: trilinear
// cells, voxel fetches for every stored type (gathers of 32-bit words holding two or four
// 8/16-bit voxels, or RowRun's loads and byte shuffles where a batch lies in one voxel row),
// and the gradient, on the fly or from the packed precomputed field. Included once per
// target by shade_span.cpp (foreach_target), hence the toggled guard instead of #pragma once.
#if defined(FOCAL_BACKENDS_CPU_VOXEL_FETCH_INL_H_) == defined(HWY_TARGET_TOGGLE) // NOLINT
#ifdef FOCAL_BACKENDS_CPU_VOXEL_FETCH_INL_H_
#undef FOCAL_BACKENDS_CPU_VOXEL_FETCH_INL_H_
#else
#define FOCAL_BACKENDS_CPU_VOXEL_FETCH_INL_H_
#endif

#include <cstddef>
#include <cstdint>

#include <hwy/highway.h>

#include <focal/kernels/shade_span.h>

HWY_BEFORE_NAMESPACE();
namespace focal::HWY_NAMESPACE {
namespace voxel_fetch {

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

// The word that `shuffle` picks for each lane (RowRun) from the 16 bytes at byte `offset` of
// the voxels.
HWY_INLINE VI run_lookup(const detail::ShadeSpanArgs& a, std::ptrdiff_t offset, VI shuffle) {
#if HWY_TARGET == HWY_SCALAR
  (void)a, (void)offset;
  return shuffle; // never called: row_run is never ok
#else
  const hn::Repartition<std::uint8_t, DI> du8;
  const auto* p = reinterpret_cast<const std::uint8_t*>(a.voxels) + offset;
  return hn::BitCast(DI(), hn::TableLookupBytesOr0(hn::LoadDup128(du8, p), hn::BitCast(du8, shuffle)));
#endif
}

// Voxels x0 and x0 + 1 of the row at voxel offset `row` for every lane of a RowRun.
template <VoxelType T>
HWY_INLINE void run_pair(const detail::ShadeSpanArgs& a, const Cell& c, const RowRun& run, int row, V& v0, V& v1) {
  VI w;
  if constexpr (T == VoxelType::uint8 || T == VoxelType::int8) {
    w = run_lookup(a, std::ptrdiff_t{row} + run.base, run.pairs);
  } else {
    const std::ptrdiff_t offset = 2 * std::ptrdiff_t{row} + run.base;
    w = hn::Or(run_lookup(a, offset, run.pairs), run_lookup(a, offset + 12, run.pairs_b));
  }
  split_pair<T>(a, w, c.x_clamped, v0, v1);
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
      const VI w = run.ok ? run_lookup(a, std::ptrdiff_t{hn::GetLane(row)} + run.base, run.quads)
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

} // namespace voxel_fetch
} // namespace focal::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif // toggled guard

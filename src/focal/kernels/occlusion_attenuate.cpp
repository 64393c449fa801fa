// The occlusion factor's row kernel: the texel columns' factors in plain code, the samples in a
// Highway kernel (foreach_target re-includes this file) that reads each vector of samples
// deinterleaved, R, G, B and A a vector each, and the scalar code for the tail.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "focal/kernels/occlusion_attenuate.cpp" // NOLINT
#include <hwy/foreach_target.h>                                    // IWYU pragma: keep

#include <hwy/highway.h>

#include <focal/kernels/occlusion_attenuate.h>

HWY_BEFORE_NAMESPACE();
namespace focal::HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;

// Samples [0, count) of pixels x0 … scaled by the factors of texel columns column[c − c0]
// (direct: one texel per pixel, so pixel x's factor is column x's); returns the samples done.
int attenuate_simd(float* rgba, int x0, int count, const float* column, int c0, int last, float origin, float inv,
                   bool direct) {
#if HWY_TARGET == HWY_SCALAR
  (void)rgba, (void)x0, (void)count, (void)column, (void)c0, (void)last, (void)origin, (void)inv, (void)direct;
  return 0;
#else
  using D = hn::ScalableTag<float>;
  using DI = hn::RebindToSigned<D>;
  using V = hn::Vec<D>;
  const D d;
  const DI di;
  const int n = static_cast<int>(hn::Lanes(d));
  const V zero = hn::Zero(d), vinv = hn::Set(d, inv), vlast = hn::Set(d, static_cast<float>(last));
  const V lanes = hn::Iota(d, 0.0f);
  const auto vc0 = hn::Set(di, c0), vlast_i = hn::Set(di, last);
  int done = 0;
  for (; done + n <= count; done += n) {
    float* p = rgba + 4 * static_cast<std::ptrdiff_t>(done);
    V r, g, b, a;
    hn::LoadInterleaved4(d, p, r, g, b, a);
    if (hn::AllFalse(d, hn::Gt(a, zero))) continue;
    const int x = x0 + done;
    V f;
    if (direct) {
      f = hn::LoadU(d, column + (x - c0));
    } else {
      const V px = hn::Add(lanes, hn::Set(d, static_cast<float>(x)));
      const V tx = hn::Min(hn::Max(hn::Mul(hn::Sub(px, hn::Set(d, origin)), vinv), zero), vlast);
      const auto xa = hn::Min(hn::ConvertTo(di, tx), vlast_i);
      const auto xb = hn::Min(hn::Add(xa, hn::Set(di, 1)), vlast_i);
      const V fa = hn::GatherIndex(d, column, hn::Sub(xa, vc0));
      const V fb = hn::GatherIndex(d, column, hn::Sub(xb, vc0));
      f = hn::MulAdd(hn::Sub(tx, hn::ConvertTo(d, xa)), hn::Sub(fb, fa), fa);
    }
    hn::StoreInterleaved4(hn::Mul(r, f), hn::Mul(g, f), hn::Mul(b, f), a, d, p);
  }
  return done;
#endif
}

} // namespace
} // namespace focal::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <algorithm>
#include <cstddef>
#include <vector>

#include <focal/kernels/simd.h>

namespace focal {

HWY_EXPORT(attenuate_simd);

void attenuate_row(const OcclusionPlane& plane, int y, int x0, int count, float strength, glm::vec4* rgba) {
  if (count <= 0) return;
  const int w = plane.width, h = plane.height;
  const float last_x = static_cast<float>(w - 1);
  const auto texel_x = [&](int x) {
    return std::clamp((static_cast<float>(x) - plane.origin) * plane.inv, 0.0f, last_x);
  };
  const float ty = std::clamp((static_cast<float>(y) - plane.origin) * plane.inv, 0.0f, static_cast<float>(h - 1));
  const int ya = std::min(static_cast<int>(ty), h - 1), yb = std::min(ya + 1, h - 1);
  const float ay = ty - static_cast<float>(ya);
  const std::uint8_t* ra = plane.texels + static_cast<std::ptrdiff_t>(ya) * w;
  const std::uint8_t* rb = plane.texels + static_cast<std::ptrdiff_t>(yb) * w;
  // the texel columns the pixels read, blended between the two rows and mapped to factors
  const int c0 = std::min(static_cast<int>(texel_x(x0)), w - 1);
  const int c1 = std::min(static_cast<int>(texel_x(x0 + count - 1)) + 1, w - 1);
  thread_local std::vector<float> column;
  column.resize(static_cast<std::size_t>(c1 - c0 + 1));
  const float scale = strength / 255.0f, offset = 1.0f - strength;
  for (int c = c0; c <= c1; ++c) {
    const float a = ra[c], b = rb[c];
    column[static_cast<std::size_t>(c - c0)] = offset + scale * (a + ay * (b - a));
  }
  const bool direct = plane.inv == 1.0f && plane.origin == 0.0f; // one texel per pixel
  int done = 0;
  if (simd_enabled()) {
    static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
    done = HWY_DYNAMIC_DISPATCH(attenuate_simd)(&rgba->x, x0, count, column.data(), c0, w - 1, plane.origin, plane.inv,
                                                direct);
  }
  const float* col = column.data() - c0;
  for (int i = done; i < count; ++i) {
    glm::vec4& s = rgba[i];
    if (s.a <= 0.0f) continue; // premultiplied: no opacity, no colour to scale
    const int x = x0 + i;
    float f = 0.0f;
    if (direct) {
      f = col[x];
    } else {
      const float tx = texel_x(x);
      const int xa = std::min(static_cast<int>(tx), w - 1), xb = std::min(xa + 1, w - 1);
      f = col[xa] + (tx - static_cast<float>(xa)) * (col[xb] - col[xa]);
    }
    s.r *= f, s.g *= f, s.b *= f;
  }
}

} // namespace focal
#endif

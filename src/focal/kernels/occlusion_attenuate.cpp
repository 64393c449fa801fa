// The occlusion factor's row kernel: the texel columns' factors, blended between the plane's two
// rows, then each pixel's factor (the column itself at one texel per pixel; at one texel per
// 2 × 2 pixels the weights ¼ and ¾ of the two columns beside it, an even and an odd pixel a
// pair), then the samples scaled. The last two steps are Highway kernels (foreach_target
// re-includes this file) that read the samples deinterleaved, R, G, B and A a vector each; the
// scalar code does the tail and every other factor.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "focal/kernels/occlusion_attenuate.cpp" // NOLINT
#include <hwy/foreach_target.h>                                    // IWYU pragma: keep

#include <hwy/highway.h>

#include <focal/kernels/occlusion_attenuate.h>

HWY_BEFORE_NAMESPACE();
namespace focal::HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
using D = hn::ScalableTag<float>;
using V = hn::Vec<D>;

// Pixels 2m and 2m + 1 for m in [0, pairs): ¼·column[m − 1] + ¾·column[m] and
// ¾·column[m] + ¼·column[m + 1], into factor[2m], factor[2m + 1]; returns the pairs done.
int pair_factors_simd(const float* column, int pairs, float* factor) {
  const D d;
  const int n = static_cast<int>(hn::Lanes(d));
  const V quarter = hn::Set(d, 0.25f), three = hn::Set(d, 0.75f);
  int done = 0;
  for (; done + n <= pairs; done += n) {
    const V mid = hn::LoadU(d, column + done);
    const V even = hn::MulAdd(three, mid, hn::Mul(quarter, hn::LoadU(d, column + done - 1)));
    const V odd = hn::MulAdd(three, mid, hn::Mul(quarter, hn::LoadU(d, column + done + 1)));
    hn::StoreInterleaved2(even, odd, d, factor + 2 * static_cast<std::ptrdiff_t>(done));
  }
  return done;
}

// Samples [0, count) scaled by factor[0, count); vectors without opacity are left alone (their
// premultiplied colour is zero); returns the samples done.
int scale_simd(float* rgba, int count, const float* factor) {
#if HWY_TARGET == HWY_SCALAR
  (void)rgba, (void)count, (void)factor;
  return 0;
#else
  const D d;
  const int n = static_cast<int>(hn::Lanes(d));
  const V zero = hn::Zero(d);
  int done = 0;
  for (; done + n <= count; done += n) {
    float* p = rgba + 4 * static_cast<std::ptrdiff_t>(done);
    V r, g, b, a;
    hn::LoadInterleaved4(d, p, r, g, b, a);
    if (hn::AllFalse(d, hn::Gt(a, zero))) continue;
    const V f = hn::LoadU(d, factor + done);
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

HWY_EXPORT(pair_factors_simd);
HWY_EXPORT(scale_simd);

namespace {

// The factor of each pixel [x0, x0 + count) into factor[0, count), from the factors of the
// texel columns [c0 − 1, c1 + 1] at col[c] (the columns outside the plane repeat its edges).
void pixel_factors(const OcclusionPlane& plane, const float* col, int x0, int count, float* factor) {
  if (plane.inv == 1.0f && plane.origin == 0.0f) { // one texel per pixel: the pixels are the columns
    std::copy_n(col + x0, count, factor);
    return;
  }
  if (plane.inv == 0.5f && plane.origin == 0.5f) { // pixel 2m at texel m − ¼, 2m + 1 at m + ¼
    thread_local std::vector<float> pairs;
    const int m0 = x0 >> 1, m1 = (x0 + count - 1) >> 1;
    const int n = m1 - m0 + 1;
    pairs.resize(2 * static_cast<std::size_t>(n));
    int done = simd_enabled() ? HWY_DYNAMIC_DISPATCH(pair_factors_simd)(col + m0, n, pairs.data()) : 0;
    for (; done < n; ++done) {
      const float* c = col + m0 + done;
      pairs[2 * static_cast<std::size_t>(done)] = 0.25f * c[-1] + 0.75f * c[0];
      pairs[2 * static_cast<std::size_t>(done) + 1] = 0.75f * c[0] + 0.25f * c[1];
    }
    std::copy_n(pairs.data() + (x0 - 2 * m0), count, factor);
    return;
  }
  const float last_x = static_cast<float>(plane.width - 1);
  for (int i = 0; i < count; ++i) {
    const float tx = std::clamp((static_cast<float>(x0 + i) - plane.origin) * plane.inv, 0.0f, last_x);
    const int xa = std::min(static_cast<int>(tx), plane.width - 1);
    factor[i] = col[xa] + (tx - static_cast<float>(xa)) * (col[xa + 1] - col[xa]);
  }
}

} // namespace

void attenuate_row(const OcclusionPlane& plane, int y, int x0, int count, float strength, glm::vec4* rgba) {
  if (count <= 0) return;
  const int w = plane.width, h = plane.height;
  const auto texel_x = [&](int x) {
    return std::clamp((static_cast<float>(x) - plane.origin) * plane.inv, 0.0f, static_cast<float>(w - 1));
  };
  const float ty = std::clamp((static_cast<float>(y) - plane.origin) * plane.inv, 0.0f, static_cast<float>(h - 1));
  const int ya = std::min(static_cast<int>(ty), h - 1), yb = std::min(ya + 1, h - 1);
  const float ay = ty - static_cast<float>(ya);
  const std::uint8_t* ra = plane.texels + static_cast<std::ptrdiff_t>(ya) * w;
  const std::uint8_t* rb = plane.texels + static_cast<std::ptrdiff_t>(yb) * w;
  // the factors of the texel columns the pixels read, blended between the two rows, one more
  // on each side (the plane's edge repeated)
  const int c0 = std::min(static_cast<int>(texel_x(x0)), w - 1);
  const int c1 = std::min(static_cast<int>(texel_x(x0 + count - 1)) + 1, w - 1);
  thread_local std::vector<float> column, factor;
  column.resize(static_cast<std::size_t>(c1 - c0 + 3));
  const float scale = strength / 255.0f, offset = 1.0f - strength;
  float* col = column.data() + 1 - c0; // col[c] for c in [c0 − 1, c1 + 1]
  for (int c = c0; c <= c1; ++c) {
    const float a = ra[c], b = rb[c];
    col[c] = offset + scale * (a + ay * (b - a));
  }
  col[c0 - 1] = col[c0], col[c1 + 1] = col[c1];
  factor.resize(static_cast<std::size_t>(count));
  pixel_factors(plane, col, x0, count, factor.data());
  static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
  const int done = simd_enabled() ? HWY_DYNAMIC_DISPATCH(scale_simd)(&rgba->x, count, factor.data()) : 0;
  for (int i = done; i < count; ++i) {
    glm::vec4& s = rgba[i];
    if (s.a <= 0.0f) continue; // premultiplied: no opacity, no colour to scale
    const float f = factor[static_cast<std::size_t>(i)];
    s.r *= f, s.g *= f, s.b *= f;
  }
}

} // namespace focal
#endif

// The grid blur's two passes: scalar code (the reference, and the image edges where taps
// clamp) and a Highway kernel per pass for the interior, compiled for each x86 target
// (foreach_target re-includes this file) and dispatched at run time. A vector holds
// Lanes/4 RGBA pixels; the taps of neighbouring pixels are neighbouring memory, so every
// fetch is a plain unaligned load.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "focal/kernels/grid_blur.cpp" // NOLINT
#include <hwy/foreach_target.h>                          // IWYU pragma: keep

#include <type_traits>

#include <hwy/highway.h>

#include <focal/kernels/grid_blur.h>

HWY_BEFORE_NAMESPACE();
namespace focal::cpu::HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;
using D = hn::ScalableTag<float>;
using V = hn::Vec<D>;

// Vectors of pixels per block of the passes' loops: each tap's offset and weight are read once
// per block and its vectors are independent sums (a tap loop per vector was bound by its
// bookkeeping and the sum's latency, not by the loads: docs/performance.md). Each pass runs
// blocks of k_block vectors, then of one.
constexpr int k_block = 4;
using Block = std::integral_constant<int, k_block>;
using One = std::integral_constant<int, 1>;

// Pixels [x, x + count) of the x pass, every tap inside the row; returns the pixels done
// (a multiple of the pixels per vector).
int blur_row_x_simd(const float* row, float* out, int x, int count, const int* offset, const float* frac, int n,
                    float inv_n) {
  const D d;
  const int per = static_cast<int>(hn::Lanes(d)) / 4;
  if (per == 0) return 0; // a one-lane target: the scalar code does it all
  const V scale = hn::Set(d, inv_n);
  int done = 0;
  const auto blocks = [&](auto vectors) {
    constexpr int k = decltype(vectors)::value;
    for (; done + k * per <= count; done += k * per) {
      const float* base = row + 4 * static_cast<std::ptrdiff_t>(x + done);
      V sum[k];
      for (V& v : sum) v = hn::Zero(d);
      for (int i = 0; i < n; ++i) {
        const float* p = base + 4 * static_cast<std::ptrdiff_t>(offset[i]);
        const V f = hn::Set(d, frac[i]);
        for (int j = 0; j < k; ++j) {
          const V a = hn::LoadU(d, p + 4 * per * j), b = hn::LoadU(d, p + 4 * per * j + 4);
          sum[j] = hn::Add(sum[j], hn::MulAdd(f, hn::Sub(b, a), a));
        }
      }
      for (int j = 0; j < k; ++j) hn::StoreU(hn::Mul(sum[j], scale), d, out + 4 * (x + done + per * j));
    }
  };
  blocks(Block{});
  blocks(One{});
  return done;
}

// Pixels [x0, x0 + count) of the y pass from rows ra[i]/rb[i] (tap i's two rows), over or
// under the samples; returns the pixels done.
int blur_y_composite_simd(const glm::vec4* const* ra, const glm::vec4* const* rb, const float* frac, int n, float inv_n,
                          int x0, int count, const float* samples, bool sample_over_buffer, float* out) {
#if HWY_TARGET == HWY_SCALAR // one float per vector: not even one pixel; the scalar code does it all
  (void)ra, (void)rb, (void)frac, (void)n, (void)inv_n, (void)x0, (void)count, (void)samples, (void)sample_over_buffer,
      (void)out;
  return 0;
#else
  const D d;
  const int per = static_cast<int>(hn::Lanes(d)) / 4;
  const V scale = hn::Set(d, inv_n), one = hn::Set(d, 1.0f);
  // the pixels from x: the sum of their taps to D, composited with their samples
  const auto finish = [&](V sum, std::ptrdiff_t x) {
    const std::ptrdiff_t f = 4 * x;
    V result = hn::Mul(sum, scale);
    if (samples != nullptr) {
      const V s = hn::LoadU(d, samples + f);
      // α of each pixel to its four lanes: lane 3 of every 128-bit block
      result = sample_over_buffer ? hn::MulAdd(hn::Sub(one, hn::Broadcast<3>(s)), result, s)
                                  : hn::MulAdd(hn::Sub(one, hn::Broadcast<3>(result)), s, result);
    }
    hn::StoreU(result, d, out + f);
  };
  int done = 0;
  const auto blocks = [&](auto vectors) {
    constexpr int k = decltype(vectors)::value;
    for (; done + k * per <= count; done += k * per) {
      const std::ptrdiff_t x = x0 + done;
      V sum[k];
      for (V& v : sum) v = hn::Zero(d);
      for (int i = 0; i < n; ++i) {
        const float *pa = &ra[i][x].x, *pb = &rb[i][x].x;
        const V f = hn::Set(d, frac[i]);
        for (int j = 0; j < k; ++j) {
          const V a = hn::LoadU(d, pa + 4 * per * j), b = hn::LoadU(d, pb + 4 * per * j);
          sum[j] = hn::Add(sum[j], hn::MulAdd(f, hn::Sub(b, a), a));
        }
      }
      for (int j = 0; j < k; ++j) finish(sum[j], x + per * j);
    }
  };
  blocks(Block{});
  blocks(One{});
  return done;
#endif
}

// out[i] = out[i] over/under samples[i] for i in [0, count); returns the pixels done.
int composite_span_simd(const float* samples, int count, bool sample_over_buffer, float* out) {
#if HWY_TARGET == HWY_SCALAR
  (void)samples, (void)count, (void)sample_over_buffer, (void)out;
  return 0;
#else
  const D d;
  const int per = static_cast<int>(hn::Lanes(d)) / 4;
  const V one = hn::Set(d, 1.0f);
  int done = 0;
  for (; done + per <= count; done += per) {
    const std::ptrdiff_t f = 4 * static_cast<std::ptrdiff_t>(done);
    const V s = hn::LoadU(d, samples + f), o = hn::LoadU(d, out + f);
    const V result = sample_over_buffer ? hn::MulAdd(hn::Sub(one, hn::Broadcast<3>(s)), o, s)
                                        : hn::MulAdd(hn::Sub(one, hn::Broadcast<3>(o)), s, o);
    hn::StoreU(result, d, out + f);
  }
  return done;
#endif
}

} // namespace
} // namespace focal::cpu::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <algorithm>
#include <cmath>

#include <focal/frame/circle_of_confusion.h>
#include <focal/kernels/simd.h>

namespace focal::cpu {

HWY_EXPORT(blur_row_x_simd);
HWY_EXPORT(blur_y_composite_simd);
HWY_EXPORT(composite_span_simd);

namespace {

// Scalar x pass over [x0, x1) of one row, taps clamped to the row.
void blur_row_x_scalar(const glm::vec4* row, glm::vec4* out, int width, int x0, int x1, const BlurTaps& taps) {
  const int last = width - 1;
  const std::size_t n = taps.offset.size();
  for (int x = x0; x < x1; ++x) {
    glm::vec4 sum(0.0f);
    for (std::size_t i = 0; i < n; ++i) {
      const int xa0 = x + taps.offset[i];
      const int xa = std::clamp(xa0, 0, last);
      const int xb = std::clamp(xa0 + 1, 0, last);
      sum += row[xa] + taps.frac[i] * (row[xb] - row[xa]);
    }
    out[x] = sum * taps.inv_n;
  }
}

glm::vec4 over(glm::vec4 d, glm::vec4 s, Over mode) {
  return mode == Over::sample_over_buffer ? s + (1.0f - s.a) * d : d + (1.0f - d.a) * s;
}

} // namespace

void blur_row_x(const glm::vec4* row, int width, glm::vec4* out, int x0, int x1, const BlurTaps& taps) {
  if (!simd_enabled()) return blur_row_x_scalar(row, out, width, x0, x1, taps);
  // pixels whose every tap lies inside the row: x + reach_lo ≥ 0 and x + reach_hi ≤ width − 1
  const int a = std::clamp(-taps.reach_lo, x0, std::max(x0, x1));
  const int b = std::clamp(width - 1 - taps.reach_hi + 1, a, std::max(a, x1));
  blur_row_x_scalar(row, out, width, x0, a, taps);
  const int done =
      HWY_DYNAMIC_DISPATCH(blur_row_x_simd)(&row->x, &out->x, a, b - a, taps.offset.data(), taps.frac.data(),
                                            static_cast<int>(taps.offset.size()), taps.inv_n);
  blur_row_x_scalar(row, out, width, a + done, x1, taps);
}

void blur_y_composite(const TapRows& rows, int x0, int x1, const BlurTaps& taps, const glm::vec4* samples, Over mode,
                      glm::vec4* out) {
  if (x1 <= x0) return;
  int done = 0;
  if (simd_enabled()) {
    static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
    done = HWY_DYNAMIC_DISPATCH(blur_y_composite_simd)(rows.a, rows.b, taps.frac.data(), rows.n, taps.inv_n, x0,
                                                       x1 - x0, samples != nullptr ? &samples->x : nullptr,
                                                       mode == Over::sample_over_buffer, &out->x);
  }
  for (int x = x0 + done; x < x1; ++x) {
    const glm::vec4 d = blur_at_y(rows, x, taps);
    out[x] = samples != nullptr ? over(d, samples[x], mode) : d;
  }
}

void composite_span(const glm::vec4* samples, int count, Over mode, glm::vec4* out) {
  int done = 0;
  if (simd_enabled())
    done = HWY_DYNAMIC_DISPATCH(composite_span_simd)(&samples->x, count, mode == Over::sample_over_buffer, &out->x);
  for (int i = done; i < count; ++i) out[i] = over(out[i], samples[i], mode);
}

} // namespace focal::cpu
#endif

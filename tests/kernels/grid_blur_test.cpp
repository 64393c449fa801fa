// The grid blur's SIMD passes against the scalar ones, and the blur's defining property:
// the mean of the taps' bilinear fetches.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <focal/kernels/grid_blur.h>
#include <focal/kernels/simd.h>

namespace focal {

namespace {

struct SimdGuard {
  bool saved = simd_enabled();
  ~SimdGuard() { set_simd_enabled(saved); }
};

Image random_image(int w, int h, std::mt19937_64& rng) {
  Image im(w, h);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (auto& p : im.pixels) {
    p.a = u(rng);
    p.r = p.a * u(rng), p.g = p.a * u(rng), p.b = p.a * u(rng);
  }
  return im;
}

float max_difference(const glm::vec4* a, const glm::vec4* b, int n) {
  float m = 0.0f;
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(a[i][c] - b[i][c]));
  return m;
}

} // namespace

TEST(GridBlur, SimdPassesMatchScalarPasses) {
  SimdGuard guard;
  std::mt19937_64 rng(3);
  for (int c = 0; c < 200; ++c) {
    const int w = 1 + static_cast<int>(rng() % 70), h = 1 + static_cast<int>(rng() % 9);
    const Image src = random_image(w, h, rng);
    const double radius = std::uniform_real_distribution<double>(0.0, 12.0)(rng);
    const int grid = 2 + static_cast<int>(rng() % 5);
    const BlurTaps taps = make_blur_taps(radius, grid);
    const int x0 = static_cast<int>(rng() % static_cast<unsigned>(w));
    const int x1 = x0 + static_cast<int>(rng() % static_cast<unsigned>(w - x0 + 1));
    const int y = static_cast<int>(rng() % static_cast<unsigned>(h));
    Image simd(w, h), scalar(w, h);
    set_simd_enabled(true);
    cpu::blur_row_x(src, simd, y, x0, x1, taps);
    set_simd_enabled(false);
    cpu::blur_row_x(src, scalar, y, x0, x1, taps);
    const std::size_t row = static_cast<std::size_t>(y) * w;
    ASSERT_LE(max_difference(&simd.pixels[row], &scalar.pixels[row], w), 1e-6f) << "x pass, case " << c;

    const Image samples = random_image(w, 1, rng);
    for (cpu::Over over : {cpu::Over::sample_over_buffer, cpu::Over::buffer_over_sample})
      for (bool with_samples : {false, true}) {
        Image a(w, 1), b(w, 1);
        const glm::vec4* s = with_samples ? samples.pixels.data() : nullptr;
        set_simd_enabled(true);
        cpu::blur_y_composite(src, y, x0, x1, taps, s, over, a.pixels.data());
        set_simd_enabled(false);
        cpu::blur_y_composite(src, y, x0, x1, taps, s, over, b.pixels.data());
        ASSERT_LE(max_difference(a.pixels.data(), b.pixels.data(), w), 1e-6f) << "y pass, case " << c;
      }
  }
}

TEST(GridBlur, IsTheMeanOfBilinearTaps) {
  // a horizontal ramp: every bilinear fetch inside the row is exact, so the x pass at x is
  // the ramp at x + mean offset (offsets r·g_i, symmetric about 0 for the paper's grid)
  for (bool simd : {false, true}) {
    SimdGuard guard;
    set_simd_enabled(simd);
    Image src(64, 1);
    for (int x = 0; x < 64; ++x) src.pixels[x] = glm::vec4(static_cast<float>(x));
    const BlurTaps taps = make_blur_taps(3.3, 4);
    Image dst(64, 1);
    cpu::blur_row_x(src, dst, 0, 0, 64, taps);
    for (int x = 8; x < 56; ++x) EXPECT_NEAR(dst.pixels[x].r, static_cast<float>(x), 1e-4f) << "x " << x;
    EXPECT_GT(dst.pixels[0].r, 0.0f) << "clamped to the edge, the mean lies inside the row";
  }
}

// The compositing of a slice without a blur: S over D (back set) and D over S (front set) with
// D the buffer, in both paths, for every span length (the SIMD loop's tail included).
TEST(GridBlur, CompositeSpanIsTheOverOperator) {
  SimdGuard guard;
  std::mt19937_64 rng(5);
  for (int c = 0; c < 100; ++c) {
    const int w = 1 + static_cast<int>(rng() % 40);
    const Image samples = random_image(w, 1, rng), buffer = random_image(w, 1, rng);
    for (cpu::Over over : {cpu::Over::sample_over_buffer, cpu::Over::buffer_over_sample})
      for (bool simd : {false, true}) {
        set_simd_enabled(simd);
        Image out = buffer;
        cpu::composite_span(samples.pixels.data(), w, over, out.pixels.data());
        for (int x = 0; x < w; ++x) {
          const glm::vec4 s = samples.pixels[x], d = buffer.pixels[x];
          const glm::vec4 expected =
              over == cpu::Over::sample_over_buffer ? s + (1.0f - s.a) * d : d + (1.0f - d.a) * s;
          for (int k = 0; k < 4; ++k)
            ASSERT_NEAR(out.pixels[x][k], expected[k], 1e-6f) << "case " << c << " pixel " << x << " simd " << simd;
        }
      }
  }
}

} // namespace focal

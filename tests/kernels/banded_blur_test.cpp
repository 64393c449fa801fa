// The banded in-place blur against the two plain passes (x-filter every row into a scratch
// image, then the y pass of each row): the same values, whatever the band height, the taps'
// reach, the rows and the thread count, while each row overwrites its own buffer row as the
// bands run.
#include <gtest/gtest.h>

#include <random>

#include <focal/core/parallel.h>
#include <focal/kernels/banded_blur.h>

#include "support/thread_count_guard.h"

namespace focal {

namespace {

Image random_image(int w, int h, std::mt19937_64& rng) {
  Image im(w, h);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (auto& p : im.pixels) p = glm::vec4(u(rng), u(rng), u(rng), u(rng));
  return im;
}

int uniform(std::mt19937_64& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

glm::vec4 marker(int y) { return glm::vec4(-1.0f, static_cast<float>(y), 0.0f, 0.0f); }

} // namespace

TEST(BandedBlur, MatchesTwoWholeBufferPassesInPlace) {
  const test::ThreadCountGuard guard;
  std::mt19937_64 rng(11);
  for (int c = 0; c < 600; ++c) {
    // the bands race for the zones between them: one thread, two, and five workers (which on
    // a two-core machine share its two threads)
    set_thread_count(c % 3 == 0 ? 1 : c % 3 == 1 ? 2 : 5);
    const int w = c % 4 == 3 ? uniform(rng, 200, 600) : uniform(rng, 1, 40), h = uniform(rng, 1, 90);
    const BlurTaps taps = make_blur_taps(std::uniform_real_distribution<double>(0.0, 14.0)(rng), uniform(rng, 2, 5));
    PixelRect active{uniform(rng, 0, w - 1), uniform(rng, 0, h - 1), 0, 0};
    active.x1 = uniform(rng, active.x0 + 1, w), active.y1 = uniform(rng, active.y0 + 1, h);
    const PixelRect rows{0, uniform(rng, 0, active.y0), w, uniform(rng, active.y1, h)};
    const int band_rows = uniform(rng, 1, 40);
    const Image original = random_image(w, h, rng);
    const cpu::Over over = c % 2 == 0 ? cpu::Over::sample_over_buffer : cpu::Over::buffer_over_sample;
    const Image samples = random_image(w, h, rng);

    // the plain passes: row y's y pass over the active pixels, composited with its samples;
    // rows outside `active` get a marker in their first pixel
    Image expected = original, scratch(w, h);
    for (int y = 0; y < h; ++y) cpu::blur_row_x(original, scratch, y, active.x0, active.x1, taps);
    for (int y = rows.y0; y < rows.y1; ++y) {
      glm::vec4* out = &expected.pixels[static_cast<std::size_t>(y) * w];
      const glm::vec4* s = &samples.pixels[static_cast<std::size_t>(y) * w];
      if (y >= active.y0 && y < active.y1) {
        cpu::blur_y_composite(scratch, y, active.x0, active.x1, taps, s, over, out);
      } else {
        out[0] = marker(y);
      }
    }

    Image banded = original;
    std::vector<glm::vec4> halo;
    std::vector<int> calls(static_cast<std::size_t>(h), 0);
    cpu::for_each_blurred_row(
        banded, rows, active, taps, halo,
        [&](int y, const cpu::TapRows* tap_rows) {
          ++calls[static_cast<std::size_t>(y)];
          glm::vec4* out = &banded.pixels[static_cast<std::size_t>(y) * w];
          if (tap_rows == nullptr) {
            out[0] = marker(y);
            return;
          }
          cpu::blur_y_composite(*tap_rows, active.x0, active.x1, taps, &samples.pixels[static_cast<std::size_t>(y) * w],
                                over, out);
        },
        band_rows);
    for (int y = 0; y < h; ++y)
      ASSERT_EQ(calls[static_cast<std::size_t>(y)], y >= rows.y0 && y < rows.y1 ? 1 : 0)
          << "case " << c << " row " << y;
    for (std::size_t i = 0; i < banded.pixels.size(); ++i)
      ASSERT_EQ(banded.pixels[i], expected.pixels[i])
          << "case " << c << ", pixel " << i % w << ", " << i / w << ", " << w << "x" << h << ", band " << band_rows
          << ", reach " << taps.reach_lo << ".." << taps.reach_hi << ", " << thread_count() << " threads";
  }
}

} // namespace focal

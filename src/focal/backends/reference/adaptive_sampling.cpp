#include <focal/backends/reference/adaptive_sampling.h>

#include <algorithm>
#include <cmath>

#include <focal/core/parallel.h>

namespace focal::reference {

std::vector<int> sample_rounds(int max_samples, bool adaptive) {
  std::vector<int> rounds;
  if (adaptive)
    for (std::int64_t n = k_first_round; n < max_samples; n *= 2) rounds.push_back(static_cast<int>(n));
  rounds.push_back(max_samples);
  return rounds;
}

float noise_estimate(const PixelSamples& p) {
  const int n1 = p.half_count, n2 = p.count - p.half_count;
  if (n1 <= 0 || n2 <= 0) return INFINITY;
  const glm::vec4 m1 = p.half / static_cast<float>(n1), m2 = (p.sum - p.half) / static_cast<float>(n2);
  const glm::vec4 d = glm::abs(m1 - m2);
  const float largest = std::max(std::max(d.r, d.g), std::max(d.b, d.a));
  return largest /
         std::sqrt(static_cast<float>(p.count) * (1.0f / static_cast<float>(n1) + 1.0f / static_cast<float>(n2)));
}

std::int64_t next_round(const LensTracer& tracer, const std::vector<PixelSamples>& pixels, int width, int height,
                        double tolerance, int max_samples, std::vector<std::uint8_t>& active) {
  std::vector<std::uint8_t> needs(active.size(), 0);
  parallel_for(height, 8, [&](std::int64_t a, std::int64_t b) {
    for (auto y = static_cast<int>(a); y < b; ++y)
      for (int x = 0; x < width; ++x) {
        const std::size_t i = static_cast<std::size_t>(y) * width + x;
        if (active[i] == 0) continue;
        const PixelSamples& p = pixels[i];
        double coc = 0.0;
        if (p.far > 0.0f) coc = std::max(tracer.coc_pixels(x, y, p.near), tracer.coc_pixels(x, y, p.far));
        const double minimum = std::min(static_cast<double>(max_samples), k_samples_per_coc_area * coc * coc);
        needs[i] = noise_estimate(p) > tolerance || p.count < minimum ? 1 : 0;
      }
  });
  std::vector<std::uint8_t> next(active.size(), 0);
  std::int64_t count = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * width + x;
      if (active[i] == 0) continue;
      bool any = false;
      for (int dy = std::max(0, y - 1); dy <= std::min(height - 1, y + 1) && !any; ++dy)
        for (int dx = std::max(0, x - 1); dx <= std::min(width - 1, x + 1); ++dx)
          if (needs[static_cast<std::size_t>(dy) * width + dx] != 0) {
            any = true;
            break;
          }
      next[i] = any ? 1 : 0;
      count += next[i];
    }
  active.swap(next);
  return count;
}

} // namespace focal::reference

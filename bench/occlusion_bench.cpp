// The traversals' occlusion factor on a row of samples (kernels/occlusion_attenuate.h): the
// row kernel, SIMD and scalar (simd = 1 / 0), against the per-sample bilinear read of the
// plane it replaces (method 2). A 512-pixel row over a plane of one texel per 2 × 2 pixels
// (a 512² frame's on the MRI and the chest CT), a fifth of the samples with opacity in runs of
// 8, as a traversal's shaded spans have. Items = samples.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <focal/frame/occlusion_cone.h>
#include <focal/kernels/occlusion_attenuate.h>
#include <focal/kernels/occlusion_gather.h>
#include <focal/kernels/simd.h>

namespace {

using namespace focal;

constexpr int k_width = 512, k_factor = 2, k_texels = k_width / k_factor;

// NOLINTNEXTLINE(readability-identifier-naming): Google Benchmark's BM_ prefix
void BM_Attenuate(benchmark::State& state) {
  const int method = static_cast<int>(state.range(0));
  set_simd_enabled(method == 1);
  std::mt19937 rng(3);
  std::vector<std::uint8_t> texels(static_cast<std::size_t>(k_texels * k_texels));
  for (auto& t : texels) t = static_cast<std::uint8_t>(rng() % 256);
  const OcclusionPlane plane{texels.data(), k_texels, k_texels, 0.5f * (k_factor - 1), 1.0f / k_factor};
  std::vector<glm::vec4> row(k_width, glm::vec4(0.0f));
  for (int run = 0; run < k_width; run += 40)
    for (int x = run; x < run + 8; ++x) row[static_cast<std::size_t>(x)] = glm::vec4(0.1f, 0.2f, 0.3f, 0.5f);
  const std::vector<glm::vec4> samples = row;
  int y = 0;
  for (auto _ : state) {
    row = samples;
    if (method == 2) {
      const float ty = (static_cast<float>(y) - plane.origin) * plane.inv;
      for (int x = 0; x < k_width; ++x) {
        glm::vec4& s = row[static_cast<std::size_t>(x)];
        if (s.a <= 0.0f) continue;
        const float f = occlusion_factor(
            bilinear_u8(plane.texels, k_texels, k_texels, (static_cast<float>(x) - plane.origin) * plane.inv, ty),
            0.8f);
        s.r *= f, s.g *= f, s.b *= f;
      }
    } else {
      attenuate_row(plane, y, 0, k_width, 0.8f, row.data());
    }
    benchmark::DoNotOptimize(row.data());
    y = (y + 1) % k_width;
  }
  set_simd_enabled(true);
  state.SetItemsProcessed(state.iterations() * k_width);
}
BENCHMARK(BM_Attenuate)->ArgName("method")->Arg(1)->Arg(0)->Arg(2);

} // namespace

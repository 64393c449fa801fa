// Trilinear sampling and gradients (VolumeSampler::value, ::gradient, GradientField::gradient).
//
// Access patterns: `row` walks a slice row obliquely through the volume one pixel step
// (~0.7 voxel) at a time, as the compositor does; `random` draws uniform positions in the box
// (cache-hostile upper bound). Items = samples.
//
// Kernel variants: each benchmark is registered once per entry of k_variants; only `scalar`
// exists today. A SIMD kernel (say, 8 samples per call) is added as another entry whose
// function fills `out` for the same `positions`, so the two are compared in one run.
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <focal/volume/gradient_field.h>
#include <focal/volume/volume_sampler.h>

#include "support/test_volumes.h"

namespace {

using focal::GradientField;
using focal::Volume;
using focal::VolumeSampler;

// A smooth field with structure at several scales, values in [0, 1].
float field(int i, int j, int k) {
  const float x = static_cast<float>(i), y = static_cast<float>(j), z = static_cast<float>(k);
  return 0.5f + 0.25f * std::sin(0.11f * x + 0.07f * y) * std::cos(0.05f * z) +
         0.25f * std::sin(0.31f * (x + z) - 0.23f * y);
}

const Volume& volume(int n) {
  static std::map<int, Volume> cache; // node-based: references stay valid
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, focal::test::make_volume({n, n, n}, {1.0, 1.0, 1.0}, field)).first;
  return it->second;
}

enum class Pattern { row, random };

std::vector<glm::vec3> positions(int n, Pattern pattern, std::size_t count) {
  std::vector<glm::vec3> out(count);
  const float hi = static_cast<float>(n - 1);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, hi);
  if (pattern == Pattern::random) {
    for (auto& p : out) p = {u(rng), u(rng), u(rng)};
    return out;
  }
  // rows of 512 steps of (0.5, 0.3, 0.4) voxel (|step| ~ 0.7), starting at random points, wrapped
  for (std::size_t s = 0; s < count; s += 512) {
    glm::vec3 p{u(rng), u(rng), u(rng)};
    for (std::size_t x = s; x < std::min(count, s + 512); ++x) {
      out[x] = p;
      p += glm::vec3(0.5f, 0.3f, 0.4f);
      for (int a = 0; a < 3; ++a)
        if (p[a] > hi) p[a] -= hi;
    }
  }
  return out;
}

constexpr std::size_t k_batch = 1 << 16;

// --- kernels: fill out[i] from positions[i] ---------------------------------------------
void value_scalar(const VolumeSampler& s, const GradientField&, const std::vector<glm::vec3>& pos,
                  std::vector<float>& out) {
  for (std::size_t i = 0; i < pos.size(); ++i) out[i] = s.value(pos[i]);
}
void gradient_scalar(const VolumeSampler& s, const GradientField&, const std::vector<glm::vec3>& pos,
                     std::vector<float>& out) {
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const glm::vec3 g = s.gradient(pos[i]);
    out[i] = g.x + g.y + g.z;
  }
}
void precomputed_scalar(const VolumeSampler&, const GradientField& f, const std::vector<glm::vec3>& pos,
                        std::vector<float>& out) {
  for (std::size_t i = 0; i < pos.size(); ++i) {
    const glm::vec3 g = f.gradient(pos[i]);
    out[i] = g.x + g.y + g.z;
  }
}

using Kernel = void (*)(const VolumeSampler&, const GradientField&, const std::vector<glm::vec3>&, std::vector<float>&);
struct Variant {
  const char* name;
  Kernel value, gradient, precomputed;
};
// Add SIMD variants here: {"avx2", value_avx2, gradient_avx2, precomputed_avx2}.
const Variant k_variants[] = {{"scalar", value_scalar, gradient_scalar, precomputed_scalar}};

void run(benchmark::State& state, Kernel kernel, bool needs_field) {
  const int n = static_cast<int>(state.range(0));
  const auto pattern = static_cast<Pattern>(state.range(1));
  const Volume& v = volume(n);
  const VolumeSampler sampler(v);
  static GradientField field_cache;
  if (needs_field && !field_cache.computed_from(v)) field_cache = GradientField(v);
  const auto pos = positions(n, pattern, k_batch);
  std::vector<float> out(pos.size());
  for (auto _ : state) {
    kernel(sampler, field_cache, pos, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(pos.size()));
  state.SetLabel(pattern == Pattern::row ? "row" : "random");
}

// volume edge 128 (8 MiB of floats, L2/L3-ish) and 384 (216 MiB, DRAM); pattern row/random
void args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"n", "random"});
  for (int n : {128, 384})
    for (int p : {0, 1}) b->Args({n, p});
}

[[maybe_unused]] const bool registered = [] {
  for (const Variant& v : k_variants) {
    const std::string suffix = std::string("/") + v.name;
    benchmark::RegisterBenchmark(("Sampler_value" + suffix).c_str(), [k = v.value](benchmark::State& s) {
      run(s, k, false);
    })->Apply(args);
    benchmark::RegisterBenchmark(("Sampler_gradient_on_the_fly" + suffix).c_str(), [k = v.gradient](
                                                                                       benchmark::State& s) {
      run(s, k, false);
    })->Apply(args);
    benchmark::RegisterBenchmark(("Sampler_gradient_precomputed" + suffix).c_str(), [k = v.precomputed](
                                                                                        benchmark::State& s) {
      run(s, k, true);
    })->Apply(args);
  }
  return true;
}();

} // namespace

// One pass of the separable DOF filter over a 512×512 buffer: blur_row_x over every row into
// a scratch buffer, then blur_at_y for every pixel, as composite_dof does for a slice whose
// footprint covers the frame (the compositor fuses the y pass with compositing; here it
// writes a third buffer). Radius 0.5 / 3 / 10 pixels, grid n = 2 / 4, rows split over
// parallel_for with the compositor's grain (1 vs 2 threads via focal::set_thread_count).
// Items = pixels (per pass, x and y together).
//
// Variants: `scalar` and `simd` run the same two library calls (blur_row_x, blur_y_composite
// without samples) with the SIMD switch (kernels/simd.h) off and on.
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include <focal/core/parallel.h>
#include <focal/kernels/grid_blur.h>
#include <focal/kernels/simd.h>

namespace {

using namespace focal;
using focal::BlurTaps;

constexpr int k_size = 512;
constexpr int k_row_grain = 2; // slice_compositor.cpp's

Image random_image() {
  Image img(k_size, k_size);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (auto& p : img.pixels) {
    const float a = u(rng);
    p = {a * u(rng), a * u(rng), a * u(rng), a};
  }
  return img;
}

void pass(const Image& src, Image& scratch, Image& dst, const BlurTaps& taps) {
  parallel_for(k_size, k_row_grain, [&](std::int64_t a, std::int64_t b) {
    for (std::int64_t y = a; y < b; ++y) cpu::blur_row_x(src, scratch, static_cast<int>(y), 0, k_size, taps);
  });
  parallel_for(k_size, k_row_grain, [&](std::int64_t a, std::int64_t b) {
    for (std::int64_t y = a; y < b; ++y)
      cpu::blur_y_composite(scratch, static_cast<int>(y), 0, k_size, taps, nullptr, cpu::Over::sample_over_buffer,
                            &dst.pixels[static_cast<std::size_t>(y) * k_size]);
  });
}
void pass_scalar(const Image& src, Image& scratch, Image& dst, const BlurTaps& taps) {
  set_simd_enabled(false);
  pass(src, scratch, dst, taps);
  set_simd_enabled(true);
}
void pass_simd(const Image& src, Image& scratch, Image& dst, const BlurTaps& taps) {
  set_simd_enabled(true);
  pass(src, scratch, dst, taps);
}

using Kernel = void (*)(const Image&, Image&, Image&, const BlurTaps&);
struct Variant {
  const char* name;
  Kernel pass;
};
const Variant k_variants[] = {{"scalar", pass_scalar}, {"simd", pass_simd}};

void run(benchmark::State& state, Kernel kernel) {
  const double radius = static_cast<double>(state.range(0)) / 10.0;
  const int n = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  set_thread_count(threads);
  const Image src = random_image();
  Image scratch(k_size, k_size), dst(k_size, k_size);
  const BlurTaps taps = make_blur_taps(radius, n);
  for (auto _ : state) {
    kernel(src, scratch, dst, taps);
    benchmark::DoNotOptimize(dst.pixels.data());
    benchmark::ClobberMemory();
  }
  set_thread_count(0);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * k_size * k_size);
}

void args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"radius_x10", "n", "threads"});
  for (int r : {5, 30, 100})
    for (int n : {2, 4})
      for (int t : {1, 2}) b->Args({r, n, t});
  b->UseRealTime(); // work runs on the pool's threads
}

[[maybe_unused]] const bool registered = [] {
  for (const Variant& v : k_variants)
    benchmark::RegisterBenchmark((std::string("BlurPass512/") + v.name).c_str(), [k = v.pass](benchmark::State& s) {
      run(s, k);
    })->Apply(args);
  return true;
}();

} // namespace

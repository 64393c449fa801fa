// The cost of one vector gather, the instruction the shading kernel is built on (a visible
// sample on the fly costs ~21 of them per batch, docs/performance.md): Highway's GatherIndex
// of a full vector of floats from a 16 KiB table (L1-resident, like the TF table and the
// macro-cell flags), indices either a slice row's (lane i reads near i·0.7) or random.
// Compiled for each x86 target and dispatched at run time as the kernels are; items = gathers,
// the label names the target and the lanes per gather.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "bench/gather_bench.cpp" // NOLINT
#include <hwy/foreach_target.h>                     // IWYU pragma: keep

#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace focal_bench::HWY_NAMESPACE {
namespace {

namespace hn = hwy::HWY_NAMESPACE;

// `count` gathers, none waiting for another's result, from `table` (4096 floats); returns their sum so the
// loop is not optimised away. Lanes of gather j read index[lane] + j·7 (mod 4096).
float gathers(const float* table, const std::int32_t* index, long count) {
  const hn::ScalableTag<float> d;
  const hn::RebindToSigned<decltype(d)> di;
  auto sum = hn::Zero(d);
  auto idx = hn::LoadU(di, index);
  const auto step = hn::Set(di, 7), mask = hn::Set(di, 4095);
  for (long j = 0; j < count; ++j) {
    sum = hn::Add(sum, hn::GatherIndex(d, table, idx));
    idx = hn::And(hn::Add(idx, step), mask);
  }
  return hn::GetLane(hn::SumOfLanes(d, sum));
}

int lanes() { return static_cast<int>(hn::Lanes(hn::ScalableTag<float>())); }
const char* target_name() { return hwy::TargetName(HWY_TARGET); }

} // namespace
} // namespace focal_bench::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

namespace focal_bench {
namespace {

HWY_EXPORT(gathers);
HWY_EXPORT(lanes);
HWY_EXPORT(target_name);

// NOLINTNEXTLINE(readability-identifier-naming): Google Benchmark's BM_ prefix
void BM_Gather(benchmark::State& state) {
  const bool row = state.range(0) == 1;
  std::vector<float> table(4096);
  for (std::size_t i = 0; i < table.size(); ++i) table[i] = static_cast<float>(i) * 0.5f;
  std::vector<std::int32_t> index(64);
  std::mt19937 rng(5);
  for (std::size_t i = 0; i < index.size(); ++i)
    index[i] = row ? static_cast<std::int32_t>(static_cast<double>(i) * 0.7) : static_cast<std::int32_t>(rng() % 4096);
  constexpr long k_per_iteration = 1 << 16;
  float sink = 0.0f;
  for (auto _ : state) sink += HWY_DYNAMIC_DISPATCH(gathers)(table.data(), index.data(), k_per_iteration);
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations() * k_per_iteration);
  state.SetLabel(std::string(HWY_DYNAMIC_DISPATCH(target_name)()) + ", " +
                 std::to_string(HWY_DYNAMIC_DISPATCH(lanes)()) + " floats per gather, " +
                 (row ? "slice-row indices" : "random indices"));
}
BENCHMARK(BM_Gather)->ArgName("row")->Arg(1)->Arg(0);

} // namespace
} // namespace focal_bench
#endif

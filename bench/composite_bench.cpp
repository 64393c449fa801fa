// One frame of the slice traversals (composite_no_dof, composite_dof paper / calibrated) on
// the built-in demo volume (160³, Phong, gradients on the fly, empty-space skipping as the
// CPU renderer sets it up), at a small image size, 1 vs 2 threads (focal::set_thread_count;
// the traversals split rows over parallel_for). Items = pixels × slices (the samples a
// frame would take without early termination or skipping, as `focal bench` counts them).
// simd = 0 / 1: the scalar kernels or the SIMD ones (kernels/simd.h), timed in one run.
#include <benchmark/benchmark.h>

#include <string>

#include <focal/backends/cpu/slice_compositor.h>
#include <focal/core/parallel.h>
#include <focal/frame/demo_scene.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/sample_shader.h>
#include <focal/kernels/simd.h>
#include <focal/volume/occupancy_grid.h>

namespace {

using namespace focal;

const Volume& demo_volume() {
  static const Volume v = make_demo_volume(160);
  return v;
}

enum Mode { no_dof = 0, paper = 1, calibrated = 2 };

// NOLINTNEXTLINE(readability-identifier-naming): Google Benchmark's BM_ prefix
void BM_Composite(benchmark::State& state) {
  const auto mode = static_cast<Mode>(state.range(0));
  const int size = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  const bool simd = state.range(3) != 0;
  set_thread_count(threads);
  set_simd_enabled(simd);
  const Volume& volume = demo_volume();
  Scene scene = make_demo_scene();
  scene.camera = resolve_camera(scene, volume);
  scene.camera_fit.reset();
  scene.render.width = scene.render.height = size;
  scene.dof.enabled = mode != no_dof;
  scene.dof.mode = mode == paper ? DofMode::paper : DofMode::calibrated;
  const FrameSetup frame = prepare_frame(scene, volume);
  const MinMaxGrid minmax(volume);
  const OccupancyGrid occupancy(minmax, frame.lut);
  const SampleShader shader(frame, volume, nullptr, &occupancy);
  for (auto _ : state) {
    Image img = mode == no_dof ? cpu::composite_no_dof(frame, shader, volume.geometry)
                               : cpu::composite_dof(frame, shader, volume.geometry);
    benchmark::DoNotOptimize(img.pixels.data());
  }
  set_thread_count(0);
  set_simd_enabled(true);
  const double slices = static_cast<double>(frame.plan.slice_count());
  state.counters["slices"] = slices;
  state.SetItemsProcessed(static_cast<std::int64_t>(static_cast<double>(state.iterations()) * size * size * slices));
  state.SetLabel(std::string(mode == no_dof  ? "no_dof"
                             : mode == paper ? "paper"
                                             : "calibrated") +
                 ", " + (simd ? simd_target() : "scalar"));
}
BENCHMARK(BM_Composite)
    ->ArgNames({"mode", "size", "threads", "simd"})
    ->ArgsProduct({{no_dof, paper, calibrated}, {128}, {1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

} // namespace

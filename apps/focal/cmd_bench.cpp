// focal bench: frame times without DOF, with paper DOF and with calibrated DOF, the camera
// orbiting a little between frames (docs/design.md §8); before them, what a large volume costs
// end to end: the load's phases, the first frame, the steady one and the peak memory.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include <sys/resource.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <focal/core/parallel.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/renderer.h>
#include <focal/kernels/simd.h>
#include <focal/volume/gradient_field.h>
#include <focal/volume/occupancy_grid.h>

#include "commands.h"
#include "scene_loading.h"

namespace focal::app {

namespace {

struct BenchOptions {
  SceneOptions scene;
  int frames = 10;
  int threads = 0;
  double orbit_degrees = 0.5;
  bool json = false;
  bool lens_modes = false;
};

struct Timing {
  std::string mode;
  double median_ms = 0.0, min_ms = 0.0;
  double first_ms = 0.0; ///< the mode's first frame (caches, buffers, GL uploads)
  double slices = 0.0;   ///< mean slice count per frame
  double samples_per_second = 0.0;
};

// The camera turned about its up axis through the target by `degrees`.
Camera orbit(const Camera& camera, double degrees) {
  const double a = degrees * std::numbers::pi / 180.0;
  const glm::dvec3 axis = glm::normalize(camera.up);
  const glm::dvec3 v = camera.eye - camera.target;
  // Rodrigues' rotation
  const glm::dvec3 r =
      v * std::cos(a) + glm::cross(axis, v) * std::sin(a) + axis * glm::dot(axis, v) * (1 - std::cos(a));
  Camera out = camera;
  out.eye = camera.target + r;
  return out;
}

Timing run_mode(Renderer& renderer, Scene scene, const Volume& volume, const std::string& mode, int frames,
                double orbit_degrees) {
  scene.camera = resolve_camera(scene, volume);
  scene.camera_fit.reset();
  const Camera start = scene.camera;
  std::vector<double> ms;
  double slices = 0.0;
  const auto w0 = std::chrono::steady_clock::now();
  renderer.render(scene, volume); // warm-up: caches, gradients, GL uploads
  const double first_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - w0).count();
  for (int f = 0; f < frames; ++f) {
    scene.camera = orbit(start, orbit_degrees * (f + 1));
    const auto t0 = std::chrono::steady_clock::now();
    slices += renderer.render(scene, volume).stats.slices;
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  Timing t;
  t.mode = mode;
  t.median_ms = ms.size() % 2 ? ms[ms.size() / 2] : 0.5 * (ms[ms.size() / 2 - 1] + ms[ms.size() / 2]);
  t.min_ms = ms.front();
  t.first_ms = first_ms;
  t.slices = slices / frames;
  t.samples_per_second =
      static_cast<double>(scene.render.width) * scene.render.height * t.slices / (t.median_ms * 1e-3);
  return t;
}

// What the data derived from the volume costs, each built once more on its own (the renderer
// builds its own in the first frame): the min-max grid, and the gradient field where the CPU
// renderer precomputes one.
struct Derived {
  double minmax_grid_ms = 0.0;
  std::optional<double> gradients_ms;
};

Derived time_derived(const Scene& scene, const Volume& volume, std::string_view renderer) {
  const auto ms_of = [](const auto& build) {
    const auto t0 = std::chrono::steady_clock::now();
    build();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  };
  Derived d;
  d.minmax_grid_ms = ms_of([&] { const MinMaxGrid grid(volume); });
  const bool gradients = scene.shading.gradients == GradientMode::precomputed &&
                         (scene.shading.model == ShadingModel::phong || scene.transfer_function.kind == TfKind::two_d);
  if (gradients && renderer == "cpu") d.gradients_ms = ms_of([&] { const GradientField field(volume); });
  return d;
}

// The process's peak resident set so far, in bytes (Linux: ru_maxrss is in KiB).
double peak_rss_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) * 1024.0;
}

} // namespace

Action add_bench_command(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  auto* cmd = app.add_subcommand("bench", "Time frames without DOF, with paper DOF and with calibrated DOF");
  add_scene_options(*cmd, options->scene);
  cmd->add_option("--frames", options->frames, "Frames per mode (median and minimum are reported)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--threads", options->threads, "Worker threads (0: all hardware threads)")
      ->check(CLI::Range(0, 4096));
  cmd->add_option("--orbit", options->orbit_degrees, "Degrees the camera orbits between frames");
  cmd->add_flag("--json", options->json, "Print JSON instead of a table");
  cmd->add_flag("--lens-modes", options->lens_modes,
                "Also time calibrated DOF with a tilted plane (the scene's tilt, or 30 degrees about the image's "
                "horizontal axis) and with axial chromatic aberration (the scene's, or 0.03)");
  return [options] {
    set_thread_count(options->threads);
    LoadedScene loaded = load_scene(options->scene);
    Scene& scene = loaded.scene;
    auto renderer = make_renderer(scene.render.renderer);
    const Derived derived = time_derived(scene, loaded.volume, renderer->name());
    std::vector<Timing> timings;
    const auto mode = [&](const char* name, bool dof, DofMode dof_mode, const auto& lens) {
      Scene s = scene;
      s.dof.enabled = dof;
      s.dof.mode = dof_mode;
      lens(s.dof);
      timings.push_back(run_mode(*renderer, s, loaded.volume, name, options->frames, options->orbit_degrees));
    };
    const auto as_given = [](DofSettings&) {};
    mode("no_dof", false, scene.dof.mode, as_given);
    mode("paper", true, DofMode::paper, as_given);
    mode("calibrated", true, DofMode::calibrated, as_given);
    if (options->lens_modes) {
      mode("tilted", true, DofMode::calibrated, [](DofSettings& d) {
        if (!d.tilted()) d.tilt_x = 30.0;
      });
      mode("axial_ca", true, DofMode::calibrated, [](DofSettings& d) {
        if (d.axial_ca == 0.0) d.axial_ca = 0.03;
      });
    }
    const double base = timings.front().median_ms;
    const double first = timings.front().first_ms, rss = peak_rss_bytes();
    const std::string input = options->scene.demo ? "demo" : options->scene.input;
    if (options->json) {
      nlohmann::json out = {
          {"input", input},
          {"renderer", std::string(renderer->name())},
          {"width", scene.render.width},
          {"height", scene.render.height},
          {"threads", thread_count()},
          {"simd", simd_target()},
          {"frames", options->frames},
          {"R", scene.dof.rate},
          {"grid", scene.dof.grid},
          {"load",
           {{"total_ms", loaded.load_ms},
            {"read_ms", loaded.read_times.read_ms},
            {"range_ms", loaded.read_times.range_ms},
            {"minmax_grid_ms", derived.minmax_grid_ms},
            {"gradients_ms", derived.gradients_ms ? nlohmann::json(*derived.gradients_ms) : nlohmann::json(nullptr)}}},
          {"first_frame_ms", first},
          {"steady_frame_ms", base},
          {"peak_rss_bytes", rss},
          {"modes", nlohmann::json::array()}};
      for (const auto& t : timings)
        out["modes"].push_back({{"mode", t.mode},
                                {"median_ms", t.median_ms},
                                {"min_ms", t.min_ms},
                                {"first_ms", t.first_ms},
                                {"fps", 1000.0 / t.median_ms},
                                {"ratio_to_no_dof", t.median_ms / base},
                                {"slices", t.slices},
                                {"samples_per_second", t.samples_per_second}});
      std::printf("%s\n", out.dump(2).c_str());
      return 0;
    }
    std::printf("%s: %dx%d, renderer %s, %d threads, SIMD %s, %d frames per mode, R=%g, grid %d\n", input.c_str(),
                scene.render.width, scene.render.height, std::string(renderer->name()).c_str(), thread_count(),
                simd_target().c_str(), options->frames, scene.dof.rate, scene.dof.grid);
    const std::string gradients =
        derived.gradients_ms ? fmt::format(", gradients {:.0f}", *derived.gradients_ms) : std::string();
    std::printf("load %.0f ms (read %.0f, range %.0f); built apart: min-max grid %.0f ms%s\n", loaded.load_ms,
                loaded.read_times.read_ms, loaded.read_times.range_ms, derived.minmax_grid_ms, gradients.c_str());
    std::printf("first frame %.0f ms (no DOF: builds the renderer's derived data), steady %.0f ms; peak RSS %.0f MiB\n",
                first, base, rss / (1 << 20));
    std::printf("%-11s %10s %10s %10s %7s %9s %8s %14s\n", "mode", "median ms", "min ms", "first ms", "fps",
                "vs no-DOF", "slices", "samples/s");
    for (const auto& t : timings)
      std::printf("%-11s %10.1f %10.1f %10.1f %7.2f %8.2fx %8.0f %14.3g\n", t.mode.c_str(), t.median_ms, t.min_ms,
                  t.first_ms, 1000.0 / t.median_ms, t.median_ms / base, t.slices, t.samples_per_second);
    return 0;
  };
}

} // namespace focal::app

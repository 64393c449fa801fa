// focal bench: frame times without DOF, with paper DOF and with calibrated DOF, the camera
// orbiting a little between frames (docs/design.md §8).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <focal/core/parallel.h>
#include <focal/frame/frame_setup.h>
#include <focal/frame/renderer.h>
#include <focal/kernels/simd.h>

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
  double slices = 0.0; ///< mean slice count per frame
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
  renderer.render(scene, volume); // warm-up: caches, gradients, GL uploads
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
  t.slices = slices / frames;
  t.samples_per_second =
      static_cast<double>(scene.render.width) * scene.render.height * t.slices / (t.median_ms * 1e-3);
  return t;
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
    const std::string input = options->scene.demo ? "demo" : options->scene.input;
    if (options->json) {
      nlohmann::json out = {{"input", input},
                            {"renderer", std::string(renderer->name())},
                            {"width", scene.render.width},
                            {"height", scene.render.height},
                            {"threads", thread_count()},
                            {"simd", simd_target()},
                            {"frames", options->frames},
                            {"R", scene.dof.rate},
                            {"grid", scene.dof.grid},
                            {"modes", nlohmann::json::array()}};
      for (const auto& t : timings)
        out["modes"].push_back({{"mode", t.mode},
                                {"median_ms", t.median_ms},
                                {"min_ms", t.min_ms},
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
    std::printf("%-11s %10s %10s %7s %9s %8s %14s\n", "mode", "median ms", "min ms", "fps", "vs no-DOF", "slices",
                "samples/s");
    for (const auto& t : timings)
      std::printf("%-11s %10.1f %10.1f %7.2f %8.2fx %8.0f %14.3g\n", t.mode.c_str(), t.median_ms, t.min_ms,
                  1000.0 / t.median_ms, t.median_ms / base, t.slices, t.samples_per_second);
    return 0;
  };
}

} // namespace focal::app

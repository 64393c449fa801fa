// focal render: one image of a scene, a volume or the demo, to PNG or EXR.
#include <cstdio>

#include <fmt/format.h>

#include <focal/frame/post_process.h>
#include <focal/frame/renderer.h>
#include <focal/io/image_io.h>
#include <focal/io/scene_file.h>

#include "commands.h"
#include "scene_loading.h"
#include "terminal_progress.h"

namespace focal::app {

namespace {
struct RenderOptions {
  SceneOptions scene;
  std::string output;
  std::string save_scene;
  bool quiet = false;
};
} // namespace

Action add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  auto* cmd =
      app.add_subcommand("render", "Render a scene, a volume or the built-in demo to PNG (sRGB) or EXR (linear)");
  add_scene_options(*cmd, options->scene);
  cmd->add_option("-o,--output", options->output, "Output image (.png or .exr)")->required();
  cmd->add_option("--save-scene", options->save_scene, "Also write the resolved scene as JSON");
  cmd->add_flag("-q,--quiet", options->quiet, "Print nothing on success");
  return [options] {
    options->scene.load_progress = terminal_progress("loading", !options->quiet);
    LoadedScene loaded = load_scene(options->scene);
    const Scene& scene = loaded.scene;
    auto renderer = make_renderer(scene.render.renderer);
    const RenderResult result =
        renderer->render(scene, loaded.volume, terminal_progress(scene.render.renderer, !options->quiet));
    for (const auto& warning : result.stats.warnings) std::fprintf(stderr, "focal: warning: %s\n", warning.c_str());
    write_image(options->output, finish_image(result.image, scene.render));
    if (!options->save_scene.empty()) save_scene_file(scene, options->save_scene);
    if (!options->quiet) {
      const std::string dof = scene.dof.enabled ? fmt::format("{} DOF {}, n={}", to_string(scene.dof.mode),
                                                              to_string(result.stats.lens), scene.dof.grid)
                                                : std::string("no DOF");
      const std::string samples = result.stats.lens_samples > 0.0
                                      ? fmt::format(", {:.1f} lens samples per pixel", result.stats.lens_samples)
                                      : std::string();
      std::printf("wrote %s (%dx%d, %s renderer, %s, %d slices%s, %.2f s; load %.2f s)\n", options->output.c_str(),
                  scene.render.width, scene.render.height, result.stats.renderer.c_str(), dof.c_str(),
                  result.stats.slices, samples.c_str(), result.stats.total_ms() * 1e-3, loaded.load_ms * 1e-3);
    }
    return 0;
  };
}

} // namespace focal::app

// focal render: one image of a scene, a volume or the demo, to PNG or EXR.
#include <chrono>
#include <cstdio>
#include <unistd.h>

#include <fmt/format.h>

#include <focal/io/image_io.h>
#include <focal/io/scene_file.h>
#include <focal/render/frame_setup.h>
#include <focal/render/post_process.h>
#include <focal/render/renderer.h>

#include "commands.h"
#include "scene_loading.h"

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
    LoadedScene loaded = load_scene(options->scene);
    Scene& scene = loaded.scene;
    if (scene.render.renderer == RendererKind::reference) scene.render.progress = !options->quiet && isatty(2);
    const FrameSetup frame = prepare_frame(scene, loaded.volume); // validates before a long render
    for (const auto& warning : frame.warnings) std::fprintf(stderr, "focal: warning: %s\n", warning.c_str());
    auto renderer = make_renderer(scene.render.backend, scene.render.renderer);
    const auto t0 = std::chrono::steady_clock::now();
    const Image image = renderer->render(scene, loaded.volume);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_image(options->output, finish_image(image, scene.render));
    if (!options->save_scene.empty()) save_scene_file(scene, options->save_scene);
    if (!options->quiet) {
      const std::string dof = scene.dof.enabled ? fmt::format("{} DOF R={:g} n={}", to_string(scene.dof.mode),
                                                              scene.dof.rate, scene.dof.grid)
                                                : std::string("no DOF");
      std::printf("wrote %s (%dx%d, %s backend, %s renderer, %s, %d slices, %.2f s)\n", options->output.c_str(),
                  scene.render.width, scene.render.height, std::string(to_string(scene.render.backend)).c_str(),
                  std::string(to_string(scene.render.renderer)).c_str(), dof.c_str(), frame.plan.slice_count(),
                  seconds);
    }
    return 0;
  };
}

} // namespace focal::app

#include <focal/render/renderer.h>

#include <array>
#include <chrono>

#include <focal/core/error.h>

namespace focal {

namespace {
constexpr std::array<RendererInfo, 3> k_renderers{{
    {"cpu", "the slice renderer on the CPU (multithreaded, SIMD)"},
    {"gl", "the slice renderer in OpenGL (EGL headless, or the viewer's window)"},
    {"reference", "the thin-lens Monte Carlo reference on the CPU (ground truth, slow)"},
}};

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
} // namespace

RenderResult Renderer::render(const Scene& scene, const Volume& volume, const ProgressCallback& progress) {
  RenderResult result;
  const auto t0 = std::chrono::steady_clock::now();
  const FrameSetup frame = prepare_frame(scene, volume);
  result.stats.setup_ms = ms_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  result.image = draw(frame, scene, volume, progress);
  result.stats.draw_ms = ms_since(t1);
  result.stats.renderer = std::string(name());
  result.stats.slices = frame.plan.slice_count();
  result.stats.warnings = frame.warnings;
  result.stats.lens = frame.lens;
  return result;
}

std::span<const RendererInfo> renderer_infos() { return k_renderers; }

std::string renderer_name_list() {
  std::string out;
  for (const auto& r : k_renderers) out += (out.empty() ? "" : ", ") + std::string(r.name);
  return out;
}

void check_renderer_name(std::string_view name, const std::string& source, const std::string& field) {
  for (const auto& r : k_renderers)
    if (r.name == name) return;
  throw InputError(source, field,
                   "unknown renderer \"" + std::string(name) + "\" (expected one of " + renderer_name_list() + ")");
}

} // namespace focal

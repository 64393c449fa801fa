// The renderer registry: the one table of the renderers focal knows (name, one-line
// description, factory). make_renderer, renderer_infos() (and through it the CLI's
// --renderer help and check, the viewer's buttons and Python's renderer_names()) all read it.
#include <focal/frame/renderer.h>

#include <array>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/backends/reference/reference_renderer.h>
#include <focal/core/error.h>
#ifdef FOCAL_HAS_GL
#include <focal/backends/gl/gl_renderer.h>
#endif

namespace focal {

namespace {

std::unique_ptr<Renderer> make_gl() {
#ifdef FOCAL_HAS_GL
  return gl::make_gl_renderer();
#else
  throw InputError("render", "render.renderer", "this build of focal has no GL renderer (use --renderer cpu)");
#endif
}

// In the order --help lists them (RenderSettings::renderer defaults to the first, "cpu").
constexpr std::array<RendererInfo, 3> k_renderers{{
    {"cpu", "the slice renderer on the CPU (multithreaded, SIMD)", &cpu::make_cpu_renderer},
    {"gl", "the slice renderer in OpenGL (EGL headless, or the viewer's window)", &make_gl},
    {"reference", "the thin-lens Monte Carlo reference on the CPU (ground truth, slow)",
     &reference::make_reference_renderer},
}};

const RendererInfo* find_renderer(std::string_view name) {
  for (const RendererInfo& r : k_renderers)
    if (r.name == name) return &r;
  return nullptr;
}

} // namespace

std::span<const RendererInfo> renderer_infos() { return k_renderers; }

std::string renderer_name_list() {
  std::string out;
  for (const RendererInfo& r : k_renderers) out += (out.empty() ? "" : ", ") + std::string(r.name);
  return out;
}

void check_renderer_name(std::string_view name, const std::string& source, const std::string& field) {
  if (find_renderer(name) == nullptr)
    throw InputError(source, field,
                     "unknown renderer \"" + std::string(name) + "\" (expected one of " + renderer_name_list() + ")");
}

std::unique_ptr<Renderer> make_renderer(std::string_view name) {
  check_renderer_name(name, "render", "render.renderer");
  return find_renderer(name)->make();
}

} // namespace focal

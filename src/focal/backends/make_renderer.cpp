#include <focal/render/renderer.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/backends/reference/reference_renderer.h>
#include <focal/core/error.h>
#ifdef FOCAL_HAS_GL
#include <focal/backends/gl/gl_renderer.h>
#endif

namespace focal {

std::unique_ptr<Renderer> make_renderer(std::string_view name) {
  check_renderer_name(name, "render", "render.renderer");
  if (name == "cpu") return cpu::make_cpu_renderer();
  if (name == "reference") return reference::make_reference_renderer();
#ifdef FOCAL_HAS_GL
  return gl::make_gl_renderer();
#else
  throw InputError("render", "render.renderer", "this build of focal has no GL renderer (use --renderer cpu)");
#endif
}

} // namespace focal

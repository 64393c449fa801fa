#include <focal/render/renderer.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/backends/reference/reference_renderer.h>
#include <focal/core/error.h>
#ifdef FOCAL_HAS_GL
#include <focal/backends/gl/gl_renderer.h>
#endif

namespace focal {

std::unique_ptr<Renderer> make_renderer(Backend backend, RendererKind kind) {
  if (kind == RendererKind::reference) {
    if (backend != Backend::cpu)
      throw InputError("render", "backend", "the reference renderer runs on the CPU only (use --backend cpu)");
    return reference::make_reference_renderer();
  }
  switch (backend) {
  case Backend::cpu: return cpu::make_cpu_renderer();
  case Backend::gl:
#ifdef FOCAL_HAS_GL
    return gl::make_gl_renderer();
#else
    throw InputError("render", "backend", "this build of focal has no GL backend (use --backend cpu)");
#endif
  }
  throw InputError("render", "backend", "unknown backend");
}

} // namespace focal

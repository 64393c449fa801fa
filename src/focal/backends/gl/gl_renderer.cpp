#include <focal/backends/gl/gl_renderer.h>

#include <focal/core/error.h>

namespace focal::gl {

std::unique_ptr<Renderer> make_gl_renderer() {
  throw InputError("render", "backend", "the GL backend is not implemented yet (use --backend cpu)");
}

} // namespace focal::gl

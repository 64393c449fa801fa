#include <focal/backends/gl/gl_check.h>

#include <string>

#include <fmt/format.h>

#include <focal/core/check.h>
#include <focal/core/error.h>

namespace focal::gl {

const char* gl_error_name(GLenum error) {
  switch (error) {
  case GL_NO_ERROR: return "GL_NO_ERROR";
  case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
  case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
  case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
  case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
  case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
  default: return "unknown GL error";
  }
}

void check_gl_allocation(const char* what) {
  bool out_of_memory = false;
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
    if (e == GL_OUT_OF_MEMORY) {
      out_of_memory = true;
      continue;
    }
    ::focal::detail::check_failed("glGetError() == GL_NO_ERROR", __FILE__, __LINE__,
                                  fmt::format("({} after {})", gl_error_name(e), what));
  }
  if (out_of_memory)
    throw ResourceLimitError("gl", what, "the GPU is out of memory (use a smaller volume or --renderer cpu)");
}

namespace detail {
void check_no_gl_error(const char* pass, const char* file, int line) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR)
    ::focal::detail::check_failed("glGetError() == GL_NO_ERROR", file, line,
                                  fmt::format("({} after {})", gl_error_name(e), pass));
}
} // namespace detail

} // namespace focal::gl

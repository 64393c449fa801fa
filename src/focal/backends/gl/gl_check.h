#pragma once
// GL error checks: FOCAL_GL_DCHECK after every pass in debug builds (a programmer error
// aborts with the pass and the error name); out-of-memory after uploads in every build.
#include <epoxy/gl.h>

namespace focal::gl {

/// "GL_INVALID_OPERATION", ...
const char* gl_error_name(GLenum error);

/// Throws ResourceLimitError naming `what` when the GL reports GL_OUT_OF_MEMORY, aborts on
/// any other error (a bug); clears the error flags.
void check_gl_allocation(const char* what);

namespace detail {
void check_no_gl_error(const char* pass, const char* file, int line);
} // namespace detail

} // namespace focal::gl

#ifdef NDEBUG
#define FOCAL_GL_DCHECK(pass) ((void)0)
#else
#define FOCAL_GL_DCHECK(pass) ::focal::gl::detail::check_no_gl_error(pass, __FILE__, __LINE__)
#endif

#pragma once
// The library's headless context: EGL without a window system (docs/design.md: the GL backend runs
// in CI on Mesa llvmpipe and on NVIDIA servers without X).
#include <memory>
#include <string>

#include <focal/backends/gl/gl_context.h>

namespace focal::gl {

/// Creates an OpenGL 3.3 core context on the first EGL display that gives one, in order:
/// hardware EGL devices (EGL_EXT_platform_device; on NVIDIA the vendor's device), Mesa's
/// surfaceless platform, software EGL devices, the default display. Without
/// EGL_KHR_surfaceless_context it renders into a 1×1 pbuffer (the renderer draws into its
/// own framebuffers anyway). The context is current on the calling thread on return.
/// Throws InputError listing why each display failed, ending "(use --renderer cpu)".
std::unique_ptr<GlContext> make_egl_context();

} // namespace focal::gl

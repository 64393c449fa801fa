#pragma once
// The OpenGL 3.3 slice renderer (docs/design.md §2–5 on the GPU), behind the Renderer interface.
// It produces the CPU backend's images (same FrameSetup, same sampling, classification,
// shading, filtering and compositing); docs/gpu-backend.md explains how. Its own options
// (buffer precision, hardware filtering, the separable blur) are the scene's render.gl_* keys.
#include <memory>

#include <focal/backends/gl/gl_context.h>
#include <focal/frame/renderer.h>

namespace focal::gl {

/// A GL renderer on a headless EGL context of its own (FOCAL_GL_VERBOSE=1 prints which one
/// on stderr). Throws InputError saying why when no context can be made, and which renderer
/// to use instead.
std::unique_ptr<Renderer> make_gl_renderer();

/// A GL renderer on `context` (e.g. the viewer's window, see borrow_current_context). The
/// renderer makes it current in every call; it is not thread-safe. GPU resources (volume,
/// gradients, TF, buffers) are kept across render() calls and rebuilt when they change.
std::unique_ptr<Renderer> make_gl_renderer(std::shared_ptr<GlContext> context);

} // namespace focal::gl

#pragma once
// The OpenGL 3.3 slice renderer (DESIGN §2–5 on the GPU), behind the Renderer interface.
#include <memory>

#include <focal/render/renderer.h>

namespace focal::gl {

/// A GL renderer on a headless EGL context of its own. Throws InputError saying why when
/// no context can be made, and which backend to use instead.
std::unique_ptr<Renderer> make_gl_renderer();

} // namespace focal::gl

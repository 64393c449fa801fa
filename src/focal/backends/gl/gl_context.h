#pragma once
// "A current context" (docs/conventions.md "Layout"): the GL renderer needs nothing else, so the
// library's headless EGL context and the viewer's GLFW window context are interchangeable
// (the platform/renderer split of Dear ImGui's backends).
#include <memory>
#include <string>

namespace focal::gl {

/// An OpenGL 3.3 core context the renderer can make current on the calling thread.
class GlContext {
public:
  virtual ~GlContext() = default;
  /// Makes the context current on the calling thread (a no-op when it already is).
  virtual void make_current() = 0;
  /// What it runs on, for logs and error messages, e.g. "EGL device (NVIDIA): NVIDIA H100 ...".
  virtual std::string description() const = 0;
};

/// Wraps the context the caller has already made current (e.g. a GLFW window's): the
/// caller keeps it current on this thread whenever the renderer is used, and alive for as
/// long as the renderer lives. Checks that a GL 3.3 core context is current.
std::shared_ptr<GlContext> borrow_current_context(std::string description = "caller's context");

/// Version and renderer strings of the current context, e.g. "4.5 (Core Profile) Mesa 22.3.6, llvmpipe".
std::string current_context_summary();

} // namespace focal::gl

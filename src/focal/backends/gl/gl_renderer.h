#pragma once
// The OpenGL 3.3 slice renderer (docs/design.md §2–5 on the GPU), behind the Renderer interface.
// It produces the CPU backend's images (same FrameSetup, same sampling, classification,
// shading, filtering and compositing); docs/gpu-backend.md explains how.
#include <memory>

#include <focal/backends/gl/gl_context.h>
#include <focal/frame/renderer.h>

namespace focal::gl {

struct GlRendererOptions {
  /// RGBA16F colour buffers, as the paper used, instead of RGBA32F.
  bool half_float_buffers = false;
  /// The texture unit's bilinear filter for the DOF grid taps (faster; its weights have
  /// only 8 fractional bits on most GPUs) instead of exact float interpolation in the
  /// shader, which is what matches the CPU.
  bool hardware_filtering = false;
  /// A DOF grid filter of radius ≥ 2 px as an x pass and a y pass of 2n fetches each
  /// (docs/gpu-backend.md), instead of one pass of 4n²; the same sum up to float rounding.
  bool separable_blur = true;
  // back-set occlusion culling is the scene's render.cull_occluded (FrameSetup::cull_occluded)
};

/// A GL renderer on a headless EGL context of its own (FOCAL_GL_VERBOSE=1 prints which one
/// on stderr). Throws InputError saying why when no context can be made, and which renderer
/// to use instead.
std::unique_ptr<Renderer> make_gl_renderer(const GlRendererOptions& options = {});

/// A GL renderer on `context` (e.g. the viewer's window, see borrow_current_context). The
/// renderer makes it current in every call; it is not thread-safe. GPU resources (volume,
/// gradients, TF, buffers) are kept across render() calls and rebuilt when they change.
std::unique_ptr<Renderer> make_gl_renderer(std::shared_ptr<GlContext> context, const GlRendererOptions& options = {});

} // namespace focal::gl

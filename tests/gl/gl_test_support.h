#pragma once
// Helpers of the GL tests: a GL renderer or a clear skip, and image comparison as docs/design.md §7
// prescribes (finished 8-bit sRGB images, PSNR).
#include <cstdlib>
#include <memory>
#include <string>

#include <epoxy/egl.h>
#include <gtest/gtest.h>

#include <focal/backends/cpu/cpu_renderer.h>
#include <focal/backends/gl/gl_renderer.h>
#include <focal/frame/metrics.h>
#include <focal/frame/post_process.h>

namespace focal::test {

/// True when the environment demands a GL context (CI sets FOCAL_REQUIRE_GL=1): no skips.
inline bool gl_required() {
  const char* v = std::getenv("FOCAL_REQUIRE_GL");
  return v && std::string(v) != "0";
}

/// Why the GL tests must skip, or empty when they must run: only a missing libEGL skips
/// (then there is no way to make a headless context), and never under FOCAL_REQUIRE_GL.
inline std::string gl_skip_reason() {
  if (gl_required() || epoxy_has_egl()) return {};
  return "libEGL is not available on this machine: skipping the GL test (set FOCAL_REQUIRE_GL=1 to fail instead)";
}

/// PSNR (dB) of two renders after finishing them over `settings` (background, tone map).
inline double finished_psnr(const Image& a, const Image& b, const RenderSettings& settings) {
  return psnr_db(finish_image(a, settings), finish_image(b, settings));
}

/// One GL renderer for the whole test program (reused: its caches are exercised too).
inline Renderer& shared_gl_renderer() {
  static std::unique_ptr<Renderer> gl = gl::make_gl_renderer();
  return *gl;
}

/// One CPU renderer for the whole test program, to compare the GL renderer with.
inline Renderer& shared_cpu_renderer() {
  static std::unique_ptr<Renderer> cpu = cpu::make_cpu_renderer();
  return *cpu;
}

} // namespace focal::test

/// Skips the test when EGL is absent; otherwise a context that cannot be made fails it.
#define FOCAL_REQUIRE_GL()                                                                                             \
  do {                                                                                                                 \
    if (const std::string why = ::focal::test::gl_skip_reason(); !why.empty()) GTEST_SKIP() << why;                    \
  } while (0)

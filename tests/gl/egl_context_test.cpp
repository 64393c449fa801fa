// The headless context: EGL surfaceless / device platforms on llvmpipe and NVIDIA.
#include <gtest/gtest.h>

#include <epoxy/gl.h>

#include <focal/backends/gl/egl_context.h>
#include <focal/backends/gl/gl_context.h>
#include <focal/core/error.h>

#include "gl_test_support.h"

namespace focal::gl {
namespace {

TEST(EglContext, CreatesACurrentOpenGl33CoreContext) {
  FOCAL_REQUIRE_GL();
  auto context = make_egl_context();
  ASSERT_NE(context, nullptr);
  context->make_current();
  EXPECT_TRUE(epoxy_is_desktop_gl());
  EXPECT_GE(epoxy_gl_version(), 33);
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_FALSE(context->description().empty());
  std::printf("context: %s\n", context->description().c_str());
}

TEST(EglContext, TwoContextsShareADisplaySafely) {
  FOCAL_REQUIRE_GL();
  auto first = make_egl_context();
  auto second = make_egl_context();
  second.reset(); // must not terminate the display the first one still uses
  first->make_current();
  EXPECT_GE(epoxy_gl_version(), 33);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(GlContext, BorrowsTheCallersCurrentContext) {
  FOCAL_REQUIRE_GL();
  auto owner = make_egl_context();
  owner->make_current();
  auto borrowed = borrow_current_context("test");
  EXPECT_EQ(borrowed->description(), "test");
  auto renderer = make_gl_renderer(borrowed);
  EXPECT_EQ(renderer->name(), "gl");
}

} // namespace
} // namespace focal::gl

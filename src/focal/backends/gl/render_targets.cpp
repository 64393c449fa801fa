#include <focal/backends/gl/render_targets.h>

#include <algorithm>

#include <fmt/format.h>

#include <focal/backends/gl/gl_check.h>
#include <focal/core/check.h>
#include <focal/core/error.h>

namespace focal::gl {

void RenderTargets::resize(int width, int height, bool half_float) {
  if (width == m_width && height == m_height && half_float == m_half_float && m_targets[0].texture) return;
  GLint max_size = 0, max_viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  const int limit = std::min({max_size, max_viewport[0], max_viewport[1]});
  if (width > limit || height > limit)
    throw InputError(
        "gl", "render.width",
        fmt::format("{}×{} exceeds the GPU's image size limit of {} (use --renderer cpu)", width, height, limit));
  m_width = m_height = 0;
  for (auto& t : m_targets) {
    t.framebuffer.reset();
    t.texture = Texture::create();
    glBindTexture(GL_TEXTURE_2D, t.texture.id());
    // filtering is done in the shader (texelFetch) unless FOCAL_HARDWARE_FILTER is set
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexImage2D(GL_TEXTURE_2D, 0, half_float ? GL_RGBA16F : GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    check_gl_allocation("colour buffers");
    t.framebuffer = Framebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.texture.id(), 0);
    FOCAL_CHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
  }
  m_stencil_framebuffer.reset();
  m_stencil = Renderbuffer::create();
  glBindRenderbuffer(GL_RENDERBUFFER, m_stencil.id());
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
  check_gl_allocation("stencil buffer");
  for (const auto& t : m_targets) {
    glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, m_stencil.id());
    FOCAL_CHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
  }
  m_stencil_framebuffer = Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, m_stencil_framebuffer.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, m_stencil.id());
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  FOCAL_CHECK(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE);
  m_width = width;
  m_height = height;
  m_half_float = half_float;
}

void RenderTargets::clear(int i) const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer(i));
  const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  glClearBufferfv(GL_COLOR, 0, zero);
}

void RenderTargets::clear_depth_stencil() const {
  glBindFramebuffer(GL_FRAMEBUFFER, stencil_framebuffer());
  glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
}

void RenderTargets::read(int i, float* rgba) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer(i));
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, m_width, m_height, GL_RGBA, GL_FLOAT, rgba);
  FOCAL_GL_DCHECK("read back");
}

} // namespace focal::gl

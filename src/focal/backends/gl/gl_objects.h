#pragma once
// RAII owners of GL object names: move-only, deleted with the context current.
#include <utility>

#include <epoxy/gl.h>

namespace focal::gl {

template <class Traits> class GlObject {
public:
  GlObject() = default;
  /// Generates a fresh name.
  static GlObject create() { return GlObject(Traits::create()); }
  GlObject(GlObject&& other) noexcept : m_id(std::exchange(other.m_id, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      m_id = std::exchange(other.m_id, 0);
    }
    return *this;
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  ~GlObject() { reset(); }

  GLuint id() const { return m_id; }
  explicit operator bool() const { return m_id != 0; }
  void reset() {
    if (m_id != 0) Traits::destroy(m_id);
    m_id = 0;
  }

private:
  explicit GlObject(GLuint id) : m_id(id) {}
  GLuint m_id = 0;
};

namespace detail {
struct TextureTraits {
  static GLuint create() {
    GLuint id = 0;
    glGenTextures(1, &id);
    return id;
  }
  static void destroy(GLuint id) { glDeleteTextures(1, &id); }
};
struct FramebufferTraits {
  static GLuint create() {
    GLuint id = 0;
    glGenFramebuffers(1, &id);
    return id;
  }
  static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); }
};
struct RenderbufferTraits {
  static GLuint create() {
    GLuint id = 0;
    glGenRenderbuffers(1, &id);
    return id;
  }
  static void destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }
};
struct BufferTraits {
  static GLuint create() {
    GLuint id = 0;
    glGenBuffers(1, &id);
    return id;
  }
  static void destroy(GLuint id) { glDeleteBuffers(1, &id); }
};
struct VertexArrayTraits {
  static GLuint create() {
    GLuint id = 0;
    glGenVertexArrays(1, &id);
    return id;
  }
  static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); }
};
struct ProgramTraits {
  static GLuint create() { return glCreateProgram(); }
  static void destroy(GLuint id) { glDeleteProgram(id); }
};
} // namespace detail

using Texture = GlObject<detail::TextureTraits>;
using Framebuffer = GlObject<detail::FramebufferTraits>;
using Renderbuffer = GlObject<detail::RenderbufferTraits>;
using Buffer = GlObject<detail::BufferTraits>;
using VertexArray = GlObject<detail::VertexArrayTraits>;
using Program = GlObject<detail::ProgramTraits>;

} // namespace focal::gl

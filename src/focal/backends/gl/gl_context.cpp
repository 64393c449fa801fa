#include <focal/backends/gl/gl_context.h>

#include <epoxy/gl.h>
#include <fmt/format.h>

#include <focal/core/error.h>

namespace focal::gl {

namespace {

class BorrowedContext final : public GlContext {
public:
  explicit BorrowedContext(std::string description) : m_description(std::move(description)) {}
  void make_current() override {} // the owner keeps it current
  std::string description() const override { return m_description; }

private:
  std::string m_description;
};

const char* gl_string(GLenum name) {
  const auto* s = reinterpret_cast<const char*>(glGetString(name));
  return s ? s : "?";
}

} // namespace

std::shared_ptr<GlContext> borrow_current_context(std::string description) {
  const int version = epoxy_gl_version();
  if (!epoxy_is_desktop_gl() || version < 33)
    throw InputError("gl", "context",
                     fmt::format("the current context is {} {}.{}; the GL backend needs desktop OpenGL 3.3 core "
                                 "(use --renderer cpu)",
                                 epoxy_is_desktop_gl() ? "OpenGL" : "OpenGL ES", version / 10, version % 10));
  return std::make_shared<BorrowedContext>(std::move(description));
}

std::string current_context_summary() {
  return fmt::format("OpenGL {}, {}", gl_string(GL_VERSION), gl_string(GL_RENDERER));
}

} // namespace focal::gl

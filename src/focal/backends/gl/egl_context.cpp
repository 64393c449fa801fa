#include <focal/backends/gl/egl_context.h>

#include <map>
#include <mutex>
#include <vector>

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <fmt/format.h>

#include <focal/core/error.h>

namespace focal::gl {

namespace {

// EGL displays are per-process singletons: two renderers on one device share a display,
// so it is initialised once and terminated when its last context goes.
class DisplayRegistry {
public:
  static DisplayRegistry& instance() {
    static DisplayRegistry registry;
    return registry;
  }
  bool acquire(EGLDisplay display) {
    std::lock_guard lock(m_mutex);
    int& count = m_count[display];
    if (count == 0) {
      EGLint major = 0, minor = 0;
      if (!eglInitialize(display, &major, &minor)) {
        m_count.erase(display);
        return false;
      }
    }
    ++count;
    return true;
  }
  void release(EGLDisplay display) {
    std::lock_guard lock(m_mutex);
    auto it = m_count.find(display);
    if (it == m_count.end() || --it->second > 0) return;
    m_count.erase(it);
    eglTerminate(display);
  }

private:
  std::mutex m_mutex;
  std::map<EGLDisplay, int> m_count;
};

struct Candidate {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string label;
};

bool has_extension(const char* list, const char* name) { return list && epoxy_extension_in_string(list, name); }

std::string egl_error() { return fmt::format("EGL error 0x{:04x}", eglGetError()); }

std::vector<Candidate> candidate_displays() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  std::vector<Candidate> hardware, software, out;
  const bool platform_base = has_extension(client, "EGL_EXT_platform_base");
  if (platform_base && has_extension(client, "EGL_EXT_device_enumeration") &&
      has_extension(client, "EGL_EXT_platform_device")) {
    EGLint count = 0;
    eglQueryDevicesEXT(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(std::max(count, 0)));
    if (count > 0 && eglQueryDevicesEXT(count, devices.data(), &count)) {
      devices.resize(static_cast<std::size_t>(count));
      for (std::size_t i = 0; i < devices.size(); ++i) {
        const char* exts = eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS);
        const bool is_software = has_extension(exts, "EGL_MESA_device_software");
        const EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (display == EGL_NO_DISPLAY) continue;
        (is_software ? software : hardware)
            .push_back({display, fmt::format("EGL device {}{}", i, is_software ? " (software)" : "")});
      }
    }
  }
  out = hardware;
  if (platform_base && has_extension(client, "EGL_MESA_platform_surfaceless")) {
    const EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY) out.push_back({display, "EGL surfaceless platform"});
  }
  out.insert(out.end(), software.begin(), software.end());
  if (const EGLDisplay display = eglGetDisplay(EGL_DEFAULT_DISPLAY); display != EGL_NO_DISPLAY)
    out.push_back({display, "EGL default display"});
  return out;
}

class EglContext final : public GlContext {
public:
  EglContext(EGLDisplay display, EGLContext context, EGLSurface surface, std::string description)
      : m_display(display), m_context(context), m_surface(surface), m_description(std::move(description)) {}
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;
  ~EglContext() override {
    if (eglGetCurrentContext() == m_context) eglMakeCurrent(m_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(m_display, m_context);
    if (m_surface != EGL_NO_SURFACE) eglDestroySurface(m_display, m_surface);
    DisplayRegistry::instance().release(m_display);
  }
  void make_current() override {
    if (eglGetCurrentContext() == m_context) return;
    if (!eglMakeCurrent(m_display, m_surface, m_surface, m_context))
      throw InputError("gl", "context", fmt::format("eglMakeCurrent failed ({}) (use --renderer cpu)", egl_error()));
  }
  std::string description() const override { return m_description; }

private:
  EGLDisplay m_display;
  EGLContext m_context;
  EGLSurface m_surface;
  std::string m_description;
};

// One attempt on one display; returns the context or the reason it failed.
std::unique_ptr<GlContext> try_display(const Candidate& candidate, std::string& why) {
  auto& registry = DisplayRegistry::instance();
  if (!registry.acquire(candidate.display)) {
    why = fmt::format("eglInitialize failed ({})", egl_error());
    return nullptr;
  }
  const EGLDisplay display = candidate.display;
  const auto fail = [&](std::string reason) -> std::unique_ptr<GlContext> {
    why = std::move(reason);
    registry.release(display);
    return nullptr;
  };
  if (!eglBindAPI(EGL_OPENGL_API)) return fail("no desktop OpenGL API (eglBindAPI)");
  const char* exts = eglQueryString(display, EGL_EXTENSIONS);
  if (epoxy_egl_version(display) < 15 && !has_extension(exts, "EGL_KHR_create_context"))
    return fail("neither EGL 1.5 nor EGL_KHR_create_context (no core-profile contexts)");
  const bool surfaceless = has_extension(exts, "EGL_KHR_surfaceless_context");
  const bool configless =
      has_extension(exts, "EGL_KHR_no_config_context") || has_extension(exts, "EGL_MESA_configless_context");
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!(surfaceless && configless)) {
    const EGLint attribs[] = {EGL_SURFACE_TYPE,
                              EGL_PBUFFER_BIT,
                              EGL_RENDERABLE_TYPE,
                              EGL_OPENGL_BIT,
                              EGL_RED_SIZE,
                              8,
                              EGL_GREEN_SIZE,
                              8,
                              EGL_BLUE_SIZE,
                              8,
                              EGL_NONE};
    EGLint found = 0;
    if (!eglChooseConfig(display, attribs, &config, 1, &found) || found < 1)
      return fail("no EGL config with OpenGL and pbuffers");
  }
  const EGLint context_attribs[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  const EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) return fail(fmt::format("no OpenGL 3.3 core context ({})", egl_error()));
  EGLSurface surface = EGL_NO_SURFACE;
  if (!surfaceless) {
    const EGLint pbuffer_attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    surface = eglCreatePbufferSurface(display, config, pbuffer_attribs);
    if (surface == EGL_NO_SURFACE) {
      eglDestroyContext(display, context);
      return fail(fmt::format("no pbuffer surface ({})", egl_error()));
    }
  }
  if (!eglMakeCurrent(display, surface, surface, context)) {
    const std::string error = egl_error();
    eglDestroyContext(display, context);
    if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
    return fail(fmt::format("eglMakeCurrent failed ({})", error));
  }
  const char* vendor = eglQueryString(display, EGL_VENDOR);
  auto out = std::make_unique<EglContext>(display, context, surface,
                                          fmt::format("{} ({}{}): {}", candidate.label, vendor ? vendor : "?",
                                                      surfaceless ? "" : ", pbuffer", current_context_summary()));
  if (!epoxy_is_desktop_gl() || epoxy_gl_version() < 33) {
    why = fmt::format("got {}, need OpenGL 3.3 core", current_context_summary());
    return nullptr; // ~EglContext releases the display
  }
  return out;
}

} // namespace

std::unique_ptr<GlContext> make_egl_context() {
  if (!epoxy_has_egl())
    throw InputError("gl", "context", "libEGL is not available, so no headless OpenGL context (use --renderer cpu)");
  std::string reasons;
  for (const auto& candidate : candidate_displays()) {
    std::string why;
    if (auto context = try_display(candidate, why)) return context;
    reasons += fmt::format("; {}: {}", candidate.label, why);
  }
  if (reasons.empty()) reasons = "; no EGL display at all";
  throw InputError("gl", "context",
                   fmt::format("no OpenGL 3.3 core context could be made{} (use --renderer cpu)", reasons));
}

} // namespace focal::gl

#include "window.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include <epoxy/gl.h>
// epoxy before GLFW: GLFW must not pull in its own GL header
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

namespace focal::view {

namespace {

std::string g_glfw_error; // the last GLFW error, for the exception message

void on_glfw_error(int code, const char* description) {
  g_glfw_error = std::string(description) + " (GLFW error " + std::to_string(code) + ")";
}

} // namespace

Window::Window(int width, int height, const std::string& title, bool vsync) {
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit())
    throw std::runtime_error("cannot open a window: " + g_glfw_error +
                             "; without a display run it under `xvfb-run -a focal view ...`");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  m_window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!m_window) {
    glfwTerminate();
    throw std::runtime_error("cannot create an OpenGL 3.3 core window: " + g_glfw_error);
  }
  glfwMakeContextCurrent(m_window);
  glfwSwapInterval(vsync ? 1 : 0);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr; // no imgui.ini beside the user's files
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0.0f;
  ImGui_ImplGlfw_InitForOpenGL(m_window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
}

Window::~Window() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(m_window);
  glfwTerminate();
}

void Window::begin_frame(double wait_seconds) {
  if (wait_seconds > 0.0)
    glfwWaitEventsTimeout(wait_seconds);
  else
    glfwPollEvents();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void Window::end_frame(Image8* capture) {
  ImGui::Render();
  int w = 0, h = 0;
  glfwGetFramebufferSize(m_window, &w, &h);
  glBindFramebuffer(GL_FRAMEBUFFER, 0); // the GL renderer leaves its own bound
  glViewport(0, 0, w, h);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (capture) {
    capture->width = w;
    capture->height = h;
    capture->channels = 3;
    capture->data.assign(static_cast<std::size_t>(w) * h * 3, 0);
    std::vector<std::uint8_t> rows(capture->data.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
    const std::size_t stride = static_cast<std::size_t>(w) * 3;
    for (int y = 0; y < h; ++y) // GL rows are bottom first, images top first
      std::copy_n(rows.data() + (h - 1 - y) * stride, stride, capture->data.data() + y * stride);
  }
  glfwSwapBuffers(m_window);
}

bool Window::should_close() const { return glfwWindowShouldClose(m_window) != 0; }

void Window::request_close() { glfwSetWindowShouldClose(m_window, GLFW_TRUE); }

void Window::resize(int width, int height) { glfwSetWindowSize(m_window, width, height); }

void Window::set_title(const std::string& title) { glfwSetWindowTitle(m_window, title.c_str()); }

std::string Window::context_summary() const {
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string(version ? version : "?") + ", " + (renderer ? renderer : "?");
}

} // namespace focal::view

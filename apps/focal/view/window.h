#pragma once
// The viewer's window: GLFW with an OpenGL 3.3 core context (loaded through libepoxy) and
// Dear ImGui's GLFW + OpenGL 3 backends. The rest of the viewer sees ImGui only.
#include <string>

#include <focal/core/image.h>

struct GLFWwindow;

namespace focal::view {

class Window {
public:
  /// Opens a window of `width`×`height` screen units. Throws std::runtime_error saying why
  /// when there is no display or no GL 3.3 core context (e.g. "run under xvfb-run").
  Window(int width, int height, const std::string& title, bool vsync);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  /// Handles events (waiting up to `wait_seconds` for one; 0 polls) and starts an ImGui frame.
  void begin_frame(double wait_seconds = 0.0);
  /// Clears, draws ImGui's lists and presents. When `capture` is set, the finished frame
  /// (UI included) is read back into it before the swap.
  void end_frame(Image8* capture = nullptr);

  bool should_close() const;
  void request_close();
  void set_title(const std::string& title);
  /// Resizes the window (screen units).
  void resize(int width, int height);
  /// OpenGL version and renderer of the window's context.
  std::string context_summary() const;

private:
  GLFWwindow* m_window = nullptr;
};

} // namespace focal::view

// `focal view`: the window, the UI loop and script mode. In script mode time advances by
// 1/30 s per frame, so animations and refinement are the same on any machine.
#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include <fmt/format.h>
#include <imgui.h>

#include <focal/core/error.h>
#include <focal/io/image_io.h>

#include "script_runner.h"
#include "viewer.h"
#include "viewer_options.h"
#include "window.h"

namespace focal::view {

namespace {

constexpr double k_script_frame_seconds = 1.0 / 30.0;

glm::ivec2 parse_window_size(const std::string& text) {
  int w = 0, h = 0;
  char x = 0;
  if (std::sscanf(text.c_str(), "%d%c%d", &w, &x, &h) != 3 || x != 'x' || w < 64 || h < 64 || w > 16384 || h > 16384)
    throw InputError("command line", "--window", fmt::format("expected WxH (each 64-16384), got \"{}\"", text));
  return {w, h};
}

// The framebuffer (UI included) as a PNG: 8-bit codes round-trip exactly through Image.
void write_capture(const std::string& path, const Image8& rgb) {
  Image image(rgb.width, rgb.height);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = glm::vec4(srgb8_to_linear(rgb.data[3 * i]), srgb8_to_linear(rgb.data[3 * i + 1]),
                                srgb8_to_linear(rgb.data[3 * i + 2]), 1.0f);
  write_png(path, image);
}

} // namespace

int run_viewer(const ViewerOptions& options) {
  std::optional<ScriptRunner> script;
  if (!options.script.empty()) script.emplace(parse_script_file(options.script)); // bad lines fail before the window
  const glm::ivec2 size = options.window ? parse_window_size(*options.window) : glm::ivec2(512 + 380, 600);
  Window window(size.x, size.y, "focal view", /*vsync=*/!script);
  Viewer viewer(options);
  const auto start = std::chrono::steady_clock::now();
  const auto wall = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  long long frame_index = 0;
  Image8 capture;
  while (!window.should_close()) {
    // sleep in the event wait when nothing moves; poll while loading, rendering or animating
    window.begin_frame(script ? 0.0 : (viewer.busy() ? 0.0 : 0.1));
    const double now = script ? frame_index * k_script_frame_seconds : ImGui::GetTime();
    try {
      viewer.frame(now);
    } catch (const std::exception& e) { // the viewer shows errors instead of exiting
      viewer.show_message(e.what());
    }
    std::optional<std::string> capture_path;
    if (script) {
      const ScriptStatus status = script->advance(viewer, wall());
      if (status == ScriptStatus::failed) {
        std::fprintf(stderr, "focal: error: %s\n", script->error().c_str());
        return static_cast<int>(ExitCode::bad_input);
      }
      if (status == ScriptStatus::done) break;
      capture_path = script->take_window_capture();
    }
    if (const auto request = viewer.take_window_request()) window.resize(request->x, request->y);
    window.end_frame(capture_path ? &capture : nullptr);
    if (capture_path) write_capture(*capture_path, capture);
    ++frame_index;
    if (script && viewer.rendering())
      std::this_thread::sleep_for(std::chrono::milliseconds(2)); // leave the cores to the renderer
    if (!script && viewer.rendering()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return 0;
}

} // namespace focal::view

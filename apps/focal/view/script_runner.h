#pragma once
// Executes a parsed script on the viewer, a few steps per UI frame: steps that need a
// finished image (screenshot, wait-idle, expect-*) wait until the viewer is idle.
#include <cstddef>
#include <optional>
#include <string>

#include "script.h"
#include "script_target.h"

namespace focal::view {

enum class ScriptStatus { running, done, failed };

class ScriptRunner {
public:
  explicit ScriptRunner(Script script, double timeout_seconds = 300.0)
      : m_script(std::move(script)), m_timeout(timeout_seconds) {}

  /// Runs the steps that can run now, after the viewer's frame; `wall` is wall-clock seconds.
  ScriptStatus advance(ScriptTarget& viewer, double wall);
  /// "steps.txt:4: screenshot: ..." after a failure.
  const std::string& error() const { return m_error; }
  /// A window capture the run loop should write this frame (screenshot-window), taken once.
  std::optional<std::string> take_window_capture();

private:
  /// Runs one step; returns false when it must wait for a later frame.
  bool run(const ScriptStep& step, ScriptTarget& viewer);

  Script m_script;
  std::size_t m_next = 0;
  int m_frames_left = -1; ///< wait-frames in progress
  double m_waiting_since = -1.0;
  double m_timeout;
  std::optional<std::string> m_capture;
  std::string m_error;
};

} // namespace focal::view

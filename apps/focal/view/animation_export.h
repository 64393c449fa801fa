#pragma once
// `focal animate` run in the background by the viewer's Export button: the same binary,
// its progress read from the "frame N/M" lines it prints with --progress-lines.
#include <optional>
#include <string>

#include <sys/types.h>

namespace focal::view {

class AnimationExport {
public:
  AnimationExport() = default;
  AnimationExport(const AnimationExport&) = delete;
  AnimationExport& operator=(const AnimationExport&) = delete;
  /// Stops a running export.
  ~AnimationExport();

  /// Starts `focal animate ANIMATION -o OUTPUT`; throws std::runtime_error when it cannot.
  void start(const std::string& animation, const std::string& output);
  bool running() const { return m_pid > 0; }
  /// Fraction of frames written so far (from the log), while running.
  double progress() const;
  struct Result {
    bool ok = false;
    std::string message; ///< the summary line, or the error's last line
  };
  /// Once finished, once: whether it succeeded and what it said; nullopt while running or
  /// when nothing was started.
  std::optional<Result> poll();

private:
  pid_t m_pid = -1;
  std::string m_log, m_output;
};

} // namespace focal::view

#include "terminal_progress.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <unistd.h>

namespace focal::app {

namespace {
constexpr double k_quiet_seconds = 1.0; // work done sooner than this draws no bar
constexpr int k_bar_width = 40;

struct BarState {
  std::string label;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  int last_percent = -1;
  bool drawn = false;
};
} // namespace

ProgressCallback terminal_progress(std::string label, bool enabled) {
  if (!enabled || isatty(2) == 0) return {};
  auto state = std::make_shared<BarState>();
  state->label = std::move(label);
  return [state](double fraction) {
    const int percent = static_cast<int>(fraction * 100.0);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - state->start).count();
    // nothing before a second has passed, and no bar at all for work that reports only its end
    if (percent == state->last_percent || (!state->drawn && (elapsed < k_quiet_seconds || percent >= 100))) return;
    state->last_percent = percent;
    state->drawn = true;
    const int filled = percent * k_bar_width / 100;
    std::fprintf(stderr, "\r%s [%.*s%*s] %3d%%", state->label.c_str(), filled,
                 "########################################", k_bar_width - filled, "", percent);
    if (percent >= 100) {
      std::fprintf(stderr, "  %5.1f s\n", elapsed);
    } else if (fraction > 0.0) { // time left if the rest goes at the pace so far
      const int eta = static_cast<int>(elapsed * (1.0 - fraction) / fraction + 0.5);
      std::fprintf(stderr, "  ETA %d:%02d ", eta / 60, eta % 60);
    }
    std::fflush(stderr);
  };
}

} // namespace focal::app

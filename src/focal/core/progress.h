#pragma once
// Progress of long work (a reference render, a volume load), reported to a callback the
// caller passes: the CLI draws a terminal bar, the viewer a loading bar.
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>

namespace focal {

/// Receives the fraction done, in [0, 1]: increasing, never two calls at once (they may come
/// from any thread), and 1 last once the work is complete. An empty callback reports nothing.
using ProgressCallback = std::function<void(double fraction)>;

/// Counts units of work finished on any thread and forwards the fraction to a callback each
/// time it has grown by at least `step` (and at the end), so the callback costs nothing per unit.
class ProgressCounter {
public:
  ProgressCounter(const ProgressCallback& callback, std::int64_t total, double step = 0.01);
  /// `units` more are done.
  void advance(std::int64_t units = 1);

private:
  const ProgressCallback& m_callback;
  std::int64_t m_total;
  std::int64_t m_step_units;
  std::atomic<std::int64_t> m_done{0};
  std::atomic<std::int64_t> m_next_report;
  std::mutex m_mutex;
  std::int64_t m_reported = -1;
};

} // namespace focal

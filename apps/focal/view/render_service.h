#pragma once
// Runs the viewer's renders. The CPU backend (and the thin-lens reference) render on a
// worker thread, latest request wins, so the window stays responsive; the GL backend renders
// on the window's context in the UI thread (make_gl_renderer(borrow_current_context())).
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <focal/frame/renderer.h>

#include "render_job.h"

namespace focal::view {

class RenderService {
public:
  RenderService();
  ~RenderService();
  RenderService(const RenderService&) = delete;
  RenderService& operator=(const RenderService&) = delete;

  /// Queues `job` (replacing a queued one not yet started), or renders it at once on GL.
  void submit(RenderJob job);
  /// The newest finished render, once.
  std::optional<RenderOutput> poll();
  /// A render is queued or running.
  bool busy() const;
  /// Makes the GL renderer on the current context if needed; its error when it cannot.
  std::optional<std::string> ensure_gl();

private:
  void worker_loop();
  RenderOutput render_on_gl(const RenderJob& job);

  mutable std::mutex m_mutex;
  std::condition_variable m_wake;
  std::optional<RenderJob> m_queued;
  std::optional<RenderOutput> m_done;
  bool m_running = false, m_stop = false;
  std::thread m_thread;

  std::unique_ptr<Renderer> m_gl; // UI thread only
  std::optional<std::string> m_gl_error;
};

/// Renders `job` with `renderer` and finishes it; errors become RenderOutput::error.
RenderOutput run_job(Renderer& renderer, const RenderJob& job);

} // namespace focal::view

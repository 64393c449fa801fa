#include "render_service.h"

#include <chrono>
#include <exception>
#include <map>
#include <string>

#include <focal/frame/post_process.h>
#ifdef FOCAL_HAS_GL
#include <focal/backends/gl/gl_renderer.h>
#endif

namespace focal::view {

RenderOutput run_job(Renderer& renderer, const RenderJob& job) {
  RenderOutput out;
  out.id = job.id;
  out.moving = job.moving;
  out.backend = std::string(renderer.name());
  const auto t0 = std::chrono::steady_clock::now();
  try {
    out.finished = finish_image(renderer.render(job.scene, *job.volume).image, job.scene.render);
  } catch (const std::exception& e) {
    out.error = e.what();
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

RenderService::RenderService() : m_thread([this] { worker_loop(); }) {}

RenderService::~RenderService() {
  {
    std::lock_guard lock(m_mutex);
    m_stop = true;
  }
  m_wake.notify_all();
  m_thread.join();
}

void RenderService::worker_loop() {
  // renderers live on this thread, one per name: the CPU renderer caches its gradient field
  // and min/max grid across frames
  std::map<std::string, std::unique_ptr<Renderer>, std::less<>> renderers;
  for (;;) {
    RenderJob job;
    {
      std::unique_lock lock(m_mutex);
      m_wake.wait(lock, [this] { return m_stop || m_queued.has_value(); });
      if (m_stop) return;
      job = std::move(*m_queued);
      m_queued.reset();
      m_running = true;
    }
    RenderOutput out;
    try {
      // the GL renderer runs in the UI thread (submit); a job here runs on the CPU
      const std::string& name = job.scene.render.renderer == "reference" ? job.scene.render.renderer : "cpu";
      auto& renderer = renderers[name];
      if (!renderer) renderer = make_renderer(name);
      out = run_job(*renderer, job);
    } catch (const std::exception& e) {
      out.id = job.id;
      out.error = e.what();
    }
    std::lock_guard lock(m_mutex);
    if (!m_done || m_done->id < out.id) m_done = std::move(out); // never replace a newer (GL) frame
    m_running = false;
  }
}

std::optional<std::string> RenderService::ensure_gl() {
#ifdef FOCAL_HAS_GL
  if (!m_gl && !m_gl_error) {
    try {
      m_gl = gl::make_gl_renderer(gl::borrow_current_context("viewer window"));
    } catch (const std::exception& e) {
      m_gl_error = e.what();
    }
  }
#else
  m_gl_error = "this build of focal has no GL renderer (use the CPU)";
#endif
  return m_gl_error;
}

RenderOutput RenderService::render_on_gl(const RenderJob& job) {
  if (!ensure_gl()) return run_job(*m_gl, job);
  RenderOutput out;
  out.id = job.id;
  out.error = *m_gl_error;
  return out;
}

void RenderService::submit(RenderJob job) {
  // the thin-lens reference runs on the CPU only
  if (job.use_gl && job.scene.render.renderer != "reference") {
    RenderOutput out = render_on_gl(job);
    std::lock_guard lock(m_mutex);
    m_queued.reset(); // an older CPU job is superseded
    m_done = std::move(out);
    return;
  }
  {
    std::lock_guard lock(m_mutex);
    m_queued = std::move(job);
  }
  m_wake.notify_one();
}

std::optional<RenderOutput> RenderService::poll() {
  std::lock_guard lock(m_mutex);
  auto out = std::move(m_done);
  m_done.reset();
  return out;
}

bool RenderService::busy() const {
  std::lock_guard lock(m_mutex);
  return m_running || m_queued.has_value();
}

} // namespace focal::view

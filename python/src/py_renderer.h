#pragma once
// focal.Renderer's C++ side, shared by the render and animation bindings: a renderer made by
// name, kept with its caches, one render at a time; renders run with the GIL released and
// hold the thread pool's lock shared (set_threads takes it exclusively).
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <string>

#include <pybind11/pybind11.h>

#include <focal/frame/renderer.h>

namespace focal::python {

/// Renders hold it shared, a change of the pool's size exclusively: set_thread_count replaces
/// the pool, which must not happen under a running render.
extern std::shared_mutex g_pool_mutex;

/// FrameStats as the dict focal.Renderer.last_stats holds.
pybind11::dict stats_dict(const FrameStats& stats);

class PyRenderer {
public:
  explicit PyRenderer(const std::string& name);
  std::string name() const { return std::string(m_renderer->name()); }
  /// (image array, stats dict); the GIL is released while rendering.
  pybind11::tuple render(const Scene& scene, const Volume& volume, pybind11::object progress);
  /// A render under the renderer's lock (the caller holds no GIL and the pool's lock).
  RenderResult render_result(const Scene& scene, const Volume& volume, const ProgressCallback& progress);

private:
  std::unique_ptr<Renderer> m_renderer;
  std::mutex m_mutex; ///< one render at a time: the renderer's caches are not shared
};

} // namespace focal::python

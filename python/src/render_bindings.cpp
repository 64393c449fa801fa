// Renderers: made by name (make_renderer), kept with their caches between calls, rendering
// with the GIL released; the thread pool's size; pick_focus.
#include <memory>
#include <mutex>
#include <shared_mutex>
#include <string>

#include <pybind11/stl.h>

#include <focal/core/error.h>
#include <focal/core/parallel.h>
#include <focal/frame/demo_scene.h>
#include <focal/frame/pick_focus.h>
#include <focal/frame/renderer.h>
#include <focal/io/scene_volume.h>

#include "bindings.h"
#include "image_array.h"
#include "interrupt.h"
#include "py_renderer.h"

namespace py = pybind11;

namespace focal::python {

std::shared_mutex g_pool_mutex;

py::dict stats_dict(const FrameStats& s) {
  py::dict stats;
  stats["renderer"] = s.renderer;
  stats["slices"] = s.slices;
  stats["warnings"] = s.warnings;
  stats["rate"] = s.lens.rate;
  stats["focal_length_mm"] = s.lens.focal_length_mm;
  stats["f_number"] = s.lens.f_number;
  stats["focus_distance_mm"] = s.lens.focus_distance_mm;
  stats["lens"] = to_string(s.lens);
  stats["setup_ms"] = s.setup_ms;
  stats["draw_ms"] = s.draw_ms;
  stats["lens_samples"] = s.lens_samples;
  return stats;
}

PyRenderer::PyRenderer(const std::string& name) : m_renderer(make_renderer(name)) {}

RenderResult PyRenderer::render_result(const Scene& scene, const Volume& volume, const ProgressCallback& progress) {
  const std::lock_guard lock(m_mutex);
  return m_renderer->render(scene, volume, progress);
}

py::tuple PyRenderer::render(const Scene& scene, const Volume& volume, py::object progress) {
  Progress watch(std::move(progress));
  RenderResult result = watch.run([&] {
    const std::shared_lock pool(g_pool_mutex);
    return render_result(scene, volume, watch.callback());
  });
  return py::make_tuple(to_array(std::move(result.image)), stats_dict(result.stats));
}

void bind_render(py::module_& m) {
  py::class_<PyRenderer>(m, "Renderer", "A renderer made by name (the C++ side of focal.Renderer)")
      .def(py::init<const std::string&>(), py::arg("name"))
      .def_property_readonly("name", &PyRenderer::name)
      .def("render", &PyRenderer::render, py::arg("scene"), py::arg("volume"), py::arg("progress") = py::none());

  m.def("renderer_names", [] {
    py::list names;
    for (const RendererInfo& r : renderer_infos()) names.append(std::string(r.name));
    return names;
  });
  m.def(
      "load_scene_volume",
      [](const Scene& scene, std::optional<std::size_t> max_memory, py::object progress) {
        Progress watch(std::move(progress));
        ReadOptions options;
        options.max_memory = max_memory.value_or(0);
        options.progress = watch.callback();
        return std::make_shared<Volume>(watch.run([&] { return load_scene_volume(scene, options); }));
      },
      py::arg("scene"), py::arg("max_memory") = py::none(), py::arg("progress") = py::none());
  m.def(
      "set_threads",
      [](int threads) {
        if (threads < 0) throw py::value_error("threads: expected an integer >= 0 (0: every hardware thread)");
        const py::gil_scoped_release release;
        const std::unique_lock pool(g_pool_mutex);
        set_thread_count(threads);
      },
      py::arg("threads"));
  m.def("thread_count", [] { return thread_count(); });
  m.def(
      "pick_focus",
      [](const Scene& scene, const Volume& volume, double x, double y) -> std::optional<py::tuple> {
        const auto hit = [&] {
          const py::gil_scoped_release release;
          return pick_focus(scene, volume, x, y);
        }();
        if (!hit) return std::nullopt;
        return py::make_tuple(hit->x, hit->y, hit->z);
      },
      py::arg("scene"), py::arg("volume"), py::arg("x"), py::arg("y"));
}

} // namespace focal::python

// Animations (animation/animation_file.h, frame_scene.h): read and validated by the library's
// reader, so errors are the ones `focal animate` prints; frame scenes; the frame loop's body
// (FrameRenderer) and FrameOutput for focal.animate(output=), which python/focal/animation.py
// iterates.
#include <memory>
#include <optional>
#include <shared_mutex>
#include <stdexcept>
#include <string>

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include <focal/animation/animation_file.h>
#include <focal/animation/frame_output.h>
#include <focal/animation/frame_renderer.h>
#include <focal/animation/frame_scene.h>
#include <focal/io/json_document.h>
#include <focal/io/scene_file.h>

#include "bindings.h"
#include "image_array.h"
#include "interrupt.h"
#include "json_convert.h"
#include "py_renderer.h"

namespace py = pybind11;

namespace focal::python {

namespace {

/// An animation as read, and resolved (focus pixels made world points) for the volumes last
/// given to resolve().
class PyAnimation {
public:
  explicit PyAnimation(Animation animation) : m_parsed(std::move(animation)) {}

  const Animation& parsed() const { return m_parsed; }

  /// Sets a key of the base scene (what `focal animate --set` does); validated by the scene
  /// reader, all or nothing. Tracks set their keys on top.
  void set(const std::string& key_path, py::handle value, const std::string& source) {
    nlohmann::json doc = m_parsed.base_scene;
    set_scene_key(doc, key_path, to_json(value, key_path), source);
    parse_scene(doc, source, m_parsed.base_dir);
    m_parsed.base_scene = std::move(doc);
    m_resolved.reset();
  }

  /// Resolves focus pixels and a fitted view with the volumes `volume_of(scene)` returns
  /// (a _core.Volume for a _core.Scene), replacing an earlier resolution.
  void resolve(const py::function& volume_of) {
    Animation animation = m_parsed;
    py::object held; // keeps the last volume alive until the next call, as VolumeProvider asks
    resolve_animation(animation, [&](const Scene& scene) -> const Volume& {
      held = volume_of(scene);
      return held.cast<const Volume&>();
    });
    m_resolved = std::move(animation);
  }
  bool resolved() const { return m_resolved.has_value(); }

  Scene scene(int frame) const {
    if (!m_resolved) throw std::logic_error("the animation is not resolved (call resolve first)");
    if (frame < 0 || frame >= m_resolved->frame_count)
      throw py::index_error("frame " + std::to_string(frame) +
                            " is not within 0:" + std::to_string(m_resolved->frame_count - 1));
    return frame_scene(*m_resolved, frame);
  }

private:
  Animation m_parsed;
  std::optional<Animation> m_resolved;
};

/// The frame loop's body (animation/frame_renderer.h) for focal.animate: renders with the GIL
/// released, Ctrl-C and progress as focal.Renderer.render.
class PyFrameRenderer {
public:
  PyFrameRenderer(std::shared_ptr<Volume> volume, py::object renderer) : m_renderer(std::move(renderer)) {
    if (volume) m_frames.fix_volume(std::move(volume));
    if (!m_renderer.is_none()) {
      PyRenderer* r = m_renderer.cast<PyRenderer*>(); // kept alive by m_renderer
      m_frames.fix_renderer(
          [r](const Scene& s, const Volume& v, const ProgressCallback& p) { return r->render_result(s, v, p); });
    }
  }

  std::shared_ptr<Volume> volume(const Scene& scene) {
    const py::gil_scoped_release release;
    return m_frames.volume(scene);
  }

  /// (image, finished image, stats) of frame `frame` of `scene`.
  py::tuple render(const Scene& scene, int frame, py::object progress) {
    Progress watch(std::move(progress));
    RenderedFrame f = watch.run([&] {
      const std::shared_lock pool(g_pool_mutex);
      return m_frames.render(scene, frame, watch.callback());
    });
    return py::make_tuple(to_array(std::move(f.result.image)), to_array(std::move(f.finished)),
                          stats_dict(f.result.stats));
  }

private:
  FrameRenderer m_frames;
  py::object m_renderer;
};

} // namespace

void bind_animation(py::module_& m) {
  py::class_<PyFrameRenderer>(m, "FrameRenderer", "One frame after another (animation/frame_renderer.h)")
      .def(py::init<std::shared_ptr<Volume>, py::object>(), py::arg("volume"), py::arg("renderer"))
      .def("volume", &PyFrameRenderer::volume, py::arg("scene"))
      .def("render", &PyFrameRenderer::render, py::arg("scene"), py::arg("frame"), py::arg("progress") = py::none());
  py::class_<PyAnimation>(m, "Animation", "A validated animation (the C++ side of focal.Animation)")
      .def_static(
          "from_file", [](const std::string& path) { return PyAnimation(load_animation_file(path)); }, py::arg("path"),
          "Animation from a file; its base scene's relative paths resolve against the file's folder")
      .def_static(
          "from_value",
          [](py::handle value, const std::string& source, const std::string& base_dir) {
            return PyAnimation(parse_animation(to_json(value), source, base_dir));
          },
          py::arg("value"), py::arg("source"), py::arg("base_dir"),
          "Animation from a dict; errors name `source`, relative paths resolve against `base_dir`")
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& source, const std::string& base_dir) {
            return PyAnimation(parse_animation(detail::parse_json_text(text, source), source, base_dir));
          },
          py::arg("text"), py::arg("source"), py::arg("base_dir"), "Animation from JSON text (comments allowed)")
      .def_property_readonly("frame_count", [](const PyAnimation& a) { return a.parsed().frame_count; })
      .def_property_readonly("fps", [](const PyAnimation& a) { return a.parsed().fps; })
      .def_property_readonly("source", [](const PyAnimation& a) { return a.parsed().source; })
      .def_property_readonly("base_dir", [](const PyAnimation& a) { return a.parsed().base_dir; })
      .def_property_readonly("track_keys",
                             [](const PyAnimation& a) {
                               py::list keys;
                               for (const Track& t : a.parsed().tracks) keys.append(t.key);
                               return keys;
                             })
      .def(
          "base_scene_value", [](const PyAnimation& a) { return from_json(a.parsed().base_scene); },
          "The base scene's JSON as a dict (before tracks)")
      .def(
          "base_scene",
          [](const PyAnimation& a) {
            return parse_scene(a.parsed().base_scene, a.parsed().source, a.parsed().base_dir);
          },
          "The base scene (before tracks)")
      .def("set", &PyAnimation::set, py::arg("key_path"), py::arg("value"), py::arg("source"))
      .def("resolve", &PyAnimation::resolve, py::arg("volume_of"))
      .def_property_readonly("resolved", &PyAnimation::resolved)
      .def("scene", &PyAnimation::scene, py::arg("frame"));

  py::class_<FrameOutput>(m, "FrameOutput", "A video or numbered image files (the library's FrameOutput)")
      .def(py::init<std::string, double, std::string, std::string>(), py::arg("target"), py::arg("fps"),
           py::arg("source"), py::arg("option"))
      .def_property_readonly("video", &FrameOutput::video)
      .def("path_of", &FrameOutput::path_of, py::arg("frame"))
      .def(
          "write",
          [](FrameOutput& out, int frame, py::handle image) {
            const Image finished = from_array(image);
            const py::gil_scoped_release release;
            out.write(frame, finished);
          },
          py::arg("frame"), py::arg("image"), "Writes a finished (focal.finish) float image")
      .def(
          "finish",
          [](FrameOutput& out) {
            const py::gil_scoped_release release;
            out.finish();
          },
          "Finishes the video");
}

} // namespace focal::python

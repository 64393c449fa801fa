// focal::Scene through the JSON reader and writer (io/scene_file.h): every scene key works,
// checked and reported exactly as in a scene file, without a binding per field. The Python
// class focal.Scene (python/focal/scene.py) adds attribute access over these.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include <focal/frame/demo_scene.h>
#include <focal/frame/renderer.h>
#include <focal/frame/volume_scene.h>
#include <focal/io/json_document.h>
#include <focal/io/scene_file.h>
#include <focal/scene/scene.h>
#include <focal/scene/scene_keys.h>

#include "bindings.h"
#include "json_convert.h"

namespace py = pybind11;

namespace focal::python {

namespace {

// The reader (below the backends) keeps render.renderer as given; the name is checked against
// the renderer registry here, as `focal render` checks a scene file's, so the errors match.
Scene checked(Scene scene, const std::string& source) {
  check_renderer_name(scene.render.renderer, source, "render.renderer");
  return scene;
}

// The key table (scene/scene_keys.h) as a list of dicts: what focal.scene_keys() returns.
py::list scene_key_list() {
  py::list out;
  // the defaults as a file without the key reads them (unset keys: None)
  const nlohmann::json defaults = scene_to_json(parse_scene(nlohmann::json::object(), "scene"));
  for (const SceneKey& k : SceneKeys::builtin().rows()) {
    py::dict d;
    d["path"] = k.path;
    d["type"] = std::string(key_type_name(k.type));
    d["help"] = k.help;
    const auto pointer =
        nlohmann::json::json_pointer("/" + k.path.substr(0, k.path.find('.')) + "/" + std::string(k.name()));
    d["default"] = defaults.contains(pointer) ? from_json(defaults.at(pointer)) : py::none();
    d["range"] = k.numeric() ? py::cast(k.range.describe()) : py::none();
    d["choices"] = k.choices;
    d["flag"] = k.flag.empty() ? py::none() : py::cast(k.flag);
    d["optional"] = k.optional;
    out.append(d);
  }
  return out;
}

} // namespace

void bind_scene(py::module_& m) {
  m.def("scene_keys", &scene_key_list,
        "Every scene key: path, type, default, range, choices, command-line flag and help (docs/scene-format.md)");
  py::class_<Scene>(m, "Scene", "A validated scene (the C++ side of focal.Scene)")
      .def(py::init([] { return parse_scene(nlohmann::json::object(), "scene"); }),
           "The scene format's defaults (a camera fitted to the volume from the anterior side)")
      .def_static(
          "from_value",
          [](py::handle value, const std::string& source) {
            return checked(parse_scene(to_json(value), source), source);
          },
          py::arg("value"), py::arg("source"), "Scene from a dict of scene keys; errors name `source`")
      .def_static(
          "from_json",
          [](const std::string& text, const std::string& source) {
            return checked(parse_scene(detail::parse_json_text(text, source), source), source);
          },
          py::arg("text"), py::arg("source"), "Scene from JSON text (comments allowed); errors name `source`")
      .def_static(
          "from_file", [](const std::string& path) { return checked(load_scene_file(path), path); }, py::arg("path"),
          "Scene from a file; relative volume paths are resolved against its folder")
      .def_static("demo", &make_demo_scene, "The built-in demo's scene")
      .def_static(
          "for_volume",
          [](const Volume& volume) {
            // the file read; arrays (path "") and procedural volumes name none
            VolumeSource source;
            if (volume.format != "procedural") source = {.path = volume.path, .frame = volume.frame};
            const py::gil_scoped_release release;
            return default_scene_for_volume(volume, source);
          },
          py::arg("volume"), "What `focal render VOLUME` renders for this volume (frame/volume_scene.h)")
      .def(
          "to_value", [](const Scene& s) { return from_json(scene_to_json(s)); }, "Every key, as a dict")
      .def(
          "to_json", [](const Scene& s, int indent) { return scene_to_json(s).dump(indent); }, py::arg("indent") = 2)
      .def("save", &save_scene_file, py::arg("path"), "Writes the scene as JSON (atomically)")
      .def(
          "set",
          [](Scene& s, const std::string& key_path, py::handle value, const std::string& source) {
            Scene changed = s;
            set_scene_key(changed, key_path, to_json(value, key_path), source);
            s = checked(std::move(changed), source);
          },
          py::arg("key_path"), py::arg("value"), py::arg("source"),
          "Sets one key (\"dof.R\", \"camera.eye[2]\"); validated as a file is; errors name `source`")
      .def("copy", [](const Scene& s) { return Scene(s); });
}

} // namespace focal::python

// focal._core: the C++ side of `import focal` (docs/python.md).
#include <pybind11/pybind11.h>

#include "bindings.h"

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "focal's C++ library: scenes, volumes, renderers, images and animations (use the focal package, not this module)";
  m.attr("__version__") = FOCAL_VERSION; // the project's version (CMakeLists.txt, pyproject.toml)
  focal::python::bind_errors(m);
  focal::python::bind_scene(m);
  focal::python::bind_volume(m);
  focal::python::bind_image(m);
  focal::python::bind_render(m);
  focal::python::bind_animation(m);
}

#pragma once
// The parts of the `focal._core` extension module, one bind_* function per concept; module.cpp
// calls them in order. The Python layer (python/focal/*.py) builds the public API on them.
#include <pybind11/pybind11.h>

namespace focal::python {

void bind_errors(pybind11::module_& m);
void bind_scene(pybind11::module_& m);
void bind_volume(pybind11::module_& m);
void bind_image(pybind11::module_& m);
void bind_render(pybind11::module_& m);
void bind_animation(pybind11::module_& m);

} // namespace focal::python

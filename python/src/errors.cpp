// focal::InputError and ResourceLimitError as Python exceptions: InputError is a ValueError,
// ResourceLimitError an InputError; str() is the CLI's message ("source:location: message")
// and the attributes source, location and message hold its parts.
#include <pybind11/pybind11.h>

#include <focal/core/error.h>

#include "bindings.h"

namespace py = pybind11;

namespace focal::python {

namespace {

void raise(PyObject* type, const InputError& e) {
  py::object error = py::reinterpret_steal<py::object>(PyObject_CallFunction(type, "s", e.what()));
  if (!error) return; // the call set its own error
  error.attr("source") = e.source();
  error.attr("location") = e.location();
  error.attr("message") = e.message();
  PyErr_SetObject(type, error.ptr());
}

} // namespace

void bind_errors(py::module_& m) {
  // owned by the module; never freed (they live as long as the interpreter)
  static PyObject* input_error = PyErr_NewExceptionWithDoc(
      "focal.InputError",
      "Bad input: a file, a scene key, an argument. str(e) is the message the focal command prints "
      "(\"source:location: message\"); e.source, e.location and e.message are its parts.",
      PyExc_ValueError, nullptr);
  static PyObject* limit_error = PyErr_NewExceptionWithDoc(
      "focal.ResourceLimitError",
      "Input that would exceed a resource limit (memory cap, slice cap); the message names the setting to raise.",
      input_error, nullptr);
  m.attr("InputError") = py::handle(input_error);
  m.attr("ResourceLimitError") = py::handle(limit_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ResourceLimitError& e) {
      raise(limit_error, e);
    } catch (const InputError& e) {
      raise(input_error, e);
    }
  });
}

} // namespace focal::python

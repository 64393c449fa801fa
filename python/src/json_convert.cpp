#include "json_convert.h"

#include <pybind11/numpy.h>

namespace py = pybind11;

namespace focal::python {

nlohmann::json to_json(py::handle value, const std::string& where) {
  using nlohmann::json;
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    // as the JSON parser reads integers: unsigned unless negative (render.seed takes 64 bits)
    if (PyObject_RichCompareBool(value.ptr(), py::int_(0).ptr(), Py_LT) == 1) return value.cast<std::int64_t>();
    return value.cast<std::uint64_t>();
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    json out = json::object();
    for (const auto& [k, v] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw py::type_error("scene key " + (where.empty() ? "" : where + ".") + py::repr(k).cast<std::string>() +
                             ": keys must be strings");
      const auto key = k.cast<std::string>();
      out[key] = to_json(v, where.empty() ? key : where + "." + key);
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    json out = json::array();
    std::size_t i = 0;
    for (const auto& v : value) out.push_back(to_json(v, where + "[" + std::to_string(i++) + "]"));
    return out;
  }
  // numpy scalars and arrays (a focus point from a computation, say): through their Python values
  if (py::isinstance<py::array>(value) || py::hasattr(value, "dtype")) return to_json(value.attr("tolist")(), where);
  throw py::type_error("scene key " + where + ": cannot be given as JSON (" +
                       py::str(py::type::of(value).attr("__name__")).cast<std::string>() + ")");
}

py::object from_json(const nlohmann::json& json) {
  switch (json.type()) {
  case nlohmann::json::value_t::null: return py::none();
  case nlohmann::json::value_t::boolean: return py::bool_(json.get<bool>());
  case nlohmann::json::value_t::number_integer: return py::int_(json.get<std::int64_t>());
  case nlohmann::json::value_t::number_unsigned: return py::int_(json.get<std::uint64_t>());
  case nlohmann::json::value_t::number_float: return py::float_(json.get<double>());
  case nlohmann::json::value_t::string: return py::str(json.get<std::string>());
  case nlohmann::json::value_t::array: {
    py::list out;
    for (const auto& v : json) out.append(from_json(v));
    return out;
  }
  case nlohmann::json::value_t::object: {
    py::dict out;
    for (const auto& [k, v] : json.items()) out[py::str(k)] = from_json(v);
    return out;
  }
  default: return py::none();
  }
}

} // namespace focal::python

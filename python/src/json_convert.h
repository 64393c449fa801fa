#pragma once
// Python values ↔ JSON, for scenes given as dicts: dict, list, tuple, str, bool, int, float,
// None and numpy scalars and arrays one way; dict, list, str, bool, int, float, None back.
#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace focal::python {

/// The JSON value of `value`; TypeError naming `where` (a key path) for anything else.
nlohmann::json to_json(pybind11::handle value, const std::string& where = {});

/// The Python value of `json`.
pybind11::object from_json(const nlohmann::json& json);

} // namespace focal::python

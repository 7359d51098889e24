#pragma once
// nlohmann::json <-> Python objects: the JSON documents of the command line (mesh info,
// energy, summary.json) handed to Python as dicts with the same keys and the same doubles.

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace memshell::python {

/// Objects become dicts (key order kept), arrays lists, numbers int or float, null None.
pybind11::object to_python(const nlohmann::json& j);

}  // namespace memshell::python

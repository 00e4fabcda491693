#pragma once
// nlohmann::json -> Python objects (dict, list, str, int, float, bool, None): the Python
// module returns the CLI's JSON documents (app/cli/grasp_json.hpp) with the same keys.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace gw::python {

pybind11::object toPython(const nlohmann::json& j);

}  // namespace gw::python

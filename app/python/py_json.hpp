#pragma once
// nlohmann::json -> Python objects (dict, list, str, int, float, bool, None): the Python
// module returns the CLI's JSON documents (app/cli/grasp_json.hpp) with the same keys.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

namespace gw::python {

pybind11::object toPython(const nlohmann::json& j);

/// The other way: dict, list, tuple, str, int, float (NaN kept), bool, None; TypeError for
/// anything else. The distributed runs (grasp_workbench.distributed) hand rows gathered
/// from other processes back to the C++ reports this way.
nlohmann::json fromPython(const pybind11::handle& o);

}  // namespace gw::python

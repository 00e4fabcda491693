#pragma once
// The Python module's execute(): the planar grasp-execution simulator (core/execution) on
// the code path of `grasp-cli execute` (app/cli/execute_run.hpp), returning its JSON
// document as a dict.
#include <pybind11/pybind11.h>

#include <string>

namespace gw::python {

/// grasp-cli execute --json's document for `input` (ndarray, path or NativePerception, whose
/// perception is kept: a perception parameter in `params` is a ValueError). `grasp` the
/// candidate index (-1: the selected one); `center` None or (u, v) px with `angle_deg`;
/// `opening_px` None = the default pre-grasp opening; `gripper` "" = none. The CLI's checks
/// and messages (ValueError), InputError (OSError) naming the image or the gripper file.
/// Runs without the GIL.
pybind11::dict executeDict(const pybind11::object& input, const pybind11::object& params, long grasp,
                           const pybind11::object& center, const pybind11::object& angle_deg,
                           const pybind11::object& opening_px, const std::string& gripper, double px_per_mm,
                           bool trace);

void bindExecuteCall(pybind11::module_& m);

}  // namespace gw::python

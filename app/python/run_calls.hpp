#pragma once
// The Python module's sequence functions: tracking along a sequence (grasp-cli track) and
// the closed loop on a simulated scene (grasp-cli servo), each run off the GIL and stoppable
// with Ctrl-C between frames; the benchmark is in eval_calls.hpp, the sweep in sweep_calls.hpp.
#include <pybind11/pybind11.h>

namespace gw::python {

/// grasp-cli track's rows (cli::trackSequence) for `spec` with --method `method`.
pybind11::list trackRows(const std::string& spec, const std::string& method, const pybind11::object& params,
                         long frames, bool stereo);

/// The in-process loop of grasp-cli servo: at most `frames` frames, ended after 50 frames
/// stopped in a row. {"scene", "dof", "lambda_per_s", "frames", "state", "reason",
/// "reason_text", "converged", "pixel_error_px", "error_norm", "position_error_m",
/// "yaw_error_deg", "grasp_searches", "csv" (core/pipeline/frame_csv.hpp's text)}.
/// `seed` >= 0 replaces the scene's sensor-noise seed; `dof` "" keeps the parameters' value.
pybind11::dict servoRun(const std::string& scene_path, const std::string& dof, long frames, long seed,
                        const pybind11::object& params);

/// The parameter names and defaults of each kind: "search", "track", "servo", "execute".
pybind11::dict defaultParameters(const std::string& kind);

void bindRunCalls(pybind11::module_& m);

}  // namespace gw::python

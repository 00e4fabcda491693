#pragma once
// The Python module's closed-loop robustness sweep (grasp-cli sweep, core/pipeline/
// robustness_sweep.hpp) cut into its seeded runs: the cases, any subset of them run in this
// process, and the reports of the gathered runs, so that grasp_workbench.distributed can
// split a sweep by seed over Dask workers and still print grasp-cli sweep's table and CSV.
//
// The options are a dict {"scene", "runs", "noise_gray" [..], "lambdas_per_s" [..],
// "start_range" [x_m, y_m, z_m, yaw_deg], "dof", "blur_sigma_px" (None: 0.7), "frame_budget"
// (0: 200 + 300 / lambda), "seed"}, checked with grasp-cli sweep's messages (ValueError).
#include <pybind11/pybind11.h>

namespace gw::python {

/// The cases in grasp-cli sweep's order: [{"index", "seed", "noise_gray", "lambda_per_s"}];
/// case k of setting s has seed seed + s * runs + k.
pybind11::list sweepCases(const pybind11::dict& options);

/// Runs the cases `indices` (into sweepCases) without the GIL, stoppable with Ctrl-C:
/// [{"index", "seed", "noise_gray", "lambda_per_s", "dof", "start_x_m", "start_y_m",
/// "start_z_m", "start_yaw_deg", "outcome", "frames", "final_pixel_error_px",
/// "final_position_error_m", "final_yaw_error_deg", "reason", "stop_reason", "violation",
/// "detail", "start_outside_restrictions", "no_stable_grasp"}] (the full-precision values of
/// grasp-cli sweep --csv's columns; "reason" is the CSV's text, "stop_reason", "violation" and
/// "detail" the values it is formatted from, which the gathering side reads back).
pybind11::list sweepRuns(const pybind11::dict& options, const pybind11::list& indices);

/// The reports of gathered runs (any order; sorted by index here): {"header" (the line
/// grasp-cli sweep prints first), "table" (robustnessTable), "csv" (robustnessRunsCsv,
/// grasp-cli sweep --csv's text)}.
pybind11::dict sweepReport(const pybind11::dict& options, const pybind11::list& runs);

void bindSweepCalls(pybind11::module_& m);

}  // namespace gw::python

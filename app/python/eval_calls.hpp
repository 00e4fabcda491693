#pragma once
// The Python module's grasp benchmark (grasp-cli eval, core/evaluation): the whole dataset in
// one call, or its views one slice at a time and the reports of the gathered rows, so that
// grasp_workbench.distributed can split a dataset by view over Dask workers and still write
// grasp-cli eval's table, CSV and JSON (app/cli/eval_report.hpp).
#include <pybind11/pybind11.h>

#include <string>

namespace gw::python {

/// grasp-cli eval --json's document: {dataset, format, input, predictor, top_k, summary,
/// parameters, views}. `jobs` <= 0: min(2, cores) threads, as the CLI.
pybind11::dict evaluateDataset(const std::string& dataset, const std::string& input, int top_k,
                               const pybind11::object& params, const std::string& predictor, int jobs);

/// The views of a Jacquard-format dataset in grasp-cli eval's order (sorted by path):
/// [{"name", "rgb_path", "mask_path", "grasps_path"}]. OSError naming the folder when it
/// holds none.
pybind11::list jacquardViews(const std::string& dataset);

/// The rows (viewEvaluationJson's documents) of `views` (items of jacquardViews), in their
/// order, on one thread. The options are checked as evaluateDataset's.
pybind11::list evaluateViewRows(const pybind11::list& views, const std::string& input, int top_k,
                                const pybind11::object& params, const std::string& predictor);

/// The reports of gathered rows: {"document" (evaluateDataset's), "csv" (grasp-cli eval
/// --csv's text), "table" (the text grasp-cli eval prints)}.
pybind11::dict evaluationReport(const std::string& dataset, const pybind11::list& rows,
                                const std::string& input, int top_k, const pybind11::object& params,
                                const std::string& predictor);

void bindEvalCalls(pybind11::module_& m);

}  // namespace gw::python

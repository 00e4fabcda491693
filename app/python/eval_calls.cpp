#include "eval_calls.hpp"

#include <thread>

#include "command.hpp"
#include "common/enum_table.hpp"
#include "eval_report.hpp"
#include "evaluation/grasp_evaluation.hpp"
#include "options.hpp"
#include "py_json.hpp"
#include "py_support.hpp"
#include "result_json.hpp"

namespace gw::python {

namespace py = pybind11;

namespace {

/// The benchmark's options from the Python arguments, with grasp-cli eval's checks and messages.
EvaluationOptions evaluationOptions(ParameterSet& set, const py::object& params, const std::string& input,
                                    int top_k, const std::string& predictor) {
  applyParams(set, params);
  EvaluationOptions eo;
  eo.predictor.perception = PerceptionParams::fromParameters(set);
  eo.predictor.grasp = GraspParams::fromParameters(set);
  eo.predictor.execution = ExecutionParams::fromParameters(set);
  eo.predictor.ranking = RobustRankingParams::fromParameters(set);
  if (input != "rgb" && input != "mask") throw cli::UsageError("--input: '" + input + "' not in {rgb, mask}");
  if (predictor != "workbench" && predictor != "naive")
    throw cli::UsageError("--predictor: '" + predictor + "' not in {workbench, naive}");
  eo.predictor.input = parseEnum<PredictorInput>(input);
  eo.predictor.predictor = parseEnum<GraspPredictor>(predictor);
  if (top_k < 1) throw cli::UsageError("--top-k expects an integer >= 1");
  eo.top_k = top_k;
  return eo;
}

DatasetView viewOf(const py::handle& item) {
  const py::dict d = item.cast<py::dict>();
  DatasetView v;
  v.name = d["name"].cast<std::string>();
  v.rgb_path = d["rgb_path"].cast<std::string>();
  v.mask_path = d["mask_path"].cast<std::string>();
  v.grasps_path = d["grasps_path"].cast<std::string>();
  return v;
}

}  // namespace

py::dict evaluateDataset(const std::string& dataset, const std::string& input, int top_k,
                         const py::object& params, const std::string& predictor, int jobs) {
  ParameterSet set = cli::rankingParameters();
  const EvaluationOptions eo = evaluationOptions(set, params, input, top_k, predictor);
  if (jobs <= 0) jobs = std::min(2, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  if (jobs > 256) throw cli::UsageError("--jobs expects an integer in [1, 256]");
  std::vector<ViewEvaluation> rows;
  runInterruptible([&](const std::atomic<bool>& cancel) {
    rows = evaluateViews(listJacquardViews(dataset), eo, jobs, {}, &cancel);
  });
  return toPython(cli::evaluationDocument(dataset, eo, set, rows));
}

py::list jacquardViews(const std::string& dataset) {
  std::vector<DatasetView> views;
  {
    py::gil_scoped_release release;
    views = listJacquardViews(dataset);
  }
  py::list out;
  for (const DatasetView& v : views) {
    py::dict d;
    d["name"] = v.name;
    d["rgb_path"] = v.rgb_path;
    d["mask_path"] = v.mask_path;
    d["grasps_path"] = v.grasps_path;
    out.append(d);
  }
  return out;
}

py::list evaluateViewRows(const py::list& views, const std::string& input, int top_k,
                          const py::object& params, const std::string& predictor) {
  ParameterSet set = cli::rankingParameters();
  const EvaluationOptions eo = evaluationOptions(set, params, input, top_k, predictor);
  std::vector<DatasetView> list;
  for (const py::handle& v : views) list.push_back(viewOf(v));
  std::vector<ViewEvaluation> rows;
  runInterruptible([&](const std::atomic<bool>& cancel) { rows = evaluateViews(list, eo, 1, {}, &cancel); });
  py::list out;
  for (const ViewEvaluation& r : rows) out.append(toPython(cli::viewEvaluationJson(r)));
  return out;
}

py::dict evaluationReport(const std::string& dataset, const py::list& rows, const std::string& input,
                          int top_k, const py::object& params, const std::string& predictor) {
  ParameterSet set = cli::rankingParameters();
  const EvaluationOptions eo = evaluationOptions(set, params, input, top_k, predictor);
  std::vector<ViewEvaluation> views;
  for (const py::handle& r : rows) views.push_back(cli::viewEvaluationFromJson(fromPython(r)));
  py::dict d;
  d["document"] = toPython(cli::evaluationDocument(dataset, eo, set, views));
  d["csv"] = cli::evaluationCsv(views);
  d["table"] = cli::evaluationTable(views, summarize(views), eo.top_k) +
               cli::evaluationGripperLine(eo.predictor.grasp, "");  // as grasp-cli eval prints it
  return d;
}

void bindEvalCalls(py::module_& m) {
  m.def("evaluate", &evaluateDataset);
  m.def("jacquard_views", &jacquardViews);
  m.def("evaluate_views", &evaluateViewRows);
  m.def("evaluation_report", &evaluationReport);
}

}  // namespace gw::python

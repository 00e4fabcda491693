#include "sweep_calls.hpp"

#include <algorithm>
#include <sstream>

#include "command.hpp"
#include "pipeline/robustness_sweep.hpp"
#include "py_json.hpp"
#include "py_support.hpp"

namespace gw::python {

namespace py = pybind11;

namespace {

std::vector<double> numbers(const py::dict& d, const char* key, const std::string& option) {
  std::vector<double> out;
  for (const py::handle& v : d[key].cast<py::sequence>()) {
    if (!py::isinstance<py::int_>(v) && !py::isinstance<py::float_>(v))
      throw cli::UsageError(option + ": expected numbers, got " + std::string(py::str(v)));
    out.push_back(v.cast<double>());
  }
  return out;
}

RobustnessOptions robustnessOptionsOf(const py::dict& d) {
  RobustnessOptions r;
  r.scene_path = d["scene"].cast<std::string>();
  const long runs = d["runs"].cast<long>(), seed = d["seed"].cast<long>();
  if (runs < 1) throw cli::UsageError("--runs must be >= 1, got " + std::to_string(runs));
  if (seed < 0) throw cli::UsageError("--seed must be >= 0");
  r.runs = static_cast<int>(runs);
  r.seed = static_cast<std::uint64_t>(seed);
  r.noise_gray = numbers(d, "noise_gray", "--noise");
  r.lambdas_per_s = numbers(d, "lambdas_per_s", "--lambda");
  const std::vector<double> range = numbers(d, "start_range", "--start-range");
  if (range.size() != 4) throw cli::UsageError("--start-range expects x_m,y_m,z_m,yaw_deg (4 numbers)");
  r.range_x_m = range[0], r.range_y_m = range[1], r.range_z_m = range[2], r.range_yaw_deg = range[3];
  r.dof = d["dof"].cast<int>();
  if (!d["blur_sigma_px"].is_none()) r.blur_sigma_px = d["blur_sigma_px"].cast<double>();
  r.frame_budget = d["frame_budget"].cast<int>();
  if (const std::string bad = r.validate(); !bad.empty()) throw cli::UsageError(bad);
  return r;
}

std::vector<SweepCase> casesOf(const RobustnessOptions& o) {
  py::gil_scoped_release release;
  return robustnessCases(o);  // reads the scene: InputError naming it
}

nlohmann::json runJson(std::size_t index, const SweepRun& r) {
  return {{"index", index},
          {"seed", r.c.seed},
          {"noise_gray", r.c.noise_sigma_gray},
          {"lambda_per_s", r.c.lambda_per_s},
          {"dof", r.c.dof},
          {"start_x_m", r.c.start_x_m},
          {"start_y_m", r.c.start_y_m},
          {"start_z_m", r.c.start_z_m},
          {"start_yaw_deg", r.c.start_yaw_deg},
          {"outcome", toString(r.outcome)},
          {"frames", r.frames},
          {"final_pixel_error_px", r.final_pixel_error_px},
          {"final_position_error_m", r.final_position_error_m},
          {"final_yaw_error_deg", r.final_yaw_error_deg},
          {"reason", r.reason()},
          {"stop_reason", toString(r.stop_reason)},
          {"violation", toString(r.violation)},
          {"detail", r.detail},
          {"start_outside_restrictions", r.start_outside_restrictions},
          {"no_stable_grasp", r.no_stable_grasp}};
}

/// The value named `text` in E's table; UsageError naming the row's key otherwise.
template <class E>
E enumOf(const nlohmann::json& j, const char* key) {
  const std::string text = j.at(key).get<std::string>();
  E e{};
  if (!enumTable(e).tryParse(text, e))
    throw cli::UsageError(std::string("a sweep run's ") + key + " '" + text + "' is none of " +
                          enumTable(e).choicesText());
  return e;
}

/// A gathered run back: its case recomputed from the options (cases are a function of the
/// options), the results from the row.
SweepRun runOf(const std::vector<SweepCase>& cases, const nlohmann::json& j) {
  const std::size_t i = j.at("index").get<std::size_t>();
  if (i >= cases.size())
    throw cli::UsageError("a sweep run's index " + std::to_string(i) + " is out of range");
  SweepRun r;
  r.c = cases[i];
  r.outcome = enumOf<SweepOutcome>(j, "outcome");
  r.frames = j.at("frames").get<int>();
  r.stop_reason = enumOf<StopReason>(j, "stop_reason");
  r.violation = enumOf<SweepViolation>(j, "violation");
  r.detail = j.at("detail").get<std::string>();
  r.final_pixel_error_px = j.at("final_pixel_error_px").get<double>();
  r.final_position_error_m = j.at("final_position_error_m").get<double>();
  r.final_yaw_error_deg = j.at("final_yaw_error_deg").get<double>();
  r.start_outside_restrictions = j.at("start_outside_restrictions").get<bool>();
  r.no_stable_grasp = j.at("no_stable_grasp").get<bool>();
  return r;
}

}  // namespace

py::list sweepCases(const py::dict& options) {
  const std::vector<SweepCase> cases = casesOf(robustnessOptionsOf(options));
  py::list out;
  for (std::size_t i = 0; i < cases.size(); ++i)
    out.append(toPython({{"index", i},
                         {"seed", cases[i].seed},
                         {"noise_gray", cases[i].noise_sigma_gray},
                         {"lambda_per_s", cases[i].lambda_per_s}}));
  return out;
}

py::list sweepRuns(const py::dict& options, const py::list& indices) {
  const std::vector<SweepCase> cases = casesOf(robustnessOptionsOf(options));
  std::vector<std::size_t> chosen;
  for (const py::handle& h : indices) {
    const long i = h.cast<long>();
    if (i < 0 || i >= static_cast<long>(cases.size()))
      throw cli::UsageError("case index " + std::to_string(i) + " is outside 0.." +
                            std::to_string(cases.size() - 1));
    chosen.push_back(static_cast<std::size_t>(i));
  }
  nlohmann::json rows = nlohmann::json::array();
  runInterruptible([&](const std::atomic<bool>& cancel) {
    for (std::size_t i : chosen) {
      if (cancel) break;
      rows.push_back(runJson(i, runSweepCase(cases[i], "")));
    }
  });
  return toPython(rows);
}

py::dict sweepReport(const py::dict& options, const py::list& runs) {
  const RobustnessOptions o = robustnessOptionsOf(options);
  const std::vector<SweepCase> cases = casesOf(o);
  std::vector<std::pair<std::size_t, SweepRun>> indexed;
  for (const py::handle& h : runs) {
    const nlohmann::json j = fromPython(h);
    indexed.emplace_back(j.at("index").get<std::size_t>(), runOf(cases, j));
  }
  std::stable_sort(indexed.begin(), indexed.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<SweepRun> sorted;
  for (auto& [i, r] : indexed) sorted.push_back(std::move(r));
  std::ostringstream header;
  header << "scene: " << o.scene_path << ", " << o.dof << " d.o.f., " << o.runs << " runs per setting, seed "
         << o.seed << "\n";
  py::dict d;
  d["header"] = header.str();
  d["table"] = robustnessTable(summarizeRobustness(o, sorted));
  d["csv"] = robustnessRunsCsv(sorted);
  return d;
}

void bindSweepCalls(py::module_& m) {
  m.def("sweep_cases", &sweepCases);
  m.def("sweep_runs", &sweepRuns);
  m.def("sweep_report", &sweepReport);
}

}  // namespace gw::python

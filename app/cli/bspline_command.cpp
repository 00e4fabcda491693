// grasp-cli bspline (IMAGE | POINTS.txt) --accuracy PX [--samples M] [--json FILE|-]:
// automatic B-spline setup of a contour (thesis 4.4): control points,
// achieved accuracy, iterations, and the normalised-parameter samples (4.4.5).
#include <CLI/CLI.hpp>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bspline/bspline_fit.hpp"
#include "command.hpp"
#include "contour_input.hpp"
#include "options.hpp"
#include "perception/perception.hpp"

namespace gw::cli {
namespace {

struct BSplineOptions {
  std::vector<std::string> inputs;
  std::string json;
  int samples = 0;
  std::unique_ptr<ParameterOptions> params;  ///< perception + spline_* (BSplineFitParams::specs())
};

std::vector<ParamSpec> bsplineSpecs() {
  std::vector<ParamSpec> s = PerceptionParams::specs();
  for (const auto& b : BSplineFitParams::specs()) s.push_back(b);
  return s;
}

nlohmann::json points(const std::vector<cv::Point2d>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& p : v) a.push_back({p.x, p.y});
  return a;
}

nlohmann::json fitJson(const BSplineFitResult& r, const std::string& input, std::size_t n, int samples) {
  nlohmann::json j;
  j["input"] = input;
  j["n_points"] = n;
  j["k"] = r.k;
  j["control_points"] = points(r.spline.control);
  j["initial_control_points"] = r.initial.spans();
  j["achieved_accuracy_px"] = r.achieved_accuracy_px;
  j["converged"] = r.converged;
  j["stop_reason"] = r.stop_reason;
  nlohmann::json log = nlohmann::json::array();
  for (const auto& it : r.log)
    log.push_back({{"control_points", it.control_points},
                   {"max_error_px", it.max_error_px},
                   {"worst_at", {it.worst_at.x, it.worst_at.y}},
                   {"splits", it.splits},
                   {"deletions", it.deletions}});
  j["refinement_log"] = log;
  j["iterations"] = r.iterations;
  j["time_ms"] = r.time_ms;
  nlohmann::json ch = nlohmann::json::array();
  for (const auto& c : r.characteristic)
    ch.push_back({{"index", c.index}, {"type", name(c.type)}, {"selected", c.selected}});
  j["characteristic_points"] = ch;
  j["break_locations"] = points(r.break_locations);
  if (samples > 0) j["samples"] = points(r.spline.sample(samples));
  return j;
}

int runBSpline(const BSplineOptions& o) {
  if (o.params->listRequested()) {
    o.params->print(std::cout);
    return 0;
  }
  requirePositionals(o.inputs, 1, "missing IMAGE or POINTS.txt", "one IMAGE or POINTS.txt");
  if (o.samples < 0 || o.samples > 1000000) throw UsageError("--samples expects 0 .. 1000000");
  ParameterSet set(bsplineSpecs());
  o.params->apply(set);
  const auto contour = loadContourInput(o.inputs[0], set);
  const BSplineFitParams p = BSplineFitParams::fromParameters(set);
  const BSplineFitResult r = fitBSpline(contour, p);
  if (!o.json.empty()) writeOutput(o.json, fitJson(r, o.inputs[0], contour.size(), o.samples).dump(2) + "\n");
  if (o.json != "-")
    std::cout << o.inputs[0] << ": " << r.spline.spans() << " control points (initial " << r.initial.spans()
              << "), achieved accuracy " << r.achieved_accuracy_px << " px (desired " << p.accuracy_px << ", "
              << (r.converged ? "met" : "NOT met: " + r.stop_reason) << "), iterations " << r.iterations
              << ", time " << r.time_ms << " ms\n";
  return 0;
}

Runner defineBSpline(CLI::App& app) {
  auto o = std::make_shared<BSplineOptions>();
  app.add_option("INPUT", o->inputs, "image or points file (one 'x y' per line)");
  app.add_option("--samples", o->samples, "with --json: also M points sampled at u = i/M")->type_name("M");
  app.add_option("--json", o->json, "write the result as JSON to FILE (- for stdout)")->type_name("FILE|-");
  o->params = std::make_unique<ParameterOptions>(app, bsplineSpecs());
  o->params->alias("accuracy", "spline_accuracy_px");
  o->params->alias("iterations", "spline_max_iterations");
  return [o] { return runBSpline(*o); };
}

const Registration bsplineCommand{"bspline", "automatic B-spline setup of a contour (thesis 4.4)",
                                  &defineBSpline};

}  // namespace
}  // namespace gw::cli

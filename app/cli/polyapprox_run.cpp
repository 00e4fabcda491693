#include "polyapprox_run.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "options.hpp"
#include "polygon/polygon_baselines.hpp"

namespace gw::cli {
namespace {

PolygonGaParams gaParams(const PolyapproxOptions& o, std::size_t n) {
  PolygonGaParams p;
  if (o.vertices > 0) {  // minimum error within a vertex budget
    p.evaluation = PolygonEvaluation::ErrorNd;
    p.error = PolygonErrorFunction::E2;
    p.nd_threshold = o.vertices;
  } else if (o.max_error > 0) {  // fewest vertices within an error budget
    p.evaluation = PolygonEvaluation::NdError;
    p.error = PolygonErrorFunction::EInf;
    p.error_threshold = o.max_error;
  }
  if (!o.error.empty()) p.error = polygonErrorFunctionFromName(o.error);
  p.initial = gaInitialPopulationFromName(o.init);
  p.ga.stop = gaStopCriterionFromName(o.stop);
  p.ga.population = o.population;
  p.ga.max_generations = o.generations;
  p.ga.seed = o.seed;
  p.ga.threads = o.threads;
  (void)n;
  return p;
}

}  // namespace

PolygonApprox runPolyapprox(const std::vector<cv::Point2d>& points, const PolyapproxOptions& o) {
  if (o.vertices > 0 && o.max_error > 0) throw UsageError("give --vertices or --max-error, not both");
  if (o.vertices < 0 || o.max_error < 0) throw UsageError("--vertices and --max-error must be positive");
  const int n = static_cast<int>(points.size());
  if (o.vertices > n)
    throw UsageError("--vertices " + std::to_string(o.vertices) + " exceeds the contour's " +
                     std::to_string(n) + " points");
  if (o.population < 2 || o.population > 100000) throw UsageError("--population expects 2 .. 100000");
  if (o.generations < 0 || o.generations > 1000000) throw UsageError("--generations expects 0 .. 1000000");
  if (o.threads < 1 || o.threads > 2) throw UsageError("--threads expects 1 or 2");
  if (o.method == "ga") return approximatePolygonGa(points, gaParams(o, points.size()));
  if (o.method == "optimal") {
    if (o.max_error > 0) return optimalPolygonForError(points, o.max_error);
    const int m = o.vertices > 0 ? o.vertices : std::max(3, n / 5);
    if (m < 3) throw UsageError("--vertices must be >= 3 for the optimal polygon");
    return optimalPolygon(points, m);
  }
  if (o.method == "dp") {
    if (o.vertices > 0) return douglasPeuckerVertices(points, o.vertices);
    return douglasPeucker(points, o.max_error > 0 ? o.max_error : 1.0);
  }
  throw UsageError("--method expects ga, optimal or dp, got '" + o.method + "'");
}

nlohmann::json polyapproxJson(const PolygonApprox& a, const std::string& input, std::size_t n_points) {
  nlohmann::json j;
  j["input"] = input;
  j["method"] = a.method;
  j["n_points"] = n_points;
  j["vertices"] = a.vertices;
  j["n_d"] = a.errors.n_d;
  j["e2_px2"] = a.errors.e2_px2;
  j["einf_px"] = a.errors.einf_px;
  j["eo"] = a.errors.eo;
  j["time_ms"] = a.time_ms;
  if (a.method == "ga") {
    j["generations"] = a.generations;
    j["stop_reason"] = a.stop_reason;
    nlohmann::json h = nlohmann::json::array();
    for (const auto& g : a.history) h.push_back({{"best", g.best}, {"mean", g.mean}});
    j["fitness"] = h;
  }
  return j;
}

std::string polyapproxSummary(const PolygonApprox& a, const std::string& input) {
  std::ostringstream s;
  s << input << ": " << a.method << " n_d " << a.errors.n_d << " of " << a.errors.n_points << ", E2 "
    << a.errors.e2_px2 << " px^2, Einf " << a.errors.einf_px << " px, Eo " << a.errors.eo;
  if (a.method == "ga") s << ", generations " << a.generations << " (" << a.stop_reason << ")";
  s << ", time " << a.time_ms << " ms";
  return s.str();
}

}  // namespace gw::cli

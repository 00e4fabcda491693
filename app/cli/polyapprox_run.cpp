#include "polyapprox_run.hpp"

#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "options.hpp"
#include "perception/perception.hpp"
#include "polygon/polygon_baselines.hpp"

namespace gw::cli {
std::vector<ParamSpec> polyapproxSpecs() {
  std::vector<ParamSpec> s = PerceptionParams::specs();
  for (const auto& g : PolygonGaParams::specs()) s.push_back(g);
  return s;
}

void applyPolyapproxPresets(const PolyapproxOptions& o, ParameterSet& set) {
  if (o.vertices > 0 && o.max_error > 0) throw UsageError("give --vertices or --max-error, not both");
  if (o.vertices < 0 || o.max_error < 0) throw UsageError("--vertices and --max-error must be positive");
  if (o.setting == "thesis")
    PolygonGaParams::thesisSetting().toParameters(set);
  else if (o.setting != "improved")
    throw UsageError("--setting expects thesis or improved, got '" + o.setting + "'");
  if (o.vertices > 0) {  // minimum error within a vertex budget
    set.set("ga_evaluation", std::string("error_nd"));
    set.set("ga_error", std::string("e2"));
    set.set("ga_nd_threshold", static_cast<std::int64_t>(o.vertices));
  } else if (o.max_error > 0) {  // fewest vertices within an error budget
    set.set("ga_evaluation", std::string("nd_error"));
    set.set("ga_error", std::string("einf"));
    set.set("ga_error_threshold", o.max_error);
  }
}

PolygonApprox runPolyapprox(const std::vector<cv::Point2d>& points, const PolyapproxOptions& o,
                            const PolygonGaParams& ga) {
  const int n = static_cast<int>(points.size());
  if (o.vertices > n)
    throw UsageError("--vertices " + std::to_string(o.vertices) + " exceeds the contour's " +
                     std::to_string(n) + " points");
  if (o.method == "ga") return approximatePolygonGa(points, ga);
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
  if (a.method == "optimal") j["exact"] = a.exact, j["starts_tried"] = a.starts_tried;
  if (a.method == "ga") {
    j["generations"] = a.generations;
    j["stop_reason"] = a.stop_reason;
    j["improvement"] = a.improvement;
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
  if (a.method == "ga")
    s << ", generations " << a.generations << " (" << a.stop_reason << "), improvement " << a.improvement;
  s << ", time " << a.time_ms << " ms";
  return s.str();
}

}  // namespace gw::cli

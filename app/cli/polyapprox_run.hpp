#pragma once
// Logic of grasp-cli polyapprox (plain functions, tested through the CLI).
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "common/parameters.hpp"
#include "polygon/polygon_ga.hpp"

namespace gw::cli {

class ParameterOptions;

struct PolyapproxOptions {
  std::vector<std::string> inputs;
  std::string method = "ga", json, setting = "improved";
  int vertices = 0;                          ///< 0 = not given
  double max_error = 0;                      ///< 0 = not given
  std::unique_ptr<ParameterOptions> params;  ///< perception + the GA's ga_* (PolygonGaParams::specs())
};

/// The parameters polyapprox reads: perception (images) and the GA's.
std::vector<ParamSpec> polyapproxSpecs();
/// Presets written into `set` before the command line's parameters: --setting thesis
/// (table 4.5, no improvement), then --vertices (error_nd() on E2, T_nd = N) or
/// --max-error (nd_error() on Einf, T_E = E). UsageError for inconsistent options.
void applyPolyapproxPresets(const PolyapproxOptions& o, ParameterSet& set);
/// Runs the selected method. UsageError for inconsistent options.
PolygonApprox runPolyapprox(const std::vector<cv::Point2d>& points, const PolyapproxOptions& o,
                            const PolygonGaParams& ga);
nlohmann::json polyapproxJson(const PolygonApprox& a, const std::string& input, std::size_t n_points);
std::string polyapproxSummary(const PolygonApprox& a, const std::string& input);

}  // namespace gw::cli

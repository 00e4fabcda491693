#pragma once
// Logic of grasp-cli polyapprox (plain functions, tested through the CLI).
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "polygon/polygon_ga.hpp"

namespace gw::cli {

class ParameterOptions;

struct PolyapproxOptions {
  std::vector<std::string> inputs;
  std::string method = "ga", json, error, init = "random", stop = "generations";
  int vertices = 0;      ///< 0 = not given
  double max_error = 0;  ///< 0 = not given
  int population = 500, generations = 100, threads = 1;
  unsigned long long seed = 1;
  std::unique_ptr<ParameterOptions> params;
};

/// Runs the selected method. UsageError for inconsistent options.
PolygonApprox runPolyapprox(const std::vector<cv::Point2d>& points, const PolyapproxOptions& o);
nlohmann::json polyapproxJson(const PolygonApprox& a, const std::string& input, std::size_t n_points);
std::string polyapproxSummary(const PolygonApprox& a, const std::string& input);

}  // namespace gw::cli

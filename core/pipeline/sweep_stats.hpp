#pragma once
// Small statistics shared by the Monte-Carlo experiments (robustness_sweep, search_robustness).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace gw::sweep_stats {

/// `v` printed with %g (shortest of fixed / exponent form), for the text tables.
inline std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// The q-quantile (0..1) of the finite values of `v`, by linear interpolation between order
/// statistics; NaN if none is finite.
inline double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos)), hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

/// Counts as "key=count;key=count" in key order ("" when empty), for the tables' last column.
inline std::string countsText(const std::map<std::string, int>& counts) {
  std::string out;
  for (const auto& [k, v] : counts) out += (out.empty() ? "" : ";") + k + "=" + std::to_string(v);
  return out;
}

}  // namespace gw::sweep_stats

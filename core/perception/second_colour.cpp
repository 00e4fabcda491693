#include "perception/second_colour.hpp"

#include <algorithm>
#include <cstddef>

namespace gw {

DistanceSpread distanceSpread(std::vector<float>& d) {
  DistanceSpread s;
  if (d.empty()) return s;
  std::sort(d.begin(), d.end());
  const auto q = [&](double f) {
    return static_cast<double>(d[static_cast<std::size_t>(f * static_cast<double>(d.size() - 1) + 0.5)]);
  };
  double sum = 0;
  for (const float x : d) sum += x;
  s.mean = sum / static_cast<double>(d.size());
  s.median = q(0.5);
  s.spread = s.median > 0 ? (q(0.75) - q(0.25)) / s.median : 1e9;
  return s;
}

bool isSecondColour(const DistanceSpread& s, double threshold_sigma) {
  if (!(threshold_sigma > 0) || !(s.median > 0)) return false;
  return (s.median >= 1.5 * threshold_sigma && s.spread <= 0.4) || s.median >= 6 * threshold_sigma ||
         (s.mean >= 3 * threshold_sigma && s.spread <= 0.7);
}

}  // namespace gw

#pragma once
// A curve-fit check shared by the B-spline tests.
#include <algorithm>
#include <opencv2/core.hpp>
#include <vector>

namespace gw::test {

/// Largest distance from the points of `a` to the closed polyline `b`, px.
inline double oneSidedDistance(const std::vector<cv::Point2d>& a, const std::vector<cv::Point2d>& b) {
  double worst = 0;
  for (const auto& p : a) {
    double best = 1e18;
    for (std::size_t i = 0; i < b.size(); ++i) {
      const cv::Point2d u = b[i], d = b[(i + 1) % b.size()] - u;
      const double t = std::clamp((p - u).dot(d) / std::max(d.dot(d), 1e-12), 0.0, 1.0);
      best = std::min(best, cv::norm(p - (u + t * d)));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

}  // namespace gw::test

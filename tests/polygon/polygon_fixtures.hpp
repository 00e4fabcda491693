#pragma once
// Synthetic closed contours for the polygon tests.
#include <cmath>
#include <opencv2/core.hpp>
#include <random>
#include <vector>

namespace gw::test {

/// Points along the closed polygon `corners`, `step_px` apart on each edge
/// (each corner is a contour point); `corner_index` receives their indices.
inline std::vector<cv::Point2d> sampledPolygon(const std::vector<cv::Point2d>& corners, double step_px,
                                               std::vector<int>* corner_index = nullptr) {
  std::vector<cv::Point2d> pts;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const cv::Point2d a = corners[i], b = corners[(i + 1) % corners.size()];
    const int steps = std::max(1, static_cast<int>(std::round(cv::norm(b - a) / step_px)));
    if (corner_index) corner_index->push_back(static_cast<int>(pts.size()));
    for (int k = 0; k < steps; ++k) pts.push_back(a + (b - a) * (static_cast<double>(k) / steps));
  }
  return pts;
}

/// A random star-shaped closed contour of n points around (100, 100): radius
/// 40 px modulated by a few seeded harmonics plus +-0.5 px noise.
inline std::vector<cv::Point2d> randomContour(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> amp(-6, 6), phase(0, 6.283), noise(-0.5, 0.5);
  double a[4], ph[4];
  for (int k = 0; k < 4; ++k) a[k] = amp(rng), ph[k] = phase(rng);
  std::vector<cv::Point2d> pts;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    double r = 40;
    for (int k = 0; k < 4; ++k) r += a[k] * std::cos((k + 2) * t + ph[k]);
    r += noise(rng);
    pts.emplace_back(100 + r * std::cos(t), 100 + r * std::sin(t));
  }
  return pts;
}

}  // namespace gw::test

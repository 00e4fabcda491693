#include "execution/polygon_material.hpp"

namespace gw {

bool insidePolygon(const std::vector<cv::Point2d>& poly, cv::Point2d p) {
  const std::size_t n = poly.size();
  if (n < 3) return false;
  bool in = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const cv::Point2d a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) in = !in;
    }
  }
  return in;
}

bool insideMaterial(const std::vector<std::vector<cv::Point2d>>& contours, cv::Point2d p) {
  bool in = false;
  for (const auto& c : contours)
    if (insidePolygon(c, p)) in = !in;
  return in;
}

}  // namespace gw

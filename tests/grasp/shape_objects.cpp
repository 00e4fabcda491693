#include "grasp/shape_objects.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "perception/contour_ops.hpp"

namespace gw::test {

std::vector<cv::Point2d> samplePolyline(const std::vector<cv::Point2d>& poly, double spacing) {
  std::vector<cv::Point2d> out;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const cv::Point2d a = poly[i], b = poly[(i + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    const int steps = std::max(1, static_cast<int>(std::lround(len / spacing)));
    for (int s = 0; s < steps; ++s) out.push_back(a + (b - a) * (static_cast<double>(s) / steps));
  }
  return out;
}

std::vector<cv::Point2d> circlePolygon(cv::Point2d c, double r, int n) {
  std::vector<cv::Point2d> out;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * CV_PI * i / n;  // increasing angle with v down = clockwise on screen
    out.emplace_back(c.x + r * std::cos(t), c.y + r * std::sin(t));
  }
  return out;
}

ObjectDescription makeObject(const std::vector<cv::Point2d>& outer,
                             const std::vector<std::vector<cv::Point2d>>& holes, double spacing, int m) {
  ObjectDescription obj;
  auto add = [&](std::vector<cv::Point2d> poly, bool external) {
    if (poly.size() >= 3 && (signedAreaScreen(poly) > 0) != external) std::reverse(poly.begin(), poly.end());
    Contour c;
    c.points = samplePolyline(poly, spacing);
    c.reference = mSampleIndices(c.points.size(), m);
    c.external = external;
    obj.contours.push_back(std::move(c));
  };
  add(outer, true);
  for (const auto& h : holes) add(h, false);
  std::vector<std::vector<cv::Point2d>> polys;
  for (const auto& c : obj.contours) polys.push_back(c.points);
  obj.moments = polygonMoments(polys, 0.0);
  std::vector<cv::Point> ip;
  for (const auto& p : obj.contours.front().points) ip.emplace_back(cvRound(p.x), cvRound(p.y));
  obj.bounding_box = cv::boundingRect(ip);
  return obj;
}

}  // namespace gw::test

#pragma once
// Small plane-geometry helpers shared by the stages (image pixels, u right,
// v down; see perception/object_description.hpp).
#include <cmath>
#include <opencv2/core.hpp>

namespace gw {

constexpr double kRadToDeg = 180.0 / CV_PI;  ///< deg = rad * kRadToDeg
constexpr double kDegToRad = CV_PI / 180.0;  ///< rad = deg * kDegToRad

/// z of the cross product a x b: a.x b.y - a.y b.x (> 0 when b is clockwise on screen from a).
inline double cross(cv::Point2d a, cv::Point2d b) { return a.x * b.y - a.y * b.x; }

/// v / |v|; (0, 0) when |v|^2 <= 1e-24 (a null vector has no direction).
inline cv::Point2d unit(cv::Point2d v) {
  const double l2 = v.x * v.x + v.y * v.y;
  return l2 > 1e-24 ? v * (1.0 / std::sqrt(l2)) : cv::Point2d(0, 0);
}

/// Signed angle (deg, (-180, 180]) from a to b, positive from +u towards +v.
inline double signedAngleDeg(cv::Point2d a, cv::Point2d b) {
  return std::atan2(cross(a, b), a.dot(b)) * kRadToDeg;
}

}  // namespace gw

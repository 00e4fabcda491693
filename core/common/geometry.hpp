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

/// |angle| (deg, [0, 180]) of a vector whose dot and cross products with a reference
/// direction are c and s: atan2(|s|, c) by a degree-11 polynomial atan (error < 1e-3 deg,
/// checked in tests/grasp/curvature_test.cpp); 0 for c = s = 0. The grasp search's hot loop.
inline double fastAngleDeg(double c, double s) {
  s = std::abs(s);
  const double ac = std::abs(c);
  if (s == 0 && ac == 0) return 0.0;
  const bool swap = s > ac;
  const double z = swap ? ac / s : s / ac, z2 = z * z;
  double t =
      z * (0.99997726 +
           z2 * (-0.33262347 + z2 * (0.19354346 + z2 * (-0.11643287 + z2 * (0.05265332 - 0.01172120 * z2)))));
  if (swap) t = CV_PI / 2 - t;
  if (c < 0) t = CV_PI - t;
  return t * kRadToDeg;
}

/// std::min / std::max of two doubles (the same result: b < a ? b : a, a < b ? b : a) by
/// value: a running minimum in a loop stays in a register (std::min's reference result
/// can keep it in memory, a store and a reload per step).
inline double minOf(double a, double b) { return b < a ? b : a; }
inline double maxOf(double a, double b) { return a < b ? b : a; }

}  // namespace gw

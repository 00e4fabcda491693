#pragma once
// Test shapes for the execution simulator: polygons in px (v down) and helpers
// to run one grasp with a px gripper.
#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "common/geometry.hpp"
#include "execution/execution.hpp"

namespace gw::test {

/// Where the test shapes are centred (px).
inline const cv::Point2d kC(200, 200);

/// Square of side `side` centred at c, turned by angle_deg (from +u towards +v).
inline std::vector<cv::Point2d> squarePoly(cv::Point2d c, double side, double angle_deg) {
  const double a = angle_deg * kDegToRad, h = side / 2;
  std::vector<cv::Point2d> out;
  for (const cv::Point2d p : {cv::Point2d(-h, -h), cv::Point2d(h, -h), cv::Point2d(h, h), cv::Point2d(-h, h)})
    out.push_back(c +
                  cv::Point2d(std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y));
  return out;
}

inline std::vector<cv::Point2d> discPoly(cv::Point2d c, double r, int n = 720) {
  std::vector<cv::Point2d> out;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * CV_PI * i / n;
    out.push_back(c + r * cv::Point2d(std::cos(a), std::sin(a)));
  }
  return out;
}

/// Isosceles trapezoid symmetric about the vertical line through c: top side
/// (v = c.v - height/2) wider than the bottom one, both side faces inclined by
/// face_deg from the vertical (their normals at face_deg from +-u).
inline std::vector<cv::Point2d> trapezoidPoly(cv::Point2d c, double top_width, double height,
                                              double face_deg) {
  const double h = height / 2, dt = height * std::tan(face_deg * kDegToRad);
  const double wt = top_width / 2, wb = wt - dt;
  return {c + cv::Point2d(-wt, -h), c + cv::Point2d(wt, -h), c + cv::Point2d(wb, h), c + cv::Point2d(-wb, h)};
}

/// A U open towards -v: arms of width `arm` and height `height`, inner gap `gap`, base `base` thick.
inline std::vector<cv::Point2d> uPoly(cv::Point2d c, double gap, double arm, double height, double base) {
  const double gi = gap / 2, go = gi + arm, h = height / 2;
  return {c + cv::Point2d(-go, -h),      c + cv::Point2d(-gi, -h), c + cv::Point2d(-gi, h - base),
          c + cv::Point2d(gi, h - base), c + cv::Point2d(gi, -h),  c + cv::Point2d(go, -h),
          c + cv::Point2d(go, h),        c + cv::Point2d(-go, h)};
}

inline GripperProfile pxGripper(double jaw_width, double max_opening = 10000, double min_opening = 0) {
  GripperProfile g;
  g.jaw_width = jaw_width;
  g.max_opening = max_opening;
  g.min_opening = min_opening;
  g.clearance = 5;
  return g;
}

inline ExecutionResult runGrasp(const std::vector<std::vector<cv::Point2d>>& contours, cv::Point2d c,
                                double angle_deg, double opening, double jaw_width, double mu) {
  ExecutionParams p;
  p.mu = mu;
  return simulateExecution(ExecutionObject{contours}, {c, angle_deg, opening}, pxGripper(jaw_width), p);
}

}  // namespace gw::test

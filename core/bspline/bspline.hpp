#pragma once
// Closed uniform quadratic B-splines (thesis 4.4).
//
// Control points Q_0 ... Q_{n-1} (px, image frame), cyclic. Span j (of n) is
// influenced by the three control points Q_{j-1}, Q_j, Q_{j+1} (thesis 4.4.2, refinement step):
//   S_j(t) = (1-t)^2/2 Q_{j-1} + (1/2 + t - t^2) Q_j + t^2/2 Q_{j+1},  t in [0, 1]
// It starts at the knot m_j = (Q_{j-1} + Q_j)/2 with tangent Q_j - Q_{j-1} and
// ends at m_{j+1}; consecutive spans join with C1 continuity. The normalised
// parameter u in [0, 1) covers the closed curve: span floor(u n), t = frac(u n)
// (4.4.5: sampling with a normalised parameter).
#include <opencv2/core.hpp>
#include <vector>

namespace gw {

struct QuadraticBSpline {
  std::vector<cv::Point2d> control;  ///< Q_j, px

  int spans() const { return static_cast<int>(control.size()); }
  /// Point of span j at t in [0, 1] (j taken cyclically).
  cv::Point2d spanPoint(int j, double t) const;
  /// dS_j/dt at t (px per unit of t).
  cv::Point2d spanTangent(int j, double t) const;
  /// Point at the normalised parameter u (taken modulo 1).
  cv::Point2d at(double u) const;
  /// Tangent dS/du direction at u (unnormalised).
  cv::Point2d tangentAt(double u) const;
  /// Knot m_j = (Q_{j-1} + Q_j) / 2 where span j starts.
  cv::Point2d knot(int j) const;
  /// `count` points at u = i / count, i = 0 .. count-1 (the list of points of 4.4.5).
  std::vector<cv::Point2d> sample(int count) const;
  /// Densely sampled closed polyline, about `step_px` apart along each span.
  std::vector<cv::Point2d> polyline(double step_px) const;
};

/// The spline with every control point mapped by p -> s R(theta) p + t (a
/// similarity of the image plane); its samples at a given u are mapped the same way.
QuadraticBSpline transformed(const QuadraticBSpline& s, const cv::Matx23d& similarity);

/// Intersection of the lines p + a d and q + b e; false if (nearly) parallel.
bool intersectLines(cv::Point2d p, cv::Point2d d, cv::Point2d q, cv::Point2d e, cv::Point2d& out,
                    double* a = nullptr, double* b = nullptr);

}  // namespace gw

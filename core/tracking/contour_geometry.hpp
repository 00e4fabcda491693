#pragma once
// Geometry on contours used by the grasp translation (thesis 5.3): polygon
// moments (for the inertia-axis sign), the intersection of a grasp line with
// the contours of an object, arc-length resampling and the curvature function.
//
// Image frame: u right, v down, px. Contours follow the convention of
// perception/object_description.hpp (external contour clockwise on screen, so
// its shoelace area in (u, v) is POSITIVE; holes are negative).
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "perception/object_description.hpp"

namespace gw {

/// Normalized third-order moment of the region along the direction `axis`
/// (unit vector) through `centroid`:  s = (M3/A) / (M2/A)^{3/2}, with
/// Mk = integral over the region of ((p - centroid) . axis)^k dA.
/// The sign tells which end of the axis the mass is skewed away from; it is
/// used to resolve the 180 deg ambiguity of the minimum-inertia axis.
/// Dimensionless; 0 for a shape symmetric about the perpendicular axis.
double axisSkewness(const ObjectDescription& obj, cv::Point2d centroid, cv::Point2d axis);

/// An intersection of a line with a contour segment.
struct ContourHit {
  LocationCoord loc;     ///< nearest vertex of the complete point list
  cv::Point2d point_px;  ///< exact intersection on the polyline
  double t = 0;          ///< line parameter: point = a + t (b - a)
};

/// All intersections of the infinite line through a and b (a != b) with every
/// closed contour of `obj`, sorted by t. Coincident hits (a line through a
/// vertex) are merged.
std::vector<ContourHit> lineContourIntersections(const ObjectDescription& obj, cv::Point2d a, cv::Point2d b);

/// The two distinct intersections of the line (a, b) with the contours that
/// are closest to a and b respectively (the pair minimizing |h1 - a| + |h2 - b|),
/// or nullopt when the line meets the contours fewer than twice
/// (thesis 5.3.3: "at least, there should be two intersections").
std::optional<std::pair<ContourHit, ContourHit>> nearestHitPair(const ObjectDescription& obj, cv::Point2d a,
                                                                cv::Point2d b,
                                                                double min_separation_px = 1.0);

/// A closed contour resampled at n points equally spaced in arc length,
/// starting at points[0]. `source_index[k]` is the fractional index into the
/// original list (i + fraction along segment i -> i+1).
struct ResampledContour {
  std::vector<cv::Point2d> points;
  std::vector<double> source_index;
  double perimeter_px = 0;
};
ResampledContour resampleByArcLength(const std::vector<cv::Point2d>& contour, int n);

/// Position at fractional (cyclic) index s on a closed polyline.
cv::Point2d pointAtFractionalIndex(const std::vector<cv::Point2d>& contour, double s);

/// Signed turning angle, rad, at every point of a closed, equally sampled curve:
/// kappa_k = angle from (q_k - q_{k-w}) to (q_{k+w} - q_k), positive when the
/// curve turns towards +v from +u (clockwise on screen, i.e. a convex corner of
/// an external contour). Range (-pi, pi]. w >= 1.
std::vector<double> turningAngles(const std::vector<cv::Point2d>& q, int w);

}  // namespace gw

#pragma once
// Synthetic object descriptions and known transforms for the tracking tests.
#include <opencv2/core.hpp>
#include <random>
#include <vector>

#include "perception/object_description.hpp"
#include "tracking/translation.hpp"

namespace gw::test {

/// Description of a polygon (external, any orientation) with optional holes,
/// edges densified to about `spacing_px`, moments from the polygon (exact).
ObjectDescription describePolygon(const std::vector<cv::Point2d>& outline,
                                  const std::vector<std::vector<cv::Point2d>>& holes = {},
                                  double spacing_px = 1.0);
/// Description of the largest white blob of a mask: pixel contour (cv::findContours),
/// cyclic Gaussian smoothing of sigma_px (0 = none), moments of the smoothed polygon.
ObjectDescription describeMask(const cv::Mat1b& mask, double sigma_px = 1.0);

/// Asymmetric test shapes centred near (0, 0), about 100-200 px across.
std::vector<std::vector<cv::Point2d>> syntheticShapes();
/// Smooth blob r(phi) = r0 (1 + 0.25 cos 2phi + 0.12 cos(3phi + 1) + 0.05 cos 5phi).
std::vector<cv::Point2d> blob(double r0, int n = 360);

cv::Point2d apply(const cv::Matx33d& h, cv::Point2d p);
std::vector<cv::Point2d> apply(const cv::Matx33d& h, const std::vector<cv::Point2d>& v);
/// Similarity: rotation (-180, 180] deg, scale [s_lo, s_hi], then translation to `centre`.
cv::Matx33d randomSimilarity(std::mt19937& rng, cv::Point2d centre, double s_lo = 0.7, double s_hi = 1.4);
/// Plane-induced homography: the plane z = 0 seen by a pinhole camera (focal f_px)
/// tilted by up to tilt_deg about a random in-plane axis, rotated in plane, centred.
cv::Matx33d randomPerspective(std::mt19937& rng, cv::Point2d centre, double tilt_deg = 30, double f_px = 800);

/// A grasp on `obj`: the two intersections of a line through the centroid (offset
/// by offset_px across it) at angle angle_deg with the external contour (farthest pair).
GraspPoints graspAcross(const ObjectDescription& obj, double angle_deg, double offset_px = 0);

/// Error statistics.
double median(std::vector<double> v);
double percentile(std::vector<double> v, double q);

}  // namespace gw::test

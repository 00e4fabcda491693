#pragma once
// Test helper: ObjectDescriptions built directly from synthetic polygons,
// sampled densely (1 px) in the project's orientation (object on the right of
// travel), with m-sampled reference points and exact polygon moments.
#include <opencv2/core.hpp>
#include <vector>

#include "perception/object_description.hpp"

namespace gw::test {

/// Points along the closed polygon `poly` every `spacing_px` (vertices kept).
std::vector<cv::Point2d> samplePolyline(const std::vector<cv::Point2d>& poly, double spacing_px = 1.0);
/// Regular polygon approximating a circle (n vertices), clockwise on screen.
std::vector<cv::Point2d> circlePolygon(cv::Point2d c, double r, int n = 360);
/// Object with external contour `outer` and holes `holes` (orientations fixed
/// as needed), sampled every spacing_px, reference every m points, moments exact.
ObjectDescription makeObject(const std::vector<cv::Point2d>& outer,
                             const std::vector<std::vector<cv::Point2d>>& holes = {}, double spacing_px = 1.0,
                             int m = 3);

}  // namespace gw::test

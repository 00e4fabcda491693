#pragma once
// Even-odd material of a set of polygons (execution.hpp's ExecutionObject):
// a point is material when a ray from it crosses the contours an odd number
// of times, so an outer contour with its holes needs no orientation.
#include <opencv2/core.hpp>
#include <vector>

namespace gw {

/// Crossing-number test of p against one closed polygon (false for < 3 points).
bool insidePolygon(const std::vector<cv::Point2d>& poly, cv::Point2d p);
/// p inside an odd number of `contours`.
bool insideMaterial(const std::vector<std::vector<cv::Point2d>>& contours, cv::Point2d p);

}  // namespace gw

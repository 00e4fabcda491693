#pragma once
// The contour a contour-representation command works on (polyapprox, bspline):
// a points file ("x y" per line, polygon/points_file.hpp) or an image, whose
// selected object's external contour (perception, thesis 4.2) is used.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/parameters.hpp"

namespace gw::cli {

/// Points of the contour in `path`; `perception` holds the perception parameters
/// for images. Throws InputError naming the file (unreadable, malformed line,
/// no object in the image).
std::vector<cv::Point2d> loadContourInput(const std::string& path, const ParameterSet& perception);

}  // namespace gw::cli

#pragma once
// Contour points files: one "x y" pair of numbers per line (px, image frame,
// u right, v down), a closed curve, as ../shared/data/tehchin_curves/*.dat.
// Blank lines and lines starting with '#' are skipped.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace gw {

/// Reads a points file. Throws InputError naming the file and the line
/// ("curve.txt: line 7: expected two numbers 'x y', got '12 abc'") for a
/// malformed line, a missing/unreadable file, or fewer than 3 points.
std::vector<cv::Point2d> loadPointsFile(const std::string& path);

/// True when `path` names a points file by its extension (.txt, .dat, .pts, .xy).
bool isPointsFileName(const std::string& path);

}  // namespace gw

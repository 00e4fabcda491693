#pragma once
// Border following of a binary mask (Suzuki & Abe 1985, "Topological structural
// analysis of digitized binary images by border following"), the algorithm behind
// cv::findContours and the extraction step of thesis 4.2.2.
//
// Why not cv::findContours itself: on the lab path (a 640x480 mask) it spends most
// of its time before following any border: a padded copy of the mask, a 0/1
// threshold that wakes OpenCV's thread pool, and a byte-by-byte raster scan.
// Here the 0/1 padded copy is one vectorized pass into a per-thread buffer that also
// finds each row's foreground span (the scan looks only there: outside it the pixels
// stay 0), and the raster scan skips runs of equal pixels 64 at a time
// (tests/benchmarks/perception_stages.cpp: BM_FollowBorders vs BM_FindContoursOnly).
#include <opencv2/core.hpp>
#include <vector>

namespace gw {

/// The borders of the 8-connected components of `mask` (non-zero = foreground) and of
/// their holes (4-connected zero regions that do not reach the image border), as
/// cv::findContours(mask, contours, hierarchy, RETR_CCOMP, CHAIN_APPROX_NONE) gives
/// them: the same points (every border pixel, px, image frame), from the same start
/// pixel, in the same direction and in the same order, with the same two-level
/// hierarchy (`hierarchy[i]` = next, previous, first hole, enclosing outer border;
/// -1 = none). tests/perception/border_following_test.cpp checks the equality on
/// random masks of many densities and sizes.
///
/// Conventions (those of cv::findContours): outer borders are listed last-found first,
/// each followed by its holes, last-found first; an outer border starts at its
/// component's first pixel in raster order and runs counter-clockwise on screen (y
/// down); a hole's border starts at the foreground pixel left of the hole's first
/// pixel and runs clockwise. A component inside a hole is again an outer border (no
/// parent). An empty mask gives no border.
void followBorders(const cv::Mat1b& mask, std::vector<std::vector<cv::Point>>& contours,
                   std::vector<cv::Vec4i>& hierarchy);

}  // namespace gw

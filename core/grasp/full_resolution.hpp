#pragma once
// The grasp points of a search run on a working-resolution perception
// (perception/working_resolution.hpp) refined on the full image, where it matters: around
// each selected contact p_i (mapped to full-resolution pixels), the image is thresholded
// in a square window of half side R = r_w + m (the perception's threshold and polarity),
// its object borders are followed and smoothed as perception does (extractObjectsInWindow),
// and the contour points within r_w of p_i are the contacts tried, with
//   r_w = 3 / s + finger_width_px     (s the working scale: the working contour's points
//                                      are 1/s px apart, its optimum within a few of them),
//   m   = 1.5 (k + 3 sigma) + 4 px    (the curvature's k neighbours and the smoothing's
//                                      support stay inside the window).
// Curvature, normals and flat runs are computed on the window's contours at full
// resolution (k from finger_width_px and the spacing of the full contour, estimated as the
// working contour's in working pixels: a chain's mean step depends on its directions, not
// on the scale); every pair of tried contacts is
// scored with the search's score (pair_score.hpp: failed criteria, then quality, Q_gap
// included, the object's moments from the working resolution) and the best one replaces
// the selected grasp's points, normals and evaluation (evaluateMeasures); while the best pair
// lies in the outer half of a window (the optimum slides along a straight edge), both windows
// are moved to it and searched again (at most 8 times). Its location
// (p1_loc, p2_loc) stays the working contour's point it came from. Only the threshold
// segmentation of an 8-bit image is refined (the border model's mask has no full-size
// equivalent); otherwise the grasp is left as found, and the message says why.
#include <opencv2/core.hpp>

#include "grasp/grasp.hpp"
#include "perception/perception.hpp"

namespace gw {

/// What the refinement did (for the message and the JSON).
struct FullResolutionRefinement {
  bool applied = false;
  double moved1_px = 0, moved2_px = 0;  ///< how far each contact moved from its mapped point
  std::string message;                  ///< "" when not applicable (full-resolution perception)
};

/// Refines res's selected grasp on `image` (the full-size input perceived as `per`).
/// Nothing when per.working_scale >= 1 or nothing is selected.
FullResolutionRefinement refineAtFullResolution(const cv::Mat& image, const PerceptionResult& per,
                                                const PerceptionParams& pp, const GraspParams& gp,
                                                GraspSearchResult& res);

}  // namespace gw

#pragma once
// Grasp translation through a homography between the external contours of two
// views of a planar object (thesis 5.3.3; 6 d.o.f.).
//
//   1. correspondences: curvature peaks of the reference external contour
//      matched on the target one (curvature_matching.hpp); 4 in the thesis,
//      more with `points` > 4;
//   2. H with x_t ~ H x_r (homogeneous px): exact from 4 points, least squares
//      (or cv::findHomography RANSAC with `ransac`) from more;
//   3. optional refinement (`refine_iterations` > 0, not in the thesis): the
//      resampled reference contour mapped by H is paired with the closest
//      target contour points and H re-estimated from all pairs;
//   4. p'_i = H p_gi, the line p'_1 p'_2 intersected with the target contours,
//      the intersections nearest p'_1 and p'_2 kept (so the points lie on a contour).
//
// Failures (never a wrong grasp silently): fewer than 4 peaks or matches
// (TooFewCorrespondences), matches out of cyclic order
// (InconsistentCorrespondences), three collinear correspondences, an empty or
// singular H, an H that mirrors the contour, maps it across the horizon line,
// or fits it poorly (fit_error > max_fit_error_rel * sqrt(target area))
// (DegenerateHomography), and a translated line missing the contour.
#include "tracking/curvature_matching.hpp"
#include "tracking/translation.hpp"

namespace gw {

struct HomographyTranslatorParams {
  CurvatureMatchParams matching;  ///< matching.count = number of correspondences (>= 4)
  bool ransac = false;            ///< robust estimation with more than 4 correspondences
  double ransac_threshold_px = 3.0;
  int refine_iterations = 0;        ///< closest-point refinement passes (0 = thesis method)
  double max_fit_error_rel = 0.05;  ///< fit error limit relative to sqrt(target area); 0 = off
};

class HomographyTranslator final : public GraspTranslator {
 public:
  explicit HomographyTranslator(HomographyTranslatorParams p = {}) : params_(p) {}
  std::string name() const override { return "homography"; }
  TranslationResult translate(const GraspPoints& ref_grasp, const ObjectDescription& ref_obj,
                              const ObjectDescription& target_obj) const override;

 private:
  HomographyTranslatorParams params_;
};

/// Maps a point by a homography (homogeneous division).
cv::Point2d applyHomography(const cv::Matx33d& h, cv::Point2d p);

}  // namespace gw

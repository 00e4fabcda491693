#pragma once
// Point correspondences between two contours of the same object by comparing
// neighbourhoods of their curvature functions (thesis 5.3.3,
// table 5.5).
//
// Both external contours are resampled at n points equally spaced in arc
// length (scale invariant), the curvature function is the turning angle
// kappa_k (contour_geometry.hpp) over +-support samples. On the reference the
// `count` highest peaks of |kappa| at least `min_separation` samples apart are
// selected. The curvature functions are aligned as a whole by the cyclic shift
// d minimizing sum_k (kappa_ref[k] - kappa_tgt[k + d])^2 (both contours have
// the same orientation convention, so the match is orientation-consistent);
// then each peak's neighbourhood kappa_ref[k-h .. k+h] is matched within
// +-search samples of k + d by the minimum sum of squared differences (plus a
// small penalty growing with the distance to k + d, so that alike corners are
// not swapped), and the
// centre of the matched neighbourhood is the corresponding point (parabolic
// sub-sample refinement on both sides). Matches must keep the cyclic order.
#include <string>
#include <vector>

#include "tracking/translation.hpp"

namespace gw {

struct CurvatureMatchParams {
  int samples = 256;               ///< n, resampling of each contour
  int support = 4;                 ///< samples each side for the turning angle
  int neighbourhood = 20;          ///< h, half-width of the compared neighbourhood, samples
  int search = 32;                 ///< half-range of the local search around the aligned position, samples
  int min_separation = 16;         ///< minimum distance between selected peaks, samples
  double min_peak_rad = 0.15;      ///< |kappa| a peak must exceed
  int count = 4;                   ///< number of peaks to select and match
  double min_triangle_rel = 0.02;  ///< selected triples must span |cross| >= this * diameter^2
  double position_weight = 0.3;    ///< rad^2 added per (deviation / search)^2 from the aligned position
};

struct CurvatureMatchResult {
  bool ok = false;
  TranslationFailure reason = TranslationFailure::None;
  std::string message;
  std::vector<PointCorrespondence> matches;             ///< in the cyclic order of the reference contour
  int shift = 0;                                        ///< global cyclic shift, samples
  std::vector<double> ref_curvature, target_curvature;  ///< the two curvature functions (for viewers)
};

/// Matches curvature peaks of contour `ref` on contour `target` (complete point
/// lists, both following the orientation convention).
CurvatureMatchResult matchCurvaturePeaks(const std::vector<cv::Point2d>& ref,
                                         const std::vector<cv::Point2d>& target,
                                         const CurvatureMatchParams& p);

}  // namespace gw

#pragma once
// Inspection of ONE arbitrary pair of contour points (teaching mode, the
// quality map's clicks): everything the grasp-stability criteria of thesis
// 5.2.6 (fig. 5.2) look at, for drawing and for explaining.
// The numbers are evaluateGrasp()'s (grasp.hpp), the evaluation the grasp
// search ranks its candidates with; this adds only the geometry behind them.
//
// Frames and units: image pixels, u right, v down; angles in degrees.
//  - k-torsion neighbourhood of p_i: the points p_{i-k} and p_{i+k} whose
//    directions from p_i give the curvature angle alpha_i (curvature.hpp);
//    k = kFromFingerWidth(finger_width_px, spacing, n).
//  - friction cone: the directions within beta_deg of the ideal finger
//    direction (grasp.hpp); drawn around the inward normal -n_i.
//  - quality terms: term_t = quality of the pair with weight w_t = 1 and every
//    other weight 0 (so the terms are the very ones evaluateMeasures() sums),
//    contribution_t = w_t * term_t, quality = sum_t contribution_t.
#include <string>
#include <vector>

#include "grasp/grasp.hpp"

namespace gw {

/// One grasp point with its local geometry.
struct PointInspection {
  LocationCoord loc;
  cv::Point2d p_px;
  cv::Point2d normal;               ///< outward unit normal (normalAt)
  double alpha_deg = 180;           ///< curvature angle at p (180 = flat)
  int k = 1;                        ///< neighbourhood size (points)
  cv::Point2d before_px, after_px;  ///< p_{i-k}, p_{i+k}
  bool on_image_border = false;     ///< the point is the image frame (never in a grasp region)
};

/// One term of the global quality.
struct QualityTermValue {
  std::string name;         ///< "alpha", "beta", "gamma", "opening"
  double term = 0;          ///< normalised term (<= 1 when its criterion holds, see grasp.hpp)
  double weight = 0;        ///< its quality_weight_* parameter
  double contribution = 0;  ///< weight * term
};

struct PairInspection {
  PointInspection p1, p2;
  cv::Point2d centroid_px;
  cv::Point2d gamma_foot_px;  ///< foot of the perpendicular from the centroid to the grasp line
  GraspEvaluation eval;       ///< evaluateGrasp(obj, p1, p2, params)
  std::vector<QualityTermValue> terms;
  double friction_half_angle_deg = 10;  ///< beta_deg: half aperture of the friction cones

  /// The first criterion (enum order) that fails, nullptr when stable.
  const CriterionCheck* firstFailed() const;
};

/// Inspects the pair (p1, p2) on `obj`. Throws std::out_of_range for bad indices.
PairInspection inspectPair(const ObjectDescription& obj, LocationCoord p1, LocationCoord p2,
                           const GraspParams& params);

/// The contour point nearest to `p_px` over all contours (for dragging a
/// grasp point with the mouse); {-1, -1} for an empty object.
LocationCoord nearestContourPoint(const ObjectDescription& obj, cv::Point2d p_px);

}  // namespace gw

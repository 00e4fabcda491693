#pragma once
// Lower bound of the grasp score over every point pair of two ranges of contour points
// (the branch-and-bound refinement of algorithm 5.1 step 3, thesis 5.2.7; used by
// pair_refinement.cpp). A range is summarised by the bounding box of its points, its
// largest curvature angle, its largest flat-run length and the arc of its normals'
// directions (by fastAngleDeg relative to the range's reference direction, whose angle
// ref_rad is kept; the directions of D by fastAngleDeg of its two extreme corners; every
// arc widened by 1e-4 rad per fastAngleDeg error). For p1 in range A and p2 in
// range B, with D = box(A) - box(B) the box of p1 - p2 (Minkowski difference) and M = (box(A) + box(B)) / 2
// the box of the grasp centre:
//   Q_alpha >= ((180 - max alpha_A) + (180 - max alpha_B)) / (2 (180 - alpha_deg));
//   beta_i  >= the angle between the arc of range i's normals and the arc of the ideal
//              normals (the directions of D, or of -D: grasp.hpp), 0 when D holds 0;
//   gamma   >= max over i of min_{p in box(i)} |u0 x (c - p)| - max_{p in box(i)} |c - p| 2 sin(h / 2)
//              (u0 the direction of D's centre, h the largest angle from it to D's extreme
//              corners; |u x v| >= |u0 x v| - |v| |u - u0|);
//   opening in [min |D|, max |D|] (Q_open, Q_range and the opening criteria from it);
//   Q_torque >= min_{m in M} |m - c| / r_g;  Q_ends >= its value at the point of M's
//   projection on the major axis nearest the object's middle;
//   Q_jaw   >= mean_i max(0, 1 - max fit_i / finger_width);  Q_gap >= 0.
// The failed-criteria bound counts the criteria that fail for every pair (alpha_i when
// max alpha < alpha_deg, beta_i, gamma beyond their thresholds, the opening range wholly
// outside the gripper's). Score order is (failed, quality) lexicographic, so
// (failed bound, quality bound) is a lower bound of every pair's score. The bounds are
// loosened by 1e-9 against rounding. Weights are >= 0 (grasp_params.cpp), so lower
// bounds of the terms suffice. Checked against every pair of random ranges in
// tests/grasp/pair_bound_test.cpp.
#include <opencv2/core.hpp>

#include "grasp/grasp.hpp"
#include "grasp/pair_score.hpp"

namespace gw::detail {

/// What the bound needs of a range of contour points.
struct RangeSummary {
  double x_lo = 1e300, x_hi = -1e300, y_lo = 1e300, y_hi = -1e300;  ///< bounding box, px
  double alpha_max_deg = -1e300;                                    ///< largest curvature angle
  double fit_max_px = -1e300;                                       ///< largest flat-run length (Q_jaw)
  double normal_lo_rad = 1e300, normal_hi_rad = -1e300;             ///< normals' angles relative to `ref`
  cv::Point2d ref{1, 0};  ///< reference direction of the normals (unit: the region's mean normal)
  double ref_rad = 0;     ///< its angle (atan2), rad

  /// Sets ref (unit) and ref_rad.
  void setReference(cv::Point2d unit_ref);

  /// Adds a point with outward unit normal n (angle taken relative to ref).
  void add(cv::Point2d p, cv::Point2d n, double alpha_deg, double fit_px);
  /// The same with the normal's angle relative to ref already taken (normalAnglesRad,
  /// pair_kernels.hpp: the same value as add's).
  void addWithAngle(double x, double y, double normal_rad, double alpha_deg, double fit_px);
  /// Union with another summary of the same reference direction.
  void merge(const RangeSummary& o);
};

/// Per-search constants of the bound (prepare() derives the reciprocals of the terms'
/// normalisations once; lowerBound prepares a copy when it was not called).
struct BoundContext {
  const QualityFrame* frame = nullptr;
  GraspParams prm;
  QualityWeights w;
  bool prepared = false, gripper = true;
  double inv_alpha = 1, inv_beta = 1, inv_gamma = 1, inv_gyration = 1, inv_fw = 1, inv_usable = 1;
  void prepare();
};

/// Lower bound of scorePair() (with Q_gap) over p1 in range a, p2 in range b, type fixed.
/// With a cutoff, the terms of the angles (beta, gamma, the dear part) are left out once
/// the others do not beat *cutoff: the result is then a weaker lower bound, still not
/// better than *cutoff.
Score lowerBound(const RangeSummary& a, const RangeSummary& b, bool squeezing, const BoundContext& ctx,
                 const Score* cutoff = nullptr);

}  // namespace gw::detail

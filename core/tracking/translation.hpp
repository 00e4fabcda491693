#pragma once
// Translation of a grasp between object descriptions (thesis 5.3).
//
// Given the two grasp points on a reference object description and another
// (target) description of the same object, a GraspTranslator returns the
// corresponding points ON the target contours, or a failure with its reason.
// Implementations: MomentsTranslator (5.3.2, 4 d.o.f.), HomographyTranslator
// (5.3.3, 6 d.o.f.), BSplineTranslator (5.3.1, RRP coordinates on a B-spline, 4 d.o.f.).
//
// Frames: image pixels, u right, v down (perception/object_description.hpp).
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/enum_table.hpp"
#include "perception/object_description.hpp"

namespace gw {

enum class TranslationFailure {
  None,
  EmptyContour,                 ///< reference or target description has no usable contour
  InvalidGrasp,                 ///< grasp location coordinates outside the reference description
  IsotropicShape,               ///< moments: I_min ~ I_max, the inertia axes are undefined
  TooFewCorrespondences,        ///< homography: fewer than 4 distinct curvature peaks / matches
  InconsistentCorrespondences,  ///< homography: matches break the cyclic order of the contour
  DegenerateHomography,         ///< collinear points, singular / mirroring / horizon-crossing H
  GraspLineMissesContour,       ///< the translated grasp line meets the target contours < 2 times
  SplineFitFailed,              ///< bspline: the moved reference spline does not fit the target contour
};
inline constexpr auto kTranslationFailureTable = makeEnumTable<TranslationFailure>(
    "translation failure", {{TranslationFailure::None, "none"},
                            {TranslationFailure::EmptyContour, "empty contour"},
                            {TranslationFailure::InvalidGrasp, "invalid grasp"},
                            {TranslationFailure::IsotropicShape, "isotropic shape"},
                            {TranslationFailure::TooFewCorrespondences, "too few correspondences"},
                            {TranslationFailure::InconsistentCorrespondences, "inconsistent correspondences"},
                            {TranslationFailure::DegenerateHomography, "degenerate homography"},
                            {TranslationFailure::GraspLineMissesContour, "grasp line misses contour"},
                            {TranslationFailure::SplineFitFailed, "spline fit failed"}});
constexpr const auto& enumTable(TranslationFailure) { return kTranslationFailureTable; }
inline const char* name(TranslationFailure f) { return enumName(f); }

/// Two grasp points, by location coordinates and in pixels.
struct GraspPoints {
  LocationCoord p1, p2;
  cv::Point2d p1_px, p2_px;
  /// Points of the complete lists of `obj` at p1, p2 (throws std::out_of_range on bad indices).
  static GraspPoints at(const ObjectDescription& obj, LocationCoord p1, LocationCoord p2);
};

/// A translated grasp: the points on the target contours (p'_g1, p'_g2 of
/// thesis 5.3.3) and the raw translated points before snapping (p'_1, p'_2).
struct TranslatedGrasp {
  GraspPoints points;  ///< loc = nearest vertex; px = exact line/contour intersection
  cv::Point2d projected_p1_px, projected_p2_px;  ///< p'_1, p'_2: transform of the reference points
  double snap1_px = 0, snap2_px = 0;             ///< |p'_g - p'| per point
};

struct PointCorrespondence {
  cv::Point2d ref_px, target_px;
  double ref_index = 0, target_index = 0;  ///< fractional indices into the external contours' lists
  double cost = 0;                         ///< matching cost (sum of squared curvature differences, rad^2)
};

struct TranslationDiagnostics {
  std::string method;  ///< "moments", "homography", ...
  // moments
  double rotation_deg = 0;               ///< rotation of the I_min axis, ref -> target
  double scale = 1;                      ///< sqrt(area_target / area_ref)
  double ref_skew = 0, target_skew = 0;  ///< axisSkewness along the chosen axis directions
  bool axis_ambiguous = false;           ///< skew too small: both axis directions offered
  // homography
  std::vector<PointCorrespondence> correspondences;
  bool has_homography = false;
  cv::Matx33d homography = cv::Matx33d::eye();  ///< target ~ H * ref (homogeneous px)
  int inliers = 0;                              ///< RANSAC inliers (all points without RANSAC)
  double fit_error_px =
      0;  ///< median distance of H(ref contour) (bspline: of T(spline)) to the target contour
  // bspline
  int spline_control_points = 0;               ///< of the reference contour's spline
  std::vector<cv::Point2d> spline_control_px;  ///< the spline moved onto the target, px
};

struct TranslationResult {
  bool ok = false;
  TranslationFailure reason = TranslationFailure::None;
  std::string message;    ///< human readable, names the failure and its figures
  TranslatedGrasp grasp;  ///< valid when ok
  /// Other plausible translations (moments: the flipped axis when the 180 deg
  /// ambiguity cannot be resolved). The tracker evaluates them and keeps the best.
  std::vector<TranslatedGrasp> alternatives;
  TranslationDiagnostics diagnostics;

  static TranslationResult failure(TranslationFailure f, std::string message, TranslationDiagnostics d = {});
};

class GraspTranslator {
 public:
  virtual ~GraspTranslator() = default;
  /// "moments", "homography", "bspline" ...
  virtual std::string name() const = 0;
  /// Translates the grasp given on `ref_obj` to `target_obj`. Never throws for
  /// geometric problems: they are TranslationFailure values.
  virtual TranslationResult translate(const GraspPoints& ref_grasp, const ObjectDescription& ref_obj,
                                      const ObjectDescription& target_obj) const = 0;
};

/// Snaps the transformed points p1', p2' to the target contours: the two
/// distinct intersections of the line p1'p2' nearest to p1' and p2' (thesis 5.3.3).
/// Fills result.grasp and ok, or fails with GraspLineMissesContour.
bool snapToContour(const ObjectDescription& target, cv::Point2d p1, cv::Point2d p2, TranslatedGrasp& out,
                   std::string& message);

}  // namespace gw

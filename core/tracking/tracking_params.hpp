#pragma once
// Parameters of grasp translation and tracking (group "tracking").
// Names: translation_method, homography_reference, homography_points,
// homography_ransac, homography_ransac_threshold_px, homography_refine_iterations,
// homography_max_fit_error_rel, moments_skew_min, bspline_accuracy_px, tracking_window, grasp_tolerance,
// subsample_grasp_points, stereo_consistent_translation.
#include <memory>
#include <vector>

#include "common/enum_table.hpp"
#include "common/parameters.hpp"
#include "tracking/bspline_translator.hpp"
#include "tracking/homography_translator.hpp"
#include "tracking/moments_translator.hpp"

namespace gw {

enum class TranslationMethod { Moments, Homography, BSpline };
enum class HomographyReference {
  First,    ///< contour on which the grasp was found (thesis table 5.12; more accurate, thesis 5.4)
  Previous  ///< contour of the previous frame (table 5.11)
};
inline constexpr auto kTranslationMethodTable =
    makeEnumTable<TranslationMethod>("translation_method", {{TranslationMethod::Moments, "moments"},
                                                            {TranslationMethod::Homography, "homography"},
                                                            {TranslationMethod::BSpline, "bspline"}});
constexpr const auto& enumTable(TranslationMethod) { return kTranslationMethodTable; }
inline constexpr auto kHomographyReferenceTable = makeEnumTable<HomographyReference>(
    "homography_reference",
    {{HomographyReference::First, "first"}, {HomographyReference::Previous, "previous"}});
constexpr const auto& enumTable(HomographyReference) { return kHomographyReferenceTable; }
inline const char* name(TranslationMethod m) { return enumName(m); }  ///< "moments", "homography", "bspline"
inline const char* name(HomographyReference r) { return enumName(r); }  ///< "first", "previous"

struct TrackingParams {
  TranslationMethod method = TranslationMethod::Moments;
  HomographyReference homography_reference = HomographyReference::First;
  int homography_points = 4;       ///< correspondences (4 = thesis)
  bool homography_ransac = false;  ///< cv::findHomography RANSAC when points > 4
  double homography_ransac_threshold_px = 3.0;
  int homography_refine_iterations = 0;        ///< closest-point refinement of H (not in the thesis)
  double homography_max_fit_error_rel = 0.05;  ///< reject H fitting worse than this * sqrt(area); 0 = off
  double moments_skew_min = 0.05;              ///< below: 180 deg axis ambiguity, both directions tried
  double bspline_accuracy_px = 1.5;            ///< bspline: degree of accuracy E of the reference spline
  int tracking_window = 5;                     ///< grasps kept in the tracking window (alg. 5.2)
  int grasp_tolerance = 1;                     ///< number of failed criteria still accepted (thesis 5.4)
  /// External tracking: the right grasp points are where the translated grasp line crosses the
  /// contour polyline (between its samples), not the nearest sample (trackExternal()).
  bool subsample_grasp_points = true;
  /// External tracking: of the translation's candidates within grasp_tolerance, the one whose
  /// right points pair best with the left ones (stereo pairing cost, trackExternal()).
  bool stereo_consistent_translation = true;

  /// The field table (common/param_table.hpp) behind specs(), fromParameters() and toParameters().
  static const ParamTable<TrackingParams>& table();
  static std::vector<ParamSpec> specs();
  static TrackingParams fromParameters(const ParameterSet& p);  ///< names absent from `p` keep their default
  void toParameters(ParameterSet& p) const;                     ///< `p` must hold specs()

  MomentsTranslatorParams momentsParams() const;
  HomographyTranslatorParams homographyParams() const;
  BSplineTranslatorParams bsplineParams() const;
};

/// The translator selected by `p.method`.
std::unique_ptr<GraspTranslator> makeTranslator(const TrackingParams& p);

}  // namespace gw

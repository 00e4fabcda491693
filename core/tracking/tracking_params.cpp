#include "tracking/tracking_params.hpp"

#include "common/param_table.hpp"

namespace gw {

const ParamTable<TrackingParams>& TrackingParams::table() {
  using F = ParamFields<TrackingParams>;
  using P = TrackingParams;
  static const ParamTable<TrackingParams> t(
      "tracking",
      {
          F::choice("translation_method", &P::method, kTranslationMethodTable,
                    "grasp translation between descriptions: second-order moments (4 dof), homography (6 "
                    "dof) or RRP "
                    "coordinates on a B-spline (4 dof)"),
          F::choice("homography_reference", &P::homography_reference, kHomographyReferenceTable,
                    "homography from the contour where the grasp was found, or from the previous one"),
          F::integer("homography_points", &P::homography_points, 4, 32, "",
                     "curvature-peak correspondences for the homography"),
          F::boolean("homography_ransac", &P::homography_ransac,
                     "robust homography (RANSAC) when more than 4 correspondences"),
          F::real("homography_ransac_threshold_px", &P::homography_ransac_threshold_px, 0.1, 50, "px",
                  "RANSAC reprojection threshold"),
          F::integer("homography_refine_iterations", &P::homography_refine_iterations, 0, 10, "",
                     "closest-point refinement passes of the homography (0 = thesis method)"),
          F::real("homography_max_fit_error_rel", &P::homography_max_fit_error_rel, 0, 1, "",
                  "reject a homography whose median contour distance exceeds this times sqrt(area); 0 = off"),
          F::real("moments_skew_min", &P::moments_skew_min, 0, 1, "",
                  "third-order skewness below which the inertia-axis direction is ambiguous"),
          F::real("bspline_accuracy_px", &P::bspline_accuracy_px, 0.1, 50, "px",
                  "bspline translation: degree of accuracy of the reference contour's spline"),
          F::integer("tracking_window", &P::tracking_window, 1, 100, "",
                     "grasps kept in the tracking window"),
          F::integer("grasp_tolerance", &P::grasp_tolerance, 0, 7, "",
                     "number of failed stability criteria still accepted"),
          F::boolean("subsample_grasp_points", &P::subsample_grasp_points,
                     "external tracking: right grasp points where the translated grasp line crosses the "
                     "contour, between its samples (off: the nearest contour sample)"),
          F::boolean("stereo_consistent_translation", &P::stereo_consistent_translation,
                     "external tracking: of the translation's candidates within grasp_tolerance, keep the "
                     "one whose points pair best with the left ones (epipolar rows, equal disparities)"),
      });
  return t;
}

std::vector<ParamSpec> TrackingParams::specs() { return table().specs(); }
TrackingParams TrackingParams::fromParameters(const ParameterSet& p) { return table().fromParameters(p); }
void TrackingParams::toParameters(ParameterSet& p) const { table().toParameters(*this, p); }

MomentsTranslatorParams TrackingParams::momentsParams() const {
  MomentsTranslatorParams m;
  m.skew_min = moments_skew_min;
  return m;
}

HomographyTranslatorParams TrackingParams::homographyParams() const {
  HomographyTranslatorParams h;
  h.matching.count = homography_points;
  h.ransac = homography_ransac;
  h.ransac_threshold_px = homography_ransac_threshold_px;
  h.refine_iterations = homography_refine_iterations;
  h.max_fit_error_rel = homography_max_fit_error_rel;
  return h;
}

BSplineTranslatorParams TrackingParams::bsplineParams() const {
  BSplineTranslatorParams b;
  b.fit.accuracy_px = bspline_accuracy_px;
  return b;
}

std::unique_ptr<GraspTranslator> makeTranslator(const TrackingParams& p) {
  if (p.method == TranslationMethod::BSpline) return std::make_unique<BSplineTranslator>(p.bsplineParams());
  if (p.method == TranslationMethod::Homography)
    return std::make_unique<HomographyTranslator>(p.homographyParams());
  return std::make_unique<MomentsTranslator>(p.momentsParams());
}

}  // namespace gw

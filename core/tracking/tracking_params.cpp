#include "tracking/tracking_params.hpp"

namespace gw {

const char* name(TranslationMethod m) { return m == TranslationMethod::Moments ? "moments" : "homography"; }
const char* name(HomographyReference r) { return r == HomographyReference::First ? "first" : "previous"; }

std::vector<ParamSpec> TrackingParams::specs() {
  const std::string g = "tracking";
  return {
      ParamSpec::choice(
          "translation_method", "moments", {"moments", "homography"},
          "grasp translation between descriptions: second-order moments (4 dof) or homography (6 dof)", g),
      ParamSpec::choice("homography_reference", "first", {"first", "previous"},
                        "homography from the contour where the grasp was found, or from the previous one", g),
      ParamSpec::integer("homography_points", 4, 4, 32, "",
                         "curvature-peak correspondences for the homography", g),
      ParamSpec::boolean("homography_ransac", false,
                         "robust homography (RANSAC) when more than 4 correspondences", g),
      ParamSpec::real("homography_ransac_threshold_px", 3.0, 0.1, 50, "px", "RANSAC reprojection threshold",
                      g),
      ParamSpec::integer("homography_refine_iterations", 0, 0, 10, "",
                         "closest-point refinement passes of the homography (0 = thesis method)", g),
      ParamSpec::real(
          "homography_max_fit_error_rel", 0.05, 0, 1, "",
          "reject a homography whose median contour distance exceeds this times sqrt(area); 0 = off", g),
      ParamSpec::real("moments_skew_min", 0.05, 0, 1, "",
                      "third-order skewness below which the inertia-axis direction is ambiguous", g),
      ParamSpec::integer("tracking_window", 5, 1, 100, "", "grasps kept in the tracking window", g),
      ParamSpec::integer("grasp_tolerance", 1, 0, 7, "", "number of failed stability criteria still accepted",
                         g),
  };
}

TrackingParams TrackingParams::fromParameters(const ParameterSet& p) {
  TrackingParams t;
  auto str = [&](const char* n, const std::string& d) { return p.has(n) ? p.getString(n) : d; };
  auto integer = [&](const char* n, int d) { return p.has(n) ? static_cast<int>(p.getInt(n)) : d; };
  auto real = [&](const char* n, double d) { return p.has(n) ? p.getDouble(n) : d; };
  t.method = str("translation_method", "moments") == "homography" ? TranslationMethod::Homography
                                                                  : TranslationMethod::Moments;
  t.homography_reference = str("homography_reference", "first") == "previous" ? HomographyReference::Previous
                                                                              : HomographyReference::First;
  t.homography_points = integer("homography_points", t.homography_points);
  t.homography_ransac = p.has("homography_ransac") ? p.getBool("homography_ransac") : t.homography_ransac;
  t.homography_ransac_threshold_px = real("homography_ransac_threshold_px", t.homography_ransac_threshold_px);
  t.homography_refine_iterations = integer("homography_refine_iterations", t.homography_refine_iterations);
  t.homography_max_fit_error_rel = real("homography_max_fit_error_rel", t.homography_max_fit_error_rel);
  t.moments_skew_min = real("moments_skew_min", t.moments_skew_min);
  t.tracking_window = integer("tracking_window", t.tracking_window);
  t.grasp_tolerance = integer("grasp_tolerance", t.grasp_tolerance);
  return t;
}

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

std::unique_ptr<GraspTranslator> makeTranslator(const TrackingParams& p) {
  if (p.method == TranslationMethod::Homography)
    return std::make_unique<HomographyTranslator>(p.homographyParams());
  return std::make_unique<MomentsTranslator>(p.momentsParams());
}

}  // namespace gw

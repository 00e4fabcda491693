#pragma once
// Grasp translation through RRP coordinates on a B-spline (thesis 5.3.1;
// spline setup 4.4, sampling 4.4.5). 4 d.o.f.
//
// The reference external contour gets the automatic B-spline of 4.4
// (bspline/bspline_fit.hpp). As an active contour, that spline is carried
// rigidly to the target: the similarity T (translation, rotation, scale) that
// best fits the transformed spline to the target external contour, found by
// symmetric closest-point iterations (pairs spline -> contour and contour ->
// spline, so the scale cannot collapse; Umeyama similarity, 2D; pairs farther
// than 3 median + 1 px dropped) started from the moments
// estimate (centroids, inertia axes in both directions and at +-90 deg,
// sqrt(area) ratio); the start with the smallest median distance wins. The
// spline is sampled at the normalised parameter u_r = r / M (M = 8 per control
// point): these are the reference points of the grasp's RRP coordinates
// (4.5). A grasp point g has RRP coordinates (ref r, interpolation f in [0, 1)
// towards r+1, offset (a, b) along the unit tangent/normal there, divided by
// the spline's scale); on the target, p' = S'(u) + s (a t' + b n') with
// S' = T(S), so the RRP coordinates are the same on both splines. p'1, p'2 are
// then snapped to the target contours like the other translators (thesis 5.3.3).
// Fails with SplineFitFailed when the best fit's median distance exceeds
// max_fit_error_rel * sqrt(target area).
#include <memory>
#include <mutex>
#include <opencv2/core.hpp>

#include "bspline/bspline_fit.hpp"
#include "tracking/translation.hpp"

namespace gw {

struct BSplineTranslatorParams {
  BSplineFitParams fit;     ///< spline setup of the reference contour (accuracy_px default 1.5)
  int icp_iterations = 30;  ///< closest-point iterations per start
  double max_fit_error_rel = 0.05;
  BSplineTranslatorParams() { fit.accuracy_px = 1.5; }
};

/// RRP coordinates of a point with respect to the samples of a spline.
struct SplineRrp {
  int ref = 0;                ///< reference sample index r
  double interp = 0;          ///< fraction towards sample r + 1
  double along = 0, off = 0;  ///< offset along tangent / normal, in spline-scale units
};
SplineRrp splineRrp(const QuadraticBSpline& s, int samples, cv::Point2d p, double scale);
cv::Point2d fromSplineRrp(const QuadraticBSpline& s, int samples, const SplineRrp& c, double scale);

/// Similarity mapping `from` closest onto the closed polyline `to` (see above).
/// `median_px` receives the larger of the two directions' median closest-point distances.
cv::Matx23d fitSimilarity(const std::vector<cv::Point2d>& from, const std::vector<cv::Point2d>& to,
                          const cv::Matx23d& start, int iterations, double* median_px);

class BSplineTranslator final : public GraspTranslator {
 public:
  explicit BSplineTranslator(BSplineTranslatorParams p = {})
      : params_(p), cache_(std::make_shared<Cache>()) {}
  std::string name() const override { return "bspline"; }
  TranslationResult translate(const GraspPoints& ref_grasp, const ObjectDescription& ref_obj,
                              const ObjectDescription& target_obj) const override;

 private:
  /// The spline of the reference contour, refitted only when the contour changes
  /// (the tracker translates from the same reference frame after frame).
  QuadraticBSpline referenceSpline(const std::vector<cv::Point2d>& contour) const;
  struct Cache {
    std::mutex mutex;
    std::vector<cv::Point2d> contour;
    QuadraticBSpline spline;
  };
  BSplineTranslatorParams params_;
  std::shared_ptr<Cache> cache_;
};

}  // namespace gw

#pragma once
// Automatic setup of a B-spline approximating a closed contour (thesis 4.4.2,
// l. 1083-1123): initialisation from the curvature, then refinement by span
// splitting until the degree of accuracy E (px) is met.
//
// Initialisation. Curvature: the k-cosine angle KCos(p_i) between p_i->p_{i-k}
// and p_i->p_{i+k} (eq. 4.21), k = max(k_min, round(k_fraction N)), signed by
// the turn (+ convex, - concave under the orientation convention of
// object_description.hpp): kappa_i = sign_i (180 deg - KCos(p_i)), smoothed by
// a moving average over +-k/2 points. Characteristic points: convexities =
// local maxima of kappa above +flat_threshold_deg, concavities = local minima
// below -flat_threshold_deg, inflexions = the flattest point (min |kappa|)
// between a convexity and a concavity that follow each other. Selection rules:
// convexities and inflexions are kept; a single concavity between two
// inflexions is skipped, several consecutive concavities are all kept. If the
// sites leave an arc longer than N/4 (e.g. a convex blob), its middle point is
// added. Tangent at a site: p_{i+h} - p_{i-h}, h = max(1, k/2). Control point
// j = intersection of the tangents at sites j and j+1 (or, when they are
// parallel or meet behind a site, the middle point of the arc between them).
//
// Refinement (one iteration = one pass over all spans): each span is sampled
// and every sample p_s is matched to the contour point p_c where the normal to
// the spline at p_s crosses the contour (nearest crossing within search_px);
// error = |p_s - p_c|. Not in the thesis: the error also covers contour ->
// spline (each contour point's distance to the spline, charged to the span
// holding its nearest spline point), so a spline that doubles back and skips a
// part of the contour cannot pass with small normal errors. Deletion cases (l. 1115-1118), checked first:
//   1. no correspondence for the span's first point, or the normals at both
//      ends cross each other before reaching the contour: the span's second
//      control point (Q_j of Q_{j-1}, Q_j, Q_{j+1}) is deleted;
//   2. no correspondence for the span's last point: the third (Q_{j+1}) is deleted.
// They are applied while no span has been split yet (on the initial spline):
// later, the tight spans a split makes at a concave corner have crossing end
// normals by nature, and deleting their control point would undo the split.
// Otherwise every span whose maximum error exceeds E is split at its break
// location b (the correspondence of its worst sample): Q_j is replaced by the
// intersections of the tangent at b with the span's end tangents, so the two
// new spans join at (close to) b with the contour's tangent there.
// Stops when every span is within E (converged), after max_iterations, or when
// the control points would exceed N/2.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "bspline/bspline.hpp"
#include "common/param_table.hpp"

namespace gw {

enum class CharacteristicType { Convexity, Concavity, Inflexion, Added };
const char* name(CharacteristicType t);  ///< "convexity", "concavity", "inflexion", "added"

struct CharacteristicPoint {
  int index = 0;  ///< into the contour points
  CharacteristicType type = CharacteristicType::Convexity;
  bool selected = false;  ///< kept by the selection rules (a site of the initial spline)
};

struct BSplineFitParams {
  double accuracy_px = 3;    ///< degree of accuracy E (table 4.6: 3 px)
  double k_fraction = 0.03;  ///< k of the k-cosine as a fraction of N
  int k_min = 2;
  double flat_threshold_deg = 4;  ///< |kappa| below this counts as flat
  int max_iterations = 20;
  double search_px = 0;  ///< normal-correspondence search distance; 0 = max(10, 5 E, 0.1 sqrt(area))

  /// The field table (common/param_table.hpp, group "contour", names spline_*).
  static const ParamTable<BSplineFitParams>& table();
  static std::vector<ParamSpec> specs();
  static BSplineFitParams fromParameters(const ParameterSet& p);  ///< absent names keep their default
  void toParameters(ParameterSet& p) const;                       ///< `p` must hold specs()
};

struct BSplineIteration {
  int control_points = 0;
  double max_error_px = 0;  ///< before this iteration's changes
  int splits = 0, deletions = 0;
};

struct BSplineFitResult {
  QuadraticBSpline spline;   ///< final
  QuadraticBSpline initial;  ///< after the initialisation step
  std::vector<CharacteristicPoint> characteristic;
  std::vector<cv::Point2d> break_locations;  ///< of the last iteration that split spans
  std::vector<BSplineIteration> log;
  int iterations = 0;               ///< refinement iterations that changed the spline
  double achieved_accuracy_px = 0;  ///< max error of the final spline (normal correspondences)
  bool converged = false;           ///< achieved_accuracy_px <= accuracy_px
  int k = 0;                        ///< k of the k-cosine used
  double time_ms = 0;
};

/// Characteristic points of the contour with the selection rules applied.
std::vector<CharacteristicPoint> characteristicPoints(const std::vector<cv::Point2d>& contour,
                                                      const BSplineFitParams& p, int* k_used = nullptr);
/// Tangent of the closed contour at point i: p_{i+h} - p_{i-h} (unnormalised).
cv::Point2d contourTangent(const std::vector<cv::Point2d>& contour, int i, int h);
/// The initial spline from the selected sites (tangent intersections).
QuadraticBSpline initialSpline(const std::vector<cv::Point2d>& contour,
                               const std::vector<CharacteristicPoint>& sites, int k);

/// Error of a spline against the contour by normal correspondences, per span.
struct SpanError {
  double max_error_px = 0;
  cv::Point2d break_location;  ///< correspondence of the worst sample
  int break_index = 0;         ///< contour point nearest to break_location
  bool start_missing = false, end_missing = false, normals_cross = false;
};
std::vector<SpanError> splineErrors(const QuadraticBSpline& s, const std::vector<cv::Point2d>& contour,
                                    double search_px);

/// The whole automatic setup. Throws std::invalid_argument for fewer than 8 points.
BSplineFitResult fitBSpline(const std::vector<cv::Point2d>& contour, const BSplineFitParams& p = {});

}  // namespace gw

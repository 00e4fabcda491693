#pragma once
// Automatic setup of a B-spline approximating a closed contour (thesis 4.4.2):
// initialisation from the curvature, then refinement by span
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
// Refinement (one iteration = one pass over all spans). Correspondence: every
// knot m_j is tied to a contour point k_j, in the contour's order (k_0 < k_1 <
// ... cyclically; the sites for the initial spline, the break location for a
// knot a split inserts, then moved each iteration to the nearest contour point
// by a local descent that keeps the order). Span j corresponds to the contour
// arc k_j .. k_{j+1}, so a span is never matched to the other side of a thin
// part, which the thesis's nearest normal crossing does. Error of span j (px):
// the larger of (a) each point of its arc to the curve (span j, or its
// neighbour for the arc's first/last half) and (b) each sample of the span to
// the arc (extended by half of each neighbouring arc); both are Euclidean
// distances to the other curve, so achieved_accuracy_px bounds the distance
// between spline and contour both ways. The break location is the contour
// point of the worst (a) point, or the arc point nearest to the worst (b) sample.
// Deletion cases (thesis 4.4.2, refinement step), checked first, use the thesis's normal
// correspondence (the normal's crossing with the span's extended arc, within
// search_px):
//   1. no correspondence for the span's first point, or the normals at both
//      ends cross each other before reaching the contour: the span's second
//      control point (Q_j of Q_{j-1}, Q_j, Q_{j+1}) is deleted;
//   2. no correspondence for the span's last point: the third (Q_{j+1}) is deleted.
// They are tried while no span has been split yet (on the initial spline;
// later, the tight spans a split makes at a concave corner have crossing end
// normals by nature) and kept only if they lower the maximum error (not in the
// thesis: on a comb-like contour they would otherwise delete control point
// after control point). Otherwise every span whose error exceeds E is split at
// its break location b: Q_j is replaced by the intersections of the tangent at
// b (over +-h points inside the arc) with the span's end tangents, so the two
// new spans join at (close to) b with the contour's tangent there; at a corner
// (the contour turns by more than 60 deg over +-3 points at b), on an arc of
// fewer than 8 points (no reliable tangent), or when the new control polygon
// would not progress along the span's chord m_j -> m_{j+1}, by a double
// control point at b instead, through which the curve passes with two straight
// half-spans (not in the thesis: a tangent is undefined there). A span over E
// whose arc has no interior point (its control point strayed, e.g. around a
// corner) gets Q_j moved onto the middle of its arc, or deleted if it is there
// already (knots j and j+1 merge; not in the thesis). Stops
// when every span is within E (converged), after max_iterations, when the
// control points would exceed N/2, or when nothing changes although a span is
// over E; stop_reason says which, and `log` the worst error and its place per
// iteration.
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
  cv::Point2d worst_at;     ///< contour point of that error (the worst span's break location)
  int splits = 0, deletions = 0;
};

struct BSplineFitResult {
  QuadraticBSpline spline;   ///< final
  QuadraticBSpline initial;  ///< after the initialisation step
  std::vector<CharacteristicPoint> characteristic;
  std::vector<cv::Point2d> break_locations;  ///< of the last iteration that split spans
  std::vector<BSplineIteration> log;
  int iterations = 0;               ///< refinement iterations that changed the spline
  double achieved_accuracy_px = 0;  ///< max error of the final spline (ordered correspondences)
  bool converged = false;           ///< achieved_accuracy_px <= accuracy_px
  /// "converged", "iteration cap", "control-point cap (N/2)" or "no span over E can be split"
  /// (nothing changed although a span is over E).
  std::string stop_reason;
  std::vector<int> knot_index;  ///< k_j: the contour point tied to knot j of `spline`
  int k = 0;                    ///< k of the k-cosine used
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

/// Sorted, distinct contour indices of the selected characteristic points.
std::vector<int> selectedSites(const std::vector<CharacteristicPoint>& pts);

/// k_j moved from `prior` (one contour index per knot, cyclically increasing)
/// to a local minimum of |c_k - m_j| by steps along the contour, staying
/// strictly between k_{j-1} and k_{j+1}.
std::vector<int> associateKnots(const QuadraticBSpline& s, const std::vector<cv::Point2d>& contour,
                                std::vector<int> prior);

/// Error of span j against its contour arc k_j .. k_{j+1} (see above).
struct SpanError {
  double max_error_px = 0;
  cv::Point2d break_location;  ///< contour point of the worst correspondence
  int break_index = -1;        ///< its index, strictly inside the arc; -1 if the arc has no interior point
  bool start_missing = false, end_missing = false, normals_cross = false;  ///< deletion cases
};
std::vector<SpanError> splineErrors(const QuadraticBSpline& s, const std::vector<cv::Point2d>& contour,
                                    const std::vector<int>& knot_index, double search_px);

/// The whole automatic setup. Throws std::invalid_argument for fewer than 8 points.
BSplineFitResult fitBSpline(const std::vector<cv::Point2d>& contour, const BSplineFitParams& p = {});

}  // namespace gw

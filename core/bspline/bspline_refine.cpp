// Refinement step of the automatic B-spline setup (thesis 4.4.2).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "bspline/bspline_fit.hpp"
#include "common/cyclic_index.hpp"
#include "common/geometry.hpp"

namespace gw {
namespace {

/// Q', Q'' replacing Q_j when span j is split at the contour point b.
std::pair<cv::Point2d, cv::Point2d> splitControls(const QuadraticBSpline& s, int j, cv::Point2d b,
                                                  cv::Point2d tb) {
  const int n = s.spans();
  const cv::Point2d q0 = s.control[static_cast<std::size_t>(wrapIndex(j - 1, n))];
  const cv::Point2d q1 = s.control[static_cast<std::size_t>(j)];
  const cv::Point2d q2 = s.control[static_cast<std::size_t>(wrapIndex(j + 1, n))];
  const cv::Point2d m0 = s.knot(j), m1 = s.knot(j + 1);
  if (tb.dot(q2 - q0) < 0) tb = -tb;
  tb = unit(tb);
  cv::Point2d a, c;
  double la = 0, lb = 0;
  // A tangent at b (nearly) parallel to an end tangent meets it far away: then
  // the new control point is put on the tangent at b, half-way to that end.
  const double da = cv::norm(b - m0), dc = cv::norm(m1 - b);
  if (!intersectLines(m0, q1 - q0, b, tb, a, &la, &lb) || la < 0 || lb > 0 || cv::norm(a - b) > 2 * da)
    a = b - tb * (0.5 * da);
  if (!intersectLines(b, tb, m1, q2 - q1, c, &la, &lb) || la < 0 || lb > 0 || cv::norm(c - b) > 2 * dc)
    c = b + tb * (0.5 * dc);
  const cv::Point2d chord = m1 - m0;  // the new control polygon must progress along the span
  if ((b - a).dot(chord) < 0 || (c - b).dot(chord) < 0) a = c = b;  // else: a double control point at b
  return {a, c};
}

constexpr double kCornerDeg = 60;  ///< a turn of the contour above this at b is a corner

/// Turn of the contour at i (deg) between p_{i-h} -> p_i and p_i -> p_{i+h}.
double turnDeg(const std::vector<cv::Point2d>& c, int i, int h) {
  const int n = static_cast<int>(c.size());
  const cv::Point2d p = c[static_cast<std::size_t>(i)];
  const cv::Point2d a = p - c[static_cast<std::size_t>(wrapIndex(i - h, n))];
  const cv::Point2d b = c[static_cast<std::size_t>(wrapIndex(i + h, n))] - p;
  return std::abs(std::atan2(a.x * b.y - a.y * b.x, a.dot(b))) * 180 / M_PI;
}

struct Worst {
  double error_px = 0;
  cv::Point2d at;
};

Worst maxError(const std::vector<SpanError>& e) {
  Worst w;
  for (const auto& x : e)
    if (x.max_error_px >= w.error_px) w = {x.max_error_px, x.break_location};
  return w;
}

/// Middle contour index of the cyclic arc a .. b.
int middleIndex(int a, int b, int n) { return wrapIndex(a + wrapIndex(b - a, n) / 2, n); }

/// Applies deletion cases 1-2 to the spline and its knot indices; returns the number deleted.
int deleteControls(QuadraticBSpline& s, std::vector<int>& knots, const std::vector<SpanError>& err, int np) {
  const int n = s.spans();
  std::vector<bool> drop(static_cast<std::size_t>(n), false);
  int dropped = 0;
  for (int j = 0; j < n; ++j) {
    const SpanError& e = err[static_cast<std::size_t>(j)];
    const int victim = e.start_missing || e.normals_cross ? j : e.end_missing ? wrapIndex(j + 1, n) : -1;
    if (victim < 0 || drop[static_cast<std::size_t>(victim)] || n - dropped <= 4) continue;
    drop[static_cast<std::size_t>(victim)] =
        true;  // case 1: the second of Q_{j-1}, Q_j, Q_{j+1}; 2: the third
    ++dropped;
  }
  if (dropped == 0) return 0;
  QuadraticBSpline out;
  std::vector<int> k;
  for (int j = 0; j < n; ++j) {
    if (drop[static_cast<std::size_t>(j)]) continue;
    int first = j;  // knots first .. j merge into the knot before the kept Q_j
    while (drop[static_cast<std::size_t>(wrapIndex(first - 1, n))]) first = wrapIndex(first - 1, n);
    out.control.push_back(s.control[static_cast<std::size_t>(j)]);
    k.push_back(middleIndex(knots[static_cast<std::size_t>(first)], knots[static_cast<std::size_t>(j)], np));
  }
  s = std::move(out);
  knots = std::move(k);
  return dropped;
}

/// Deletion cases 1-2, kept only when they lower the maximum error (on a
/// complex contour they could otherwise remove control point after control point).
int tryDeletions(QuadraticBSpline& s, std::vector<int>& knots, const std::vector<SpanError>& err,
                 const std::vector<cv::Point2d>& c, double search_px, double error_px) {
  QuadraticBSpline s2 = s;
  std::vector<int> k2 = knots;
  const int deleted = deleteControls(s2, k2, err, static_cast<int>(c.size()));
  if (deleted == 0) return 0;
  k2 = associateKnots(s2, c, std::move(k2));
  if (maxError(splineErrors(s2, c, k2, search_px)).error_px >= error_px) return 0;
  s = std::move(s2);
  knots = std::move(k2);
  return deleted;
}

/// Splits every span over E at its break location (see bspline_fit.hpp for
/// degenerate arcs); returns the number split, `deleted` the control points deleted.
int splitSpans(QuadraticBSpline& s, std::vector<int>& knots, const std::vector<SpanError>& err,
               const std::vector<cv::Point2d>& c, double accuracy_px, int h, int n_max,
               std::vector<cv::Point2d>& breaks, int& deleted) {
  QuadraticBSpline next;
  std::vector<int> k;
  int splits = 0;
  deleted = 0;
  for (int j = 0; j < s.spans(); ++j) {
    const SpanError& e = err[static_cast<std::size_t>(j)];
    k.push_back(knots[static_cast<std::size_t>(j)]);
    if (e.max_error_px > accuracy_px && e.break_index < 0) {  // an arc of <= 2 points: snap Q_j onto it
      const int b = knots[static_cast<std::size_t>(wrapIndex(j + 1, s.spans()))];
      const cv::Point2d q = 0.5 * (c[static_cast<std::size_t>(k.back())] + c[static_cast<std::size_t>(b)]);
      if (cv::norm(q - s.control[static_cast<std::size_t>(j)]) > 1e-6) {
        next.control.push_back(q);
        ++splits;
      } else if (s.spans() - deleted > 4) {  // already snapped: delete Q_j, knots j and j+1 merge
        k.pop_back();
        ++deleted;
      } else {
        next.control.push_back(q);
      }
      continue;
    }
    if (e.max_error_px <= accuracy_px || s.spans() + splits >= n_max) {
      next.control.push_back(s.control[static_cast<std::size_t>(j)]);
      continue;
    }
    const int np = static_cast<int>(c.size());
    const int before = wrapIndex(e.break_index - knots[static_cast<std::size_t>(j)], np);
    const int after =
        wrapIndex(knots[static_cast<std::size_t>(wrapIndex(j + 1, s.spans()))] - e.break_index, np);
    const int hb = std::max(1, std::min({h, before, after}));  // the tangent stays inside the arc
    if (before + after < 8 ||
        turnDeg(c, e.break_index, std::min(hb, 3)) > kCornerDeg) {  // tiny arc or corner
      next.control.push_back(e.break_location);  // a corner: a double control point, the curve passes
      next.control.push_back(e.break_location);  // through b with two straight half-spans
    } else {
      const auto [qa, qb] = splitControls(s, j, e.break_location, contourTangent(c, e.break_index, hb));
      next.control.push_back(qa);
      next.control.push_back(qb);
    }
    k.push_back(e.break_index);
    breaks.push_back(e.break_location);
    ++splits;
  }
  if (splits + deleted > 0) s = std::move(next), knots = std::move(k);
  return splits;
}

}  // namespace

BSplineFitResult fitBSpline(const std::vector<cv::Point2d>& c, const BSplineFitParams& p) {
  if (c.size() < 8) throw std::invalid_argument("B-spline setup needs a contour of at least 8 points");
  const auto t0 = std::chrono::steady_clock::now();
  BSplineFitResult r;
  r.characteristic = characteristicPoints(c, p, &r.k);
  r.initial = initialSpline(c, r.characteristic, r.k);
  r.spline = r.initial;
  const int np = static_cast<int>(c.size());
  std::vector<int> knots = associateKnots(r.spline, c, selectedSites(r.characteristic));
  const double area = std::abs(cv::contourArea(std::vector<cv::Point2f>(c.begin(), c.end())));
  const double search =
      p.search_px > 0 ? p.search_px : std::max({10.0, 5 * p.accuracy_px, 0.1 * std::sqrt(area)});
  const int h = std::max(1, r.k / 2);
  const int n_max = std::max(4, np / 2);
  bool split_yet = false;
  for (int it = 0;; ++it) {
    const auto err = splineErrors(r.spline, c, knots, search);
    const Worst worst = maxError(err);
    BSplineIteration log{r.spline.spans(), worst.error_px, worst.at, 0, 0};
    r.achieved_accuracy_px = worst.error_px;
    r.converged = worst.error_px <= p.accuracy_px;
    if (r.converged || it == p.max_iterations) {
      r.stop_reason = r.converged ? "converged" : "iteration cap";
      r.log.push_back(log);
      break;
    }
    if (!split_yet) log.deletions = tryDeletions(r.spline, knots, err, c, search, worst.error_px);
    if (log.deletions == 0) {
      std::vector<cv::Point2d> breaks;
      log.splits = splitSpans(r.spline, knots, err, c, p.accuracy_px, h, n_max, breaks, log.deletions);
      if (log.splits + log.deletions == 0) {
        r.stop_reason = r.spline.spans() >= n_max ? "control-point cap (N/2)" : "no span over E can be split";
        r.log.push_back(log);
        break;
      }
      split_yet = true;
      r.break_locations = std::move(breaks);
    }
    knots = associateKnots(r.spline, c, std::move(knots));
    r.log.push_back(log);
    ++r.iterations;
  }
  r.knot_index = std::move(knots);
  r.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace gw

// Refinement step of the automatic B-spline setup (thesis 4.4.2, l. 1105-1123).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "bspline/bspline_fit.hpp"
#include "common/cyclic_index.hpp"

namespace gw {
namespace {

cv::Point2d unit(cv::Point2d v) {
  const double l = std::hypot(v.x, v.y);
  return l > 1e-12 ? v * (1.0 / l) : cv::Point2d(0, 0);
}

/// Nearest crossing of the line p + l n with the closed contour, |l| <= max_l.
bool normalCorrespondence(cv::Point2d p, cv::Point2d n, const std::vector<cv::Point2d>& c, double max_l,
                          double& l_out, cv::Point2d& q_out, int& index_out) {
  bool found = false;
  double best = max_l;
  const std::size_t m = c.size();
  for (std::size_t i = 0; i < m; ++i) {
    const cv::Point2d a = c[i], e = c[(i + 1) % m] - a;
    cv::Point2d x;
    double l = 0, mu = 0;
    if (!intersectLines(p, n, a, e, x, &l, &mu) || mu < 0 || mu > 1) continue;
    if (std::abs(l) <= best) {
      best = std::abs(l);
      l_out = l;
      q_out = x;
      index_out = static_cast<int>(mu < 0.5 ? i : (i + 1) % m);
      found = true;
    }
  }
  return found;
}

SpanError spanError(const QuadraticBSpline& s, int j, const std::vector<cv::Point2d>& c, double search_px) {
  SpanError e;
  const double len = cv::norm(s.knot(j + 1) - s.control[static_cast<std::size_t>(j)]) +
                     cv::norm(s.control[static_cast<std::size_t>(j)] - s.knot(j));
  const int samples = std::max(8, static_cast<int>(std::ceil(len)));
  double l_first = 0, l_last = 0;
  for (int k = 0; k <= samples; ++k) {
    const double t = static_cast<double>(k) / samples;
    const cv::Point2d p = s.spanPoint(j, t), tg = s.spanTangent(j, t);
    const cv::Point2d n = unit({tg.y, -tg.x});
    double l = 0;
    cv::Point2d q;
    int idx = 0;
    const bool ok = normalCorrespondence(p, n, c, search_px, l, q, idx);
    if (k == 0) e.start_missing = !ok, l_first = l;
    if (k == samples) e.end_missing = !ok, l_last = l;
    if (ok && std::abs(l) > e.max_error_px) {
      e.max_error_px = std::abs(l);
      e.break_location = q;
      e.break_index = idx;
    }
  }
  if (!e.start_missing && !e.end_missing) {  // do the end normals cross before the contour?
    const cv::Point2d p0 = s.spanPoint(j, 0), p1 = s.spanPoint(j, 1);
    const cv::Point2d t0 = s.spanTangent(j, 0), t1 = s.spanTangent(j, 1);
    cv::Point2d x;
    double a = 0, b = 0;
    if (intersectLines(p0, unit({t0.y, -t0.x}), p1, unit({t1.y, -t1.x}), x, &a, &b))
      e.normals_cross = a * l_first > 0 && b * l_last > 0 && std::abs(a) < std::abs(l_first) &&
                        std::abs(b) < std::abs(l_last);
  }
  return e;
}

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
  if (!intersectLines(m0, q1 - q0, b, tb, a, &la, &lb) || la < 0 || lb > 0)
    a = b - tb * (0.5 * cv::norm(b - m0));
  if (!intersectLines(b, tb, m1, q2 - q1, c, &la, &lb) || la < 0 || lb > 0)
    c = b + tb * (0.5 * cv::norm(m1 - b));
  return {a, c};
}

/// Contour -> spline: every contour point farther than the span's current error
/// from the whole spline makes it the span's break location (the span holding
/// the nearest spline point), so a spline that skips part of the contour fails.
void addReverseErrors(const QuadraticBSpline& s, const std::vector<cv::Point2d>& c,
                      std::vector<SpanError>& err) {
  std::vector<cv::Point2d> pts;
  std::vector<int> span_of;
  for (int j = 0; j < s.spans(); ++j)
    for (int k = 0; k < 16; ++k) pts.push_back(s.spanPoint(j, k / 16.0)), span_of.push_back(j);
  for (std::size_t i = 0; i < c.size(); ++i) {
    double best = 1e300;
    std::size_t arg = 0;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const cv::Point2d a = pts[k], d = pts[(k + 1) % pts.size()] - a;
      const double t = std::clamp((c[i] - a).dot(d) / std::max(d.dot(d), 1e-12), 0.0, 1.0);
      const double dd = cv::norm(c[i] - (a + t * d));
      if (dd < best) best = dd, arg = k;
    }
    SpanError& e = err[static_cast<std::size_t>(span_of[arg])];
    if (best > e.max_error_px) {
      e.max_error_px = best;
      e.break_location = c[i];
      e.break_index = static_cast<int>(i);
    }
  }
}

}  // namespace

std::vector<SpanError> splineErrors(const QuadraticBSpline& s, const std::vector<cv::Point2d>& c,
                                    double search_px) {
  std::vector<SpanError> out;
  out.reserve(s.control.size());
  for (int j = 0; j < s.spans(); ++j) out.push_back(spanError(s, j, c, search_px));
  addReverseErrors(s, c, out);
  return out;
}

namespace {

double maxError(const std::vector<SpanError>& e) {
  double m = 0;
  for (const auto& x : e) m = std::max(m, x.max_error_px);
  return m;
}

/// Applies deletion cases 1-2; returns the number of control points deleted.
int deleteControls(QuadraticBSpline& s, const std::vector<SpanError>& err) {
  const int n = s.spans();
  std::vector<bool> drop(static_cast<std::size_t>(n), false);
  for (int j = 0; j < n; ++j) {
    if (err[static_cast<std::size_t>(j)].start_missing || err[static_cast<std::size_t>(j)].normals_cross)
      drop[static_cast<std::size_t>(j)] = true;  // case 1: the second of Q_{j-1}, Q_j, Q_{j+1}
    else if (err[static_cast<std::size_t>(j)].end_missing)
      drop[static_cast<std::size_t>(wrapIndex(j + 1, n))] = true;  // case 2: the third
  }
  QuadraticBSpline out;
  int deleted = 0;
  for (int j = 0; j < n; ++j) {
    if (drop[static_cast<std::size_t>(j)] && n - deleted > 4)
      ++deleted;
    else
      out.control.push_back(s.control[static_cast<std::size_t>(j)]);
  }
  s = std::move(out);
  return deleted;
}

}  // namespace

BSplineFitResult fitBSpline(const std::vector<cv::Point2d>& c, const BSplineFitParams& p) {
  if (c.size() < 8) throw std::invalid_argument("B-spline setup needs a contour of at least 8 points");
  const auto t0 = std::chrono::steady_clock::now();
  BSplineFitResult r;
  r.characteristic = characteristicPoints(c, p, &r.k);
  r.initial = initialSpline(c, r.characteristic, r.k);
  r.spline = r.initial;
  const double area = std::abs(cv::contourArea(std::vector<cv::Point2f>(c.begin(), c.end())));
  const double search =
      p.search_px > 0 ? p.search_px : std::max({10.0, 5 * p.accuracy_px, 0.1 * std::sqrt(area)});
  const int h = std::max(1, r.k / 2);
  const int n_max = std::max(4, static_cast<int>(c.size()) / 2);
  bool split_yet = false;
  for (int it = 0; it <= p.max_iterations; ++it) {
    const auto err = splineErrors(r.spline, c, search);
    BSplineIteration log{r.spline.spans(), maxError(err), 0, 0};
    r.achieved_accuracy_px = log.max_error_px;
    r.converged = log.max_error_px <= p.accuracy_px;
    if (it == p.max_iterations) break;
    if (!split_yet) log.deletions = deleteControls(r.spline, err);
    if (log.deletions == 0) {
      if (r.converged) {
        r.log.push_back(log);
        break;
      }
      QuadraticBSpline next;
      std::vector<cv::Point2d> breaks;
      for (int j = 0; j < r.spline.spans(); ++j) {
        const SpanError& e = err[static_cast<std::size_t>(j)];
        if (e.max_error_px <= p.accuracy_px || r.spline.spans() + log.splits >= n_max) {
          next.control.push_back(r.spline.control[static_cast<std::size_t>(j)]);
          continue;
        }
        const auto [qa, qb] =
            splitControls(r.spline, j, e.break_location, contourTangent(c, e.break_index, h));
        next.control.push_back(qa);
        next.control.push_back(qb);
        breaks.push_back(e.break_location);
        ++log.splits;
      }
      if (log.splits == 0) {
        r.log.push_back(log);
        break;
      }
      r.spline = std::move(next);
      split_yet = true;
      r.break_locations = std::move(breaks);
    }
    r.log.push_back(log);
    ++r.iterations;
  }
  r.time_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace gw

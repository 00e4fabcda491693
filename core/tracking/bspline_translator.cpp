#include "tracking/bspline_translator.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <mutex>

#include "common/cyclic_index.hpp"
#include "tracking/moments_translator.hpp"

namespace gw {
namespace {

cv::Point2d apply(const cv::Matx23d& m, cv::Point2d p) {
  return {m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2), m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2)};
}

/// Closest point to p on the closed polyline c: segment index and parameter along it.
std::pair<std::size_t, double> closestOnPolyline(const std::vector<cv::Point2d>& c, cv::Point2d p) {
  double best = 1e300;
  std::pair<std::size_t, double> out{0, 0};
  for (std::size_t i = 0; i < c.size(); ++i) {
    const cv::Point2d a = c[i], d = c[(i + 1) % c.size()] - a;
    const double t = std::clamp((p - a).dot(d) / std::max(d.dot(d), 1e-12), 0.0, 1.0);
    const cv::Point2d q = a + t * d;
    const double dist = (p - q).dot(p - q);
    if (dist < best) best = dist, out = {i, t};
  }
  return out;
}

cv::Point2d onPolyline(const std::vector<cv::Point2d>& c, std::pair<std::size_t, double> at) {
  return c[at.first] + at.second * (c[(at.first + 1) % c.size()] - c[at.first]);
}

/// Least-squares similarity y ~ s R x + t of point pairs (Umeyama, 2D, via complex numbers).
cv::Matx23d similarityFromPairs(const std::vector<cv::Point2d>& x, const std::vector<cv::Point2d>& y) {
  cv::Point2d mx(0, 0), my(0, 0);
  for (std::size_t i = 0; i < x.size(); ++i) mx += x[i], my += y[i];
  mx *= 1.0 / static_cast<double>(x.size());
  my *= 1.0 / static_cast<double>(x.size());
  std::complex<double> z(0, 0);
  double xx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const std::complex<double> a(x[i].x - mx.x, x[i].y - mx.y), b(y[i].x - my.x, y[i].y - my.y);
    z += std::conj(a) * b;
    xx += std::norm(a);
  }
  const std::complex<double> r = xx > 0 ? z / xx : std::complex<double>(1, 0);
  const cv::Point2d t =
      my - cv::Point2d(r.real() * mx.x - r.imag() * mx.y, r.imag() * mx.x + r.real() * mx.y);
  return {r.real(), -r.imag(), t.x, r.imag(), r.real(), t.y};
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

cv::Matx23d similarity(double scale, double angle, cv::Point2d from_c, cv::Point2d to_c) {
  const double c = scale * std::cos(angle), s = scale * std::sin(angle);
  return {c, -s, to_c.x - (c * from_c.x - s * from_c.y), s, c, to_c.y - (s * from_c.x + c * from_c.y)};
}

double matScale(const cv::Matx23d& m) { return std::hypot(m(0, 0), m(1, 0)); }

cv::Point2d unit(cv::Point2d v) {
  const double l = std::hypot(v.x, v.y);
  return l > 1e-12 ? v * (1.0 / l) : cv::Point2d(1, 0);
}

}  // namespace

namespace {

/// Closest-point pairs in both directions (moved `from` -> `to` and `to` ->
/// moved `from`), the pre-images in `x`, the partners in `y`; returns the
/// larger of the two median distances.
double symmetricPairs(const std::vector<cv::Point2d>& from, const std::vector<cv::Point2d>& to,
                      const cv::Matx23d& m, std::vector<cv::Point2d>& x, std::vector<cv::Point2d>& y,
                      std::vector<double>& d) {
  x.clear(), y.clear(), d.clear();
  std::vector<cv::Point2d> moved;
  for (const auto& p : from) moved.push_back(apply(m, p));
  for (std::size_t i = 0; i < from.size(); ++i) {
    const cv::Point2d q = onPolyline(to, closestOnPolyline(to, moved[i]));
    x.push_back(from[i]), y.push_back(q), d.push_back(cv::norm(moved[i] - q));
  }
  const double med_a = median(d);
  const std::size_t step = std::max<std::size_t>(1, to.size() / std::max<std::size_t>(1, from.size()));
  std::vector<double> back;
  for (std::size_t i = 0; i < to.size(); i += step) {
    const auto at = closestOnPolyline(moved, to[i]);
    x.push_back(onPolyline(from, at)), y.push_back(to[i]);
    d.push_back(cv::norm(onPolyline(moved, at) - to[i]));
    back.push_back(d.back());
  }
  return std::max(med_a, median(back));
}

/// At most `count` points of v, evenly spaced by index.
std::vector<cv::Point2d> every(const std::vector<cv::Point2d>& v, std::size_t count) {
  if (v.size() <= count) return v;
  std::vector<cv::Point2d> out;
  for (std::size_t i = 0; i < count; ++i) out.push_back(v[i * v.size() / count]);
  return out;
}

}  // namespace

cv::Matx23d fitSimilarity(const std::vector<cv::Point2d>& from, const std::vector<cv::Point2d>& to,
                          const cv::Matx23d& start, int iterations, double* median_px) {
  cv::Matx23d m = start;
  std::vector<cv::Point2d> x, y, xs, ys;
  std::vector<double> d;
  for (int it = 0; it <= iterations; ++it) {
    const double med = symmetricPairs(from, to, m, x, y, d);
    if (median_px) *median_px = med;
    if (it == iterations) break;
    xs.clear(), ys.clear();
    for (std::size_t i = 0; i < x.size(); ++i)
      if (d[i] <= 3 * med + 1) xs.push_back(x[i]), ys.push_back(y[i]);
    if (xs.size() < 3) break;
    const cv::Matx23d next = similarityFromPairs(xs, ys);
    double change = 0;
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 3; ++c)
        change = std::max(change, std::abs(next(r, c) - m(r, c)) * (c == 2 ? 1.0 : 100.0));
    m = next;
    if (change < 1e-4) iterations = it + 1;  // converged: one more pass for the distances
  }
  return m;
}

SplineRrp splineRrp(const QuadraticBSpline& s, int samples, cv::Point2d p, double scale) {
  const int fine = samples * 32;
  double best = 1e300, u_best = 0;
  for (int i = 0; i < fine; ++i) {
    const double u = static_cast<double>(i) / fine;
    const cv::Point2d q = s.at(u);
    const double dd = (q - p).dot(q - p);
    if (dd < best) best = dd, u_best = u;
  }
  SplineRrp r;
  const double x = u_best * samples;
  r.ref = std::min(samples - 1, static_cast<int>(std::floor(x)));
  r.interp = x - r.ref;
  const cv::Point2d t = unit(s.tangentAt(u_best)), n(t.y, -t.x), v = (p - s.at(u_best)) * (1.0 / scale);
  r.along = v.dot(t);
  r.off = v.dot(n);
  return r;
}

cv::Point2d fromSplineRrp(const QuadraticBSpline& s, int samples, const SplineRrp& c, double scale) {
  const double u = (c.ref + c.interp) / samples;
  const cv::Point2d t = unit(s.tangentAt(u)), n(t.y, -t.x);
  return s.at(u) + scale * (c.along * t + c.off * n);
}

QuadraticBSpline BSplineTranslator::referenceSpline(const std::vector<cv::Point2d>& contour) const {
  std::lock_guard<std::mutex> lock(cache_->mutex);
  if (cache_->contour != contour) {
    cache_->contour = contour;
    cache_->spline = fitBSpline(contour, params_.fit).spline;
  }
  return cache_->spline;
}

TranslationResult BSplineTranslator::translate(const GraspPoints& g, const ObjectDescription& ref_obj,
                                               const ObjectDescription& target_obj) const {
  TranslationDiagnostics d;
  d.method = "bspline";
  if (ref_obj.empty() || target_obj.empty() || ref_obj.external().size() < 8 ||
      target_obj.external().size() < 8)
    return TranslationResult::failure(TranslationFailure::EmptyContour,
                                      "bspline: reference or target has no contour", d);
  const auto& ref_c = ref_obj.external().points;
  const auto& tgt_c = target_obj.external().points;
  const QuadraticBSpline ref_s = referenceSpline(ref_c);
  const ShapeMoments mr = descriptionMoments(ref_obj), mt = descriptionMoments(target_obj);
  if (mr.area_px2 <= 0 || mt.area_px2 <= 0)
    return TranslationResult::failure(TranslationFailure::EmptyContour, "bspline: zero-area contour", d);
  const double scale0 = std::sqrt(mt.area_px2 / mr.area_px2);
  const std::vector<cv::Point2d> from = every(ref_s.polyline(3.0), 160), to = every(tgt_c, 320);
  double best_med = 1e300;
  cv::Matx23d best;
  for (double turn : {0.0, M_PI, 0.5 * M_PI, -0.5 * M_PI}) {
    const cv::Matx23d start =
        similarity(scale0, mt.theta_min_rad - mr.theta_min_rad + turn, mr.centroid_px, mt.centroid_px);
    double med = 0;
    const cv::Matx23d m = fitSimilarity(from, to, start, params_.icp_iterations, &med);
    if (med < best_med) best_med = med, best = m;
  }
  const double s = matScale(best);
  d.scale = s;
  d.rotation_deg = std::atan2(best(1, 0), best(0, 0)) * 180 / M_PI;
  d.fit_error_px = best_med;
  d.spline_control_points = ref_s.spans();
  const QuadraticBSpline tgt_s = transformed(ref_s, best);
  d.spline_control_px = tgt_s.control;
  if (params_.max_fit_error_rel > 0 && best_med > params_.max_fit_error_rel * std::sqrt(mt.area_px2))
    return TranslationResult::failure(
        TranslationFailure::SplineFitFailed,
        "bspline: the moved reference spline fits the target contour with median " +
            std::to_string(best_med) + " px",
        d);
  const int m = 8 * ref_s.spans();
  const cv::Point2d p1 = fromSplineRrp(tgt_s, m, splineRrp(ref_s, m, g.p1_px, 1.0), s);
  const cv::Point2d p2 = fromSplineRrp(tgt_s, m, splineRrp(ref_s, m, g.p2_px, 1.0), s);
  TranslationResult r;
  r.diagnostics = d;
  r.grasp.projected_p1_px = p1;
  r.grasp.projected_p2_px = p2;
  std::string msg;
  if (!snapToContour(target_obj, p1, p2, r.grasp, msg))
    return TranslationResult::failure(TranslationFailure::GraspLineMissesContour, msg, r.diagnostics);
  r.ok = true;
  return r;
}

}  // namespace gw

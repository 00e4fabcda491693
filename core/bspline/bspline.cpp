#include "bspline/bspline.hpp"

#include <cmath>

#include "common/cyclic_index.hpp"

namespace gw {

cv::Point2d QuadraticBSpline::spanPoint(int j, double t) const {
  const int n = spans();
  const cv::Point2d& a = control[static_cast<std::size_t>(wrapIndex(j - 1, n))];
  const cv::Point2d& b = control[static_cast<std::size_t>(wrapIndex(j, n))];
  const cv::Point2d& c = control[static_cast<std::size_t>(wrapIndex(j + 1, n))];
  return 0.5 * (1 - t) * (1 - t) * a + (0.5 + t - t * t) * b + 0.5 * t * t * c;
}

cv::Point2d QuadraticBSpline::spanTangent(int j, double t) const {
  const int n = spans();
  const cv::Point2d& a = control[static_cast<std::size_t>(wrapIndex(j - 1, n))];
  const cv::Point2d& b = control[static_cast<std::size_t>(wrapIndex(j, n))];
  const cv::Point2d& c = control[static_cast<std::size_t>(wrapIndex(j + 1, n))];
  return -(1 - t) * a + (1 - 2 * t) * b + t * c;
}

namespace {
void split(double u, int n, int& j, double& t) {
  double x = (u - std::floor(u)) * n;
  j = static_cast<int>(std::floor(x));
  if (j >= n) j = n - 1;
  t = x - j;
}
}  // namespace

cv::Point2d QuadraticBSpline::at(double u) const {
  int j = 0;
  double t = 0;
  split(u, spans(), j, t);
  return spanPoint(j, t);
}

cv::Point2d QuadraticBSpline::tangentAt(double u) const {
  int j = 0;
  double t = 0;
  split(u, spans(), j, t);
  return spanTangent(j, t);
}

cv::Point2d QuadraticBSpline::knot(int j) const {
  const int n = spans();
  return 0.5 * (control[static_cast<std::size_t>(wrapIndex(j - 1, n))] +
                control[static_cast<std::size_t>(wrapIndex(j, n))]);
}

std::vector<cv::Point2d> QuadraticBSpline::sample(int count) const {
  std::vector<cv::Point2d> out;
  if (control.empty() || count <= 0) return out;
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) out.push_back(at(static_cast<double>(i) / count));
  return out;
}

std::vector<cv::Point2d> QuadraticBSpline::polyline(double step_px) const {
  std::vector<cv::Point2d> out;
  for (int j = 0; j < spans(); ++j) {
    const double len = cv::norm(knot(j + 1) - control[static_cast<std::size_t>(j)]) +
                       cv::norm(control[static_cast<std::size_t>(j)] - knot(j));
    const int m = std::max(2, static_cast<int>(std::ceil(len / std::max(step_px, 1e-3))));
    for (int i = 0; i < m; ++i) out.push_back(spanPoint(j, static_cast<double>(i) / m));
  }
  return out;
}

QuadraticBSpline transformed(const QuadraticBSpline& s, const cv::Matx23d& m) {
  QuadraticBSpline r;
  r.control.reserve(s.control.size());
  for (const auto& p : s.control)
    r.control.emplace_back(m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2), m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2));
  return r;
}

bool intersectLines(cv::Point2d p, cv::Point2d d, cv::Point2d q, cv::Point2d e, cv::Point2d& out, double* a,
                    double* b) {
  const double den = d.x * e.y - d.y * e.x;
  const double scale = std::hypot(d.x, d.y) * std::hypot(e.x, e.y);
  if (scale < 1e-18 || std::abs(den) < 1e-9 * scale) return false;
  const cv::Point2d w = q - p;
  const double aa = (w.x * e.y - w.y * e.x) / den;
  const double bb = (w.x * d.y - w.y * d.x) / den;
  out = p + aa * d;
  if (a) *a = aa;
  if (b) *b = bb;
  return true;
}

}  // namespace gw

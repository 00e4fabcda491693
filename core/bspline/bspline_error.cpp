// Error between a B-spline and its reference contour (thesis 4.4.2):
// knots tied to contour points in order, each span measured against its own arc.
#include <algorithm>
#include <cmath>

#include "bspline/bspline_fit.hpp"
#include "common/cyclic_index.hpp"
#include "common/geometry.hpp"

namespace gw {
namespace {

/// Distance from p to the open polyline `pl`; `vertex` = the polyline vertex nearest to the foot.
double polylineDistance(cv::Point2d p, const std::vector<cv::Point2d>& pl, int* vertex = nullptr) {
  double best = cv::norm(p - pl.front());
  int arg = 0;
  for (std::size_t i = 0; i + 1 < pl.size(); ++i) {
    const cv::Point2d a = pl[i], d = pl[i + 1] - a;
    const double t = std::clamp((p - a).dot(d) / std::max(d.dot(d), 1e-12), 0.0, 1.0);
    const double dd = cv::norm(p - (a + t * d));
    if (dd < best) best = dd, arg = static_cast<int>(t < 0.5 ? i : i + 1);
  }
  if (vertex) *vertex = arg;
  return best;
}

/// Nearest crossing of the line p + l n with the open polyline `pl`, |l| <= max_l.
bool normalCrossing(cv::Point2d p, cv::Point2d n, const std::vector<cv::Point2d>& pl, double max_l,
                    double& l_out) {
  bool found = false;
  double best = max_l;
  for (std::size_t i = 0; i + 1 < pl.size(); ++i) {
    cv::Point2d x;
    double l = 0, mu = 0;
    if (!intersectLines(p, n, pl[i], pl[i + 1] - pl[i], x, &l, &mu) || mu < 0 || mu > 1) continue;
    if (std::abs(l) <= best) best = std::abs(l), l_out = l, found = true;
  }
  return found;
}

int arcLength(int a, int b, int n) { return wrapIndex(b - a, n); }

/// Contour points from index `from`, `count` of them (cyclic).
std::vector<cv::Point2d> arcPoints(const std::vector<cv::Point2d>& c, int from, int count) {
  std::vector<cv::Point2d> out;
  const int n = static_cast<int>(c.size());
  for (int i = 0; i < count; ++i) out.push_back(c[static_cast<std::size_t>(wrapIndex(from + i, n))]);
  return out;
}

std::vector<cv::Point2d> spanSamples(const QuadraticBSpline& s, int j) {
  const std::size_t q = static_cast<std::size_t>(wrapIndex(j, s.spans()));
  const double len = cv::norm(s.knot(j + 1) - s.control[q]) + cv::norm(s.control[q] - s.knot(j));
  const int m = std::max(8, static_cast<int>(std::ceil(len)));
  std::vector<cv::Point2d> out;
  for (int k = 0; k <= m; ++k) out.push_back(s.spanPoint(j, static_cast<double>(k) / m));
  return out;
}

struct Arcs {  // contour indices of span j's arc, and of its extension by half the neighbouring arcs
  int from = 0, count = 0, ext_from = 0, ext_count = 0;
};

Arcs arcsOf(const std::vector<int>& k, int j, int n_points) {
  const int n = static_cast<int>(k.size());
  const int a = k[static_cast<std::size_t>(j)], b = k[static_cast<std::size_t>(wrapIndex(j + 1, n))];
  const int before = arcLength(k[static_cast<std::size_t>(wrapIndex(j - 1, n))], a, n_points);
  const int after = arcLength(b, k[static_cast<std::size_t>(wrapIndex(j + 2, n))], n_points);
  Arcs r;
  r.from = a;
  r.count = arcLength(a, b, n_points) + 1;
  r.ext_from = wrapIndex(a - before / 2, n_points);
  r.ext_count = std::min(n_points, r.count + before / 2 + after / 2);
  return r;
}

void deletionFlags(const QuadraticBSpline& s, int j, const std::vector<cv::Point2d>& ext, double search_px,
                   SpanError& e) {
  const cv::Point2d p0 = s.spanPoint(j, 0), p1 = s.spanPoint(j, 1);
  const cv::Point2d t0 = s.spanTangent(j, 0), t1 = s.spanTangent(j, 1);
  const cv::Point2d n0 = unit({t0.y, -t0.x}), n1 = unit({t1.y, -t1.x});
  double l0 = 0, l1 = 0;
  e.start_missing = !normalCrossing(p0, n0, ext, search_px, l0);
  e.end_missing = !normalCrossing(p1, n1, ext, search_px, l1);
  if (e.start_missing || e.end_missing) return;
  cv::Point2d x;
  double a = 0, b = 0;  // do the end normals cross before the contour?
  if (intersectLines(p0, n0, p1, n1, x, &a, &b))
    e.normals_cross = a * l0 > 0 && b * l1 > 0 && std::abs(a) < std::abs(l0) && std::abs(b) < std::abs(l1);
}

SpanError spanError(const std::vector<std::vector<cv::Point2d>>& samples, int j,
                    const std::vector<cv::Point2d>& c, const Arcs& arcs) {
  const int n = static_cast<int>(samples.size()), np = static_cast<int>(c.size());
  const auto& own = samples[static_cast<std::size_t>(j)];
  const auto& prev = samples[static_cast<std::size_t>(wrapIndex(j - 1, n))];
  const auto& next = samples[static_cast<std::size_t>(wrapIndex(j + 1, n))];
  SpanError e;
  int worst = arcs.from;                  // contour index of the worst correspondence
  for (int m = 0; m < arcs.count; ++m) {  // (a) arc -> curve
    const cv::Point2d p = c[static_cast<std::size_t>(wrapIndex(arcs.from + m, np))];
    const double d =
        std::min(polylineDistance(p, own), polylineDistance(p, 2 * m < arcs.count ? prev : next));
    if (d > e.max_error_px) e.max_error_px = d, worst = wrapIndex(arcs.from + m, np);
  }
  const auto ext = arcPoints(c, arcs.ext_from, arcs.ext_count);
  for (const cv::Point2d& p : own) {  // (b) curve -> extended arc
    int v = 0;
    const double d = polylineDistance(p, ext, &v);
    if (d > e.max_error_px) e.max_error_px = d, worst = wrapIndex(arcs.ext_from + v, np);
  }
  if (arcs.count >= 3) {  // the break location: strictly inside the own arc
    const int off = std::clamp(arcLength(arcs.from, worst, np), 1, arcs.count - 2);
    const int off_ext = arcLength(arcs.ext_from, worst, np);
    const bool outside = off_ext < arcLength(arcs.ext_from, arcs.from, np);  // before the own arc
    e.break_index = wrapIndex(arcs.from + (outside ? 1 : off), np);
  }
  e.break_location = c[static_cast<std::size_t>(e.break_index >= 0 ? e.break_index : worst)];
  return e;
}

}  // namespace

std::vector<int> selectedSites(const std::vector<CharacteristicPoint>& pts) {
  std::vector<int> sites;
  for (const auto& p : pts)
    if (p.selected) sites.push_back(p.index);
  std::sort(sites.begin(), sites.end());
  sites.erase(std::unique(sites.begin(), sites.end()), sites.end());
  return sites;
}

std::vector<int> associateKnots(const QuadraticBSpline& s, const std::vector<cv::Point2d>& c,
                                std::vector<int> k) {
  const int n = s.spans(), np = static_cast<int>(c.size());
  if (static_cast<int>(k.size()) != n || n < 2) return k;
  auto dist = [&](int i, cv::Point2d m) {
    return cv::norm(c[static_cast<std::size_t>(wrapIndex(i, np))] - m);
  };
  for (int j = 0; j < n; ++j) {
    const cv::Point2d m = s.knot(j);
    const int lo = k[static_cast<std::size_t>(wrapIndex(j - 1, n))];
    const int room_back = arcLength(lo, k[static_cast<std::size_t>(j)], np) - 1;
    const int room_fwd =
        arcLength(k[static_cast<std::size_t>(j)], k[static_cast<std::size_t>(wrapIndex(j + 1, n))], np) - 1;
    int at = 0;  // offset from the prior, in [-room_back, room_fwd]
    for (bool moved = true; moved;) {
      moved = false;
      for (int step : {-1, 1}) {
        const int to = at + step;
        if (to < -room_back || to > room_fwd) continue;
        if (dist(k[static_cast<std::size_t>(j)] + to, m) < dist(k[static_cast<std::size_t>(j)] + at, m))
          at = to, moved = true;
      }
    }
    k[static_cast<std::size_t>(j)] = wrapIndex(k[static_cast<std::size_t>(j)] + at, np);
  }
  return k;
}

std::vector<SpanError> splineErrors(const QuadraticBSpline& s, const std::vector<cv::Point2d>& c,
                                    const std::vector<int>& knot_index, double search_px) {
  const int n = s.spans(), np = static_cast<int>(c.size());
  std::vector<std::vector<cv::Point2d>> samples;
  for (int j = 0; j < n; ++j) samples.push_back(spanSamples(s, j));
  std::vector<SpanError> out;
  for (int j = 0; j < n; ++j) {
    const Arcs arcs = arcsOf(knot_index, j, np);
    out.push_back(spanError(samples, j, c, arcs));
    deletionFlags(s, j, arcPoints(c, arcs.ext_from, arcs.ext_count), search_px, out.back());
  }
  return out;
}

}  // namespace gw

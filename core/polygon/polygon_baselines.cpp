#include "polygon/polygon_baselines.hpp"
#include "common/elapsed.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>
#include <set>
#include <stdexcept>

namespace gw {
namespace {

/// Best closed polygon with m vertices starting at vertex s; returns E2 and fills `v`.
double bestFromStart(const ChordCost& cost, int s, int m, std::vector<int>& v) {
  const int n = cost.size();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> d(static_cast<std::size_t>(m),
                                     std::vector<double>(static_cast<std::size_t>(n), inf));
  std::vector<std::vector<int>> from(static_cast<std::size_t>(m),
                                     std::vector<int>(static_cast<std::size_t>(n), -1));
  d[0][0] = 0;
  for (int k = 1; k < m; ++k) {
    auto& dk = d[static_cast<std::size_t>(k)];
    const auto& dp = d[static_cast<std::size_t>(k - 1)];
    for (int t = k; t <= n - (m - k); ++t) {
      double best = inf;
      int arg = -1;
      for (int u = k - 1; u < t; ++u) {
        if (dp[static_cast<std::size_t>(u)] == inf) continue;
        const double c = dp[static_cast<std::size_t>(u)] + cost.e2((s + u) % n, (s + t) % n);
        if (c < best) best = c, arg = u;
      }
      dk[static_cast<std::size_t>(t)] = best;
      from[static_cast<std::size_t>(k)][static_cast<std::size_t>(t)] = arg;
    }
  }
  double best = inf;
  int last = -1;
  for (int t = m - 1; t < n; ++t) {
    const double dv = d[static_cast<std::size_t>(m - 1)][static_cast<std::size_t>(t)];
    if (dv == inf) continue;
    const double c = dv + cost.e2((s + t) % n, s);
    if (c < best) best = c, last = t;
  }
  v.assign(static_cast<std::size_t>(m), 0);
  for (int k = m - 1, t = last; k >= 0; --k) {
    v[static_cast<std::size_t>(k)] = (s + t) % n;
    t = from[static_cast<std::size_t>(k)][static_cast<std::size_t>(t)];
  }
  std::sort(v.begin(), v.end());
  return best;
}

}  // namespace

PolygonApprox optimalPolygon(const std::vector<cv::Point2d>& points, int n_vertices,
                             const OptimalPolygonOptions& options, bool* exact) {
  const int n = static_cast<int>(points.size());
  if (n < 3 || n_vertices < 3 || n_vertices > n)
    throw std::invalid_argument("optimal polygon: need 3 <= vertices <= contour points");
  const auto t0 = std::chrono::steady_clock::now();
  const ChordCost cost(points);
  std::vector<int> starts;
  std::vector<int> v, best_v;
  double best = std::numeric_limits<double>::infinity();
  const bool all = n <= options.exact_limit;
  if (all) {
    for (int s = 0; s < n; ++s) starts.push_back(s);
  } else {
    bestFromStart(cost, 0, n_vertices, v);
    std::set<int> cand;
    for (int x : v)
      for (int d = -2; d <= 2; ++d) cand.insert(((x + d) % n + n) % n);
    starts.assign(cand.begin(), cand.end());
    if (options.max_starts > 0 && static_cast<int>(starts.size()) > options.max_starts) {
      std::vector<int> few;
      for (int k = 0; k < options.max_starts; ++k)
        few.push_back(starts[starts.size() * static_cast<std::size_t>(k) /
                             static_cast<std::size_t>(options.max_starts)]);
      starts = few;
    }
  }
  for (int s : starts) {
    const double e = bestFromStart(cost, s, n_vertices, v);
    if (e < best - 1e-12) best = e, best_v = v;
  }
  if (exact) *exact = all;
  PolygonApprox out;
  out.method = "optimal";
  out.exact = all;
  out.starts_tried = static_cast<int>(starts.size()) + (all ? 0 : 1);  // + the first pass (s = 0)
  out.vertices = best_v;
  out.errors = polygonErrors(points, best_v);
  out.time_ms = msSince(t0);
  return out;
}

PolygonApprox optimalPolygonForError(const std::vector<cv::Point2d>& points, double max_e2_px2,
                                     const OptimalPolygonOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const int n = static_cast<int>(points.size());
  int lo = 3, hi = 3;  // exponential search for an upper bound, then bisection
  PolygonApprox best = optimalPolygon(points, hi, options);
  while (best.errors.e2_px2 > max_e2_px2 && hi < n) {
    lo = hi + 1;
    hi = std::min(n, 2 * hi);
    best = optimalPolygon(points, hi, options);
  }
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    PolygonApprox a = optimalPolygon(points, mid, options);
    if (a.errors.e2_px2 <= max_e2_px2) {
      hi = mid;
      best = std::move(a);
    } else {
      lo = mid + 1;
    }
  }
  if (best.errors.n_d != lo) best = optimalPolygon(points, lo, options);
  best.time_ms = msSince(t0);
  return best;
}

PolygonApprox douglasPeucker(const std::vector<cv::Point2d>& points, double epsilon_px) {
  if (points.size() < 3) throw std::invalid_argument("Douglas-Peucker needs at least 3 contour points");
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<cv::Point2f> in, approx;
  std::map<std::pair<float, float>, int> index;
  for (std::size_t i = 0; i < points.size(); ++i) {
    in.emplace_back(static_cast<float>(points[i].x), static_cast<float>(points[i].y));
    index.emplace(std::make_pair(in.back().x, in.back().y), static_cast<int>(i));
  }
  cv::approxPolyDP(in, approx, epsilon_px, true);
  std::set<int> v;
  for (const auto& q : approx) {
    const auto it = index.find({q.x, q.y});
    if (it != index.end()) v.insert(it->second);
  }
  PolygonApprox out;
  out.method = "dp";
  out.vertices.assign(v.begin(), v.end());
  if (out.vertices.empty()) out.vertices.push_back(0);
  out.errors = polygonErrors(points, out.vertices);
  out.time_ms = msSince(t0);
  return out;
}

PolygonApprox douglasPeuckerVertices(const std::vector<cv::Point2d>& points, int n_vertices) {
  const auto t0 = std::chrono::steady_clock::now();
  const cv::Rect2d bb = boundingBox(points);
  double lo = 1e-6, hi = std::hypot(bb.width, bb.height) + 1;
  PolygonApprox best = douglasPeucker(points, hi);
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    PolygonApprox a = douglasPeucker(points, mid);
    if (a.errors.n_d <= n_vertices) {
      hi = mid;
      if (a.errors.n_d >= best.errors.n_d) best = std::move(a);
    } else {
      lo = mid;
    }
  }
  best.time_ms = msSince(t0);
  return best;
}

}  // namespace gw

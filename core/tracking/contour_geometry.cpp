#include "tracking/contour_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/geometry.hpp"

namespace gw {

double axisSkewness(const ObjectDescription& obj, cv::Point2d centroid, cv::Point2d axis) {
  const cv::Point2d perp(-axis.y, axis.x);
  double m0 = 0, m2 = 0, m3 = 0;
  for (const Contour& ct : obj.contours) {
    const std::size_t n = ct.points.size();
    if (n < 3) continue;
    for (std::size_t i = 0; i < n; ++i) {
      const cv::Point2d p = ct.points[i] - centroid, q = ct.points[i + 1 == n ? 0 : i + 1] - centroid;
      const double x0 = p.dot(axis), x1 = q.dot(axis);
      const double dy = q.dot(perp) - p.dot(perp);
      // integral of x^k dA = closed integral of x^{k+1}/(k+1) dy (Green), exact on segments.
      m0 += dy * (x0 + x1) / 2.0;
      m2 += dy * (x0 * x0 * x0 + x0 * x0 * x1 + x0 * x1 * x1 + x1 * x1 * x1) / 12.0;
      const double x02 = x0 * x0, x12 = x1 * x1;
      m3 += dy * (x02 * x02 + x02 * x0 * x1 + x02 * x12 + x0 * x12 * x1 + x12 * x12) / 20.0;
    }
  }
  if (std::abs(m0) < 1e-12 || m2 / m0 <= 0) return 0.0;
  const double var = m2 / m0;
  return (m3 / m0) / (var * std::sqrt(var));
}

std::vector<ContourHit> lineContourIntersections(const ObjectDescription& obj, cv::Point2d a, cv::Point2d b) {
  std::vector<ContourHit> hits;
  const cv::Point2d d = b - a;
  const double dd = d.dot(d);
  if (std::sqrt(dd) < 1e-12) return hits;
  for (std::size_t ci = 0; ci < obj.contours.size(); ++ci) {
    const auto& pts = obj.contours[ci].points;
    const std::size_t n = pts.size();
    if (n < 2) continue;
    // Side of each vertex, computed once per vertex (a vertex exactly on the line counts as
    // the + side): every crossing of the line is found on exactly one segment, also where
    // the line runs through vertices or along a segment (pixel chains on an integer row).
    std::vector<double> side(n);
    for (std::size_t i = 0; i < n; ++i) side[i] = cross(d, pts[i] - a);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t j = i + 1 == n ? 0 : i + 1;
      const double f0 = side[i], f1 = side[j];
      if ((f0 >= 0) == (f1 >= 0)) continue;
      const double s = f0 / (f0 - f1);  // in [0, 1): the crossing on segment i -> j
      ContourHit h;
      h.point_px = pts[i] + s * (pts[j] - pts[i]);
      h.t = (h.point_px - a).dot(d) / dd;
      h.loc = {static_cast<int>(ci), static_cast<int>(s < 0.5 ? i : j)};
      hits.push_back(h);
    }
  }
  std::sort(hits.begin(), hits.end(), [](const ContourHit& x, const ContourHit& y) { return x.t < y.t; });
  std::vector<ContourHit> merged;
  for (const auto& h : hits) {
    if (!merged.empty() && cv::norm(merged.back().point_px - h.point_px) < 1e-7) continue;
    merged.push_back(h);
  }
  return merged;
}

std::optional<std::pair<ContourHit, ContourHit>> nearestHitPair(const ObjectDescription& obj, cv::Point2d a,
                                                                cv::Point2d b, double min_separation_px) {
  const auto hits = lineContourIntersections(obj, a, b);
  double best = std::numeric_limits<double>::infinity();
  std::optional<std::pair<ContourHit, ContourHit>> out;
  for (std::size_t i = 0; i < hits.size(); ++i) {
    const double di = cv::norm(hits[i].point_px - a);
    for (std::size_t j = 0; j < hits.size(); ++j) {
      if (i == j || cv::norm(hits[i].point_px - hits[j].point_px) < min_separation_px) continue;
      const double cost = di + cv::norm(hits[j].point_px - b);
      if (cost < best) {
        best = cost;
        out = std::make_pair(hits[i], hits[j]);
      }
    }
  }
  return out;
}

ResampledContour resampleByArcLength(const std::vector<cv::Point2d>& c, int n) {
  ResampledContour r;
  const std::size_t m = c.size();
  if (m < 2 || n < 1) return r;
  std::vector<double> cum(m + 1, 0.0);
  for (std::size_t i = 0; i < m; ++i) cum[i + 1] = cum[i] + cv::norm(c[(i + 1) % m] - c[i]);
  r.perimeter_px = cum[m];
  if (r.perimeter_px <= 0) return r;
  r.points.reserve(static_cast<std::size_t>(n));
  r.source_index.reserve(static_cast<std::size_t>(n));
  std::size_t seg = 0;
  for (int k = 0; k < n; ++k) {
    const double s = r.perimeter_px * k / n;
    while (seg + 1 < m && cum[seg + 1] <= s) ++seg;
    const double len = cum[seg + 1] - cum[seg];
    const double f = len > 0 ? (s - cum[seg]) / len : 0.0;
    r.points.push_back(c[seg] + f * (c[(seg + 1) % m] - c[seg]));
    r.source_index.push_back(static_cast<double>(seg) + f);
  }
  return r;
}

cv::Point2d pointAtFractionalIndex(const std::vector<cv::Point2d>& c, double s) {
  const int m = static_cast<int>(c.size());
  if (m == 0) return {};
  double w = std::fmod(s, static_cast<double>(m));
  if (w < 0) w += m;
  const int i = static_cast<int>(std::floor(w)) % m;
  const double f = w - std::floor(w);
  return c[static_cast<std::size_t>(i)] +
         f * (c[static_cast<std::size_t>((i + 1) % m)] - c[static_cast<std::size_t>(i)]);
}

std::vector<double> turningAngles(const std::vector<cv::Point2d>& q, int w) {
  const int n = static_cast<int>(q.size());
  std::vector<double> k(static_cast<std::size_t>(n), 0.0);
  if (n < 3) return k;
  w = std::max(1, std::min(w, (n - 1) / 2));
  for (int i = 0; i < n; ++i) {
    const cv::Point2d v1 = q[static_cast<std::size_t>(i)] - q[static_cast<std::size_t>((i - w + n) % n)];
    const cv::Point2d v2 = q[static_cast<std::size_t>((i + w) % n)] - q[static_cast<std::size_t>(i)];
    k[static_cast<std::size_t>(i)] = std::atan2(cross(v1, v2), v1.dot(v2));
  }
  return k;
}

}  // namespace gw

#include "execution/resistance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/geometry.hpp"
#include "execution/polygon_material.hpp"

namespace gw {

namespace {
struct Vec3 {
  double x, y, z;
};
Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 cross3(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double dot3(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

/// Smallest distance from the origin to the facets of the convex hull of `w`,
/// 0 when the origin is not strictly inside. Brute force over point triples
/// (a facet's plane has every point on one side): O(n^4), n <= a few dozen.
double insideBallRadius(const std::vector<Vec3>& w) {
  const std::size_t n = w.size();
  double best = std::numeric_limits<double>::infinity();
  bool any = false;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k) {
        Vec3 nrm = cross3(sub(w[j], w[i]), sub(w[k], w[i]));
        const double len = std::sqrt(dot3(nrm, nrm));
        if (len < 1e-12) continue;
        nrm = {nrm.x / len, nrm.y / len, nrm.z / len};
        const double c = dot3(nrm, w[i]);
        double lo = 0, hi = 0;
        for (const auto& p : w) {
          const double s = dot3(nrm, p) - c;
          lo = std::min(lo, s);
          hi = std::max(hi, s);
        }
        constexpr double kTol = 1e-9;
        if (lo < -kTol && hi > kTol) continue;  // not a supporting plane
        any = true;
        // Orient the plane with the points on its negative side: origin distance = c'.
        const double dist = hi > kTol ? -c : c;
        if (lo >= -kTol && hi <= kTol) return 0.0;  // all coplanar: no volume
        best = std::min(best, dist);
      }
  if (!any || !std::isfinite(best)) return 0.0;
  return std::max(0.0, best);
}
}  // namespace

double resistanceEpsilon(const std::vector<ExecutionContact>& contacts, double mu, cv::Point2d centroid_px,
                         double characteristic_length_px) {
  if (contacts.size() < 2 || !(characteristic_length_px > 0) || !std::isfinite(mu) || mu < 0) return 0.0;
  std::vector<Vec3> w;
  w.reserve(contacts.size() * 2);
  for (const auto& c : contacts) {
    const cv::Point2d n = unit(c.normal);
    if (!std::isfinite(c.point_px.x) || !std::isfinite(c.point_px.y) || n == cv::Point2d(0, 0)) return 0.0;
    const cv::Point2d t(-n.y, n.x), r = c.point_px - centroid_px;
    for (const double s : {1.0, -1.0}) {
      const cv::Point2d f = -n + s * mu * t;
      w.push_back({f.x, f.y, cross(r, f) / characteristic_length_px});
      if (mu == 0) break;
    }
  }
  return insideBallRadius(w);
}

double characteristicLength(const ExecutionObject& obj, cv::Point2d centroid_px) {
  double l2 = 0;
  for (const auto& c : obj.contours)
    for (const auto& p : c) {
      const cv::Point2d d = p - centroid_px;
      if (std::isfinite(d.x) && std::isfinite(d.y)) l2 = std::max(l2, d.dot(d));
    }
  return std::max(1e-9, std::sqrt(l2));
}

cv::Point2d materialCentroid(const ExecutionObject& obj) {
  // Even-odd material: |signed area| of the outer contour minus the holes' is
  // what the contours' own orientation gives when outer and holes run in
  // opposite senses; orient each by its nesting depth instead (contour k is a
  // hole when it lies inside an odd number of the others).
  double a = 0, cx = 0, cy = 0, sx = 0, sy = 0;
  std::size_t count = 0;
  for (std::size_t k = 0; k < obj.contours.size(); ++k) {
    const auto& c = obj.contours[k];
    if (c.empty()) continue;
    int depth = 0;
    for (std::size_t m = 0; m < obj.contours.size(); ++m)
      if (m != k && insidePolygon(obj.contours[m], c.front())) ++depth;
    double ak = 0, xk = 0, yk = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      const cv::Point2d p = c[i], q = c[(i + 1) % c.size()];
      const double cr = cross(p, q);
      ak += cr;
      xk += (p.x + q.x) * cr;
      yk += (p.y + q.y) * cr;
      sx += p.x;
      sy += p.y;
      ++count;
    }
    const double sign = ((ak >= 0) == (depth % 2 == 0)) ? 1.0 : -1.0;
    a += sign * ak;
    cx += sign * xk;
    cy += sign * yk;
  }
  if (std::abs(a) > 1e-9 && std::isfinite(cx) && std::isfinite(cy)) return {cx / (3 * a), cy / (3 * a)};
  if (count == 0) return {0, 0};
  return {sx / static_cast<double>(count), sy / static_cast<double>(count)};
}

}  // namespace gw

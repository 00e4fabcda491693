#include "execution/jaw_strip.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/geometry.hpp"
#include "execution/polygon_material.hpp"

namespace gw {

JawFrame jawFrame(cv::Point2d center_px, double angle_deg, double jaw_width_px) {
  JawFrame f;
  const double a = angle_deg * kDegToRad;
  f.center_px = center_px;
  f.d = {std::cos(a), std::sin(a)};
  f.e = {-f.d.y, f.d.x};
  f.half_width_px = std::max(0.0, jaw_width_px / 2);
  return f;
}

std::vector<double> outwardSigns(const std::vector<std::vector<cv::Point2d>>& contours) {
  std::vector<double> signs(contours.size(), 1.0);
  for (std::size_t k = 0; k < contours.size(); ++k) {
    const auto& c = contours[k];
    if (c.empty()) continue;
    double area2 = 0;
    for (std::size_t i = 0; i < c.size(); ++i) area2 += cross(c[i], c[(i + 1) % c.size()]);
    int depth = 0;
    for (std::size_t m = 0; m < contours.size(); ++m)
      if (m != k && insidePolygon(contours[m], c.front())) ++depth;
    // Material on the left of travel (area2 > 0 for an outer contour) has outward (t.y, -t.x).
    const bool material_left = (area2 >= 0) == (depth % 2 == 0);
    signs[k] = material_left ? 1.0 : -1.0;
  }
  return signs;
}

namespace {
enum class Cut { None, Lo, Hi, Side };

/// Liang-Barsky clip of a + u (b - a), u in [0, 1], to the box; which boundary cut each end.
bool clip(cv::Point2d a, cv::Point2d b, double hw, double t_lo, double t_hi, double& u0, double& u1, Cut& c0,
          Cut& c1) {
  u0 = 0;
  u1 = 1;
  c0 = c1 = Cut::None;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - t_lo, t_hi - a.x, a.y + hw, hw - a.y};
  const Cut kind[4] = {Cut::Lo, Cut::Hi, Cut::Side, Cut::Side};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0) {
      if (r > u1) return false;
      if (r > u0) u0 = r, c0 = kind[i];
    } else {
      if (r < u0) return false;
      if (r < u1) u1 = r, c1 = kind[i];
    }
  }
  return u0 <= u1;
}
}  // namespace

StripExtent stripExtentLocal(const std::vector<std::vector<cv::Point2d>>& local,
                             const std::vector<double>& signs, double half_width, double t_lo, double t_hi,
                             double tol, bool collect) {
  StripExtent x;
  x.t_min = std::numeric_limits<double>::infinity();
  x.t_max = -std::numeric_limits<double>::infinity();
  std::vector<StripPoint> pts;
  for (std::size_t k = 0; k < local.size(); ++k) {
    const auto& c = local[k];
    const std::size_t n = c.size();
    if (n < 2) continue;
    const double sign = k < signs.size() ? signs[k] : 1.0;
    for (std::size_t i = 0; i < n; ++i) {
      const cv::Point2d a = c[i], b = c[(i + 1) % n];
      double u0, u1;
      Cut c0, c1;
      if (!(std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(b.x) && std::isfinite(b.y))) continue;
      if (!clip(a, b, half_width, t_lo, t_hi, u0, u1, c0, c1)) continue;
      const cv::Point2d p0 = a + u0 * (b - a), p1 = a + u1 * (b - a);
      x.crosses_lo |= c0 == Cut::Lo || c1 == Cut::Lo;
      x.crosses_hi |= c0 == Cut::Hi || c1 == Cut::Hi;
      x.any = true;
      x.t_min = std::min({x.t_min, p0.x, p1.x});
      x.t_max = std::max({x.t_max, p0.x, p1.x});
      if (collect) {
        const cv::Point2d t = b - a, nrm = unit(cv::Point2d(t.y, -t.x) * sign);
        // A vertex on the strip's side meets a pad's end: a corner on a corner, no pad-face contact.
        const double side = half_width - 1e-9 * (1 + half_width);
        pts.push_back({p0, nrm, c0 == Cut::None && std::abs(p0.y) < side});
        pts.push_back({p1, nrm, c1 == Cut::None && std::abs(p1.y) < side});
      }
    }
  }
  if (!x.any) {
    x.t_min = x.t_max = 0;
    return x;
  }
  for (const auto& p : pts) {
    if (p.local.x <= x.t_min + tol) x.at_min.push_back(p);
    if (p.local.x >= x.t_max - tol) x.at_max.push_back(p);
  }
  return x;
}

StripExtent stripExtent(const std::vector<std::vector<cv::Point2d>>& contours, const JawFrame& frame,
                        double t_lo, double t_hi, double tol, bool collect) {
  std::vector<std::vector<cv::Point2d>> local(contours.size());
  for (std::size_t k = 0; k < contours.size(); ++k)
    for (const auto& p : contours[k]) local[k].push_back(frame.toLocal(p));
  return stripExtentLocal(local, outwardSigns(contours), frame.half_width_px, t_lo, t_hi, tol, collect);
}

bool jawOnMaterial(const std::vector<std::vector<cv::Point2d>>& local, double t0, double half_width) {
  for (const auto& c : local) {
    const std::size_t n = c.size();
    if (n < 2) continue;
    for (std::size_t i = 0; i < n; ++i) {
      const cv::Point2d a = c[i], b = c[(i + 1) % n];
      const double fa = a.x - t0, fb = b.x - t0;
      if (fa * fb > 0 || !std::isfinite(fa) || !std::isfinite(fb)) continue;
      if (fa == fb) {  // the edge lies on the jaw's line: overlap of [a.y, b.y] with the jaw
        if (std::max(a.y, b.y) >= -half_width && std::min(a.y, b.y) <= half_width) return true;
        continue;
      }
      const double s = a.y + (b.y - a.y) * (fa / (fa - fb));
      if (std::abs(s) <= half_width) return true;
    }
  }
  return insideMaterial(local, cv::Point2d(t0, 0));
}

}  // namespace gw

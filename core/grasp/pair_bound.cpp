#include "grasp/pair_bound.hpp"

#include <algorithm>
#include <cmath>

#include "common/geometry.hpp"

namespace gw::detail {
namespace {

constexpr double kSlack = 1e-9;  ///< bounds loosened by this against rounding

struct Box {
  double x_lo, x_hi, y_lo, y_hi;
  bool holdsOrigin() const { return x_lo <= 0 && x_hi >= 0 && y_lo <= 0 && y_hi >= 0; }
  cv::Point2d corner(int k) const { return {k & 1 ? x_hi : x_lo, k & 2 ? y_hi : y_lo}; }
  double minNorm() const {
    const double dx = std::max({0.0, x_lo, -x_hi}), dy = std::max({0.0, y_lo, -y_hi});
    return std::sqrt(dx * dx + dy * dy);
  }
  double maxNorm() const {
    const double dx = std::max(std::abs(x_lo), std::abs(x_hi)), dy = std::max(std::abs(y_lo), std::abs(y_hi));
    return std::sqrt(dx * dx + dy * dy);
  }
  Box shifted(cv::Point2d o) const { return {x_lo - o.x, x_hi - o.x, y_lo - o.y, y_hi - o.y}; }
};

Box boxOf(const RangeSummary& s) { return {s.x_lo, s.x_hi, s.y_lo, s.y_hi}; }

/// An arc of directions: centre angle and half width (rad); half >= pi: every direction.
struct Arc {
  double centre = 0, half = CV_PI;
};

double wrapPi(double a) { return std::remainder(a, 2.0 * CV_PI); }

/// Directions of the vectors of a box that does not hold the origin (its angular span is
/// that of its corners, < pi); every direction otherwise.
Arc directions(const Box& d) {
  if (d.holdsOrigin()) return {};
  const cv::Point2d c(0.5 * (d.x_lo + d.x_hi), 0.5 * (d.y_lo + d.y_hi));
  double lo = 0, hi = 0;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d q = d.corner(k);
    const double a = std::atan2(cross(c, q), c.dot(q));
    lo = std::min(lo, a), hi = std::max(hi, a);
  }
  return {std::atan2(c.y, c.x) + 0.5 * (lo + hi), 0.5 * (hi - lo)};
}

/// Smallest angle (deg) between a direction of arc x and one of arc y.
double arcGapDeg(const Arc& x, const Arc& y) {
  if (x.half >= CV_PI || y.half >= CV_PI) return 0.0;
  return std::max(0.0, std::abs(wrapPi(x.centre - y.centre)) - x.half - y.half) * kRadToDeg;
}

/// Lower bound of |u x (c - p)| over p in box b (centroid c) and u in the arc (u0, half).
double lineDistanceBound(const Box& b, cv::Point2d c, cv::Point2d u0, double half) {
  double mn = 1e300, mx = -1e300, rmax = 0;
  for (int k = 0; k < 4; ++k) {
    const cv::Point2d v = c - b.corner(k);
    const double x = cross(u0, v);
    mn = std::min(mn, x), mx = std::max(mx, x);
    rmax = std::max(rmax, std::sqrt(v.dot(v)));
  }
  const double near = mn <= 0 && mx >= 0 ? 0.0 : std::min(std::abs(mn), std::abs(mx));
  return near - rmax * 2.0 * std::sin(0.5 * std::min(half, CV_PI));
}

/// Q_ends (grasp_quality.hpp) at major-axis coordinate s.
double endsAt(double s, const QualityFrame& f) {
  const double half = 0.5 * (f.major_hi_px - f.major_lo_px);
  return std::clamp(1.0 - std::min(s - f.major_lo_px, f.major_hi_px - s) / std::max(1e-9, half), 0.0, 1.0);
}

}  // namespace

void RangeSummary::add(cv::Point2d p, cv::Point2d n, double alpha_deg, double fit_px) {
  x_lo = std::min(x_lo, p.x), x_hi = std::max(x_hi, p.x);
  y_lo = std::min(y_lo, p.y), y_hi = std::max(y_hi, p.y);
  alpha_max_deg = std::max(alpha_max_deg, alpha_deg);
  fit_max_px = std::max(fit_max_px, fit_px);
  const double a = wrapPi(std::atan2(n.y, n.x) - ref_rad);
  normal_lo_rad = std::min(normal_lo_rad, a), normal_hi_rad = std::max(normal_hi_rad, a);
}

void RangeSummary::merge(const RangeSummary& o) {
  x_lo = std::min(x_lo, o.x_lo), x_hi = std::max(x_hi, o.x_hi);
  y_lo = std::min(y_lo, o.y_lo), y_hi = std::max(y_hi, o.y_hi);
  alpha_max_deg = std::max(alpha_max_deg, o.alpha_max_deg);
  fit_max_px = std::max(fit_max_px, o.fit_max_px);
  normal_lo_rad = std::min(normal_lo_rad, o.normal_lo_rad);
  normal_hi_rad = std::max(normal_hi_rad, o.normal_hi_rad);
}

Score lowerBound(const RangeSummary& a, const RangeSummary& b, bool squeezing, const BoundContext& ctx) {
  const GraspParams& prm = ctx.prm;
  const QualityWeights& w = ctx.w;
  const QualityFrame& f = *ctx.frame;
  const Box ba = boxOf(a), bb = boxOf(b);
  const Box d{a.x_lo - b.x_hi, a.x_hi - b.x_lo, a.y_lo - b.y_hi, a.y_hi - b.y_lo};  // p1 - p2
  const Arc dir = directions(d);
  // Ideal outward normals: at p1 along p1 - p2 (squeezing) or p2 - p1 (expansion), at p2 opposite.
  const Arc ideal1{dir.centre + (squeezing ? 0.0 : CV_PI), dir.half}, ideal2{ideal1.centre + CV_PI, dir.half};
  const Arc na{a.ref_rad + 0.5 * (a.normal_lo_rad + a.normal_hi_rad),
               0.5 * (a.normal_hi_rad - a.normal_lo_rad)};
  const Arc nb{b.ref_rad + 0.5 * (b.normal_lo_rad + b.normal_hi_rad),
               0.5 * (b.normal_hi_rad - b.normal_lo_rad)};
  const double b1 = arcGapDeg(na, ideal1) - kSlack, b2 = arcGapDeg(nb, ideal2) - kSlack;
  double gamma = 0;
  if (dir.half < CV_PI) {
    const cv::Point2d u0(std::cos(dir.centre), std::sin(dir.centre));
    gamma = std::max({0.0, lineDistanceBound(ba, f.centroid_px, u0, dir.half),
                      lineDistanceBound(bb, f.centroid_px, u0, dir.half)}) -
            kSlack;
  }
  const double len_lo = d.minNorm() - kSlack, len_hi = d.maxNorm() + kSlack;
  const double min_open = squeezing ? prm.min_opening_px : std::max(prm.min_opening_px, prm.finger_width_px);
  Score s;
  s.failed = (a.alpha_max_deg < prm.alpha_deg) + (b.alpha_max_deg < prm.alpha_deg) + (b1 > prm.beta_deg) +
             (b2 > prm.beta_deg) + (gamma > prm.gamma_px) + (len_hi < min_open) +
             (len_lo > prm.max_opening_px);
  QualityTerms t;
  t.alpha =
      ((180.0 - a.alpha_max_deg) + (180.0 - b.alpha_max_deg)) / (2.0 * std::max(1e-9, 180.0 - prm.alpha_deg));
  t.beta = (std::max(0.0, b1) + std::max(0.0, b2)) / (2.0 * std::max(1e-9, prm.beta_deg));
  t.gamma = std::max(0.0, gamma) / std::max(1e-9, prm.gamma_px);
  t.opening = std::max(0.0, len_lo) * f.inv_sqrt_area;
  if (w.torque != 0 || w.jaw != 0 || w.range != 0 || w.ends != 0) {
    const Box m{0.5 * (a.x_lo + b.x_lo), 0.5 * (a.x_hi + b.x_hi), 0.5 * (a.y_lo + b.y_lo),
                0.5 * (a.y_hi + b.y_hi)};
    const Box arm = m.shifted(f.centroid_px);
    t.torque = arm.minNorm() / f.gyration_radius_px;
    const double fw = std::max(1e-9, prm.finger_width_px);
    t.jaw = 0.5 * (std::max(0.0, 1.0 - a.fit_max_px / fw) + std::max(0.0, 1.0 - b.fit_max_px / fw));
    const double usable = std::min(prm.max_opening_px, f.major_hi_px - f.major_lo_px);
    t.range = (std::max(0.0, len_lo) + 2.0 * prm.clearance_px) / std::max(1e-9, usable);
    double s_lo = 1e300, s_hi = -1e300;
    for (int k = 0; k < 4; ++k) {
      const double sk = arm.corner(k).dot(f.major_axis);
      s_lo = std::min(s_lo, sk), s_hi = std::max(s_hi, sk);
    }
    t.ends = endsAt(std::clamp(0.5 * (f.major_lo_px + f.major_hi_px), s_lo, s_hi), f);
  }
  s.quality = t.total(w) - kSlack;
  return s;
}

}  // namespace gw::detail

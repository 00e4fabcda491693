#include "grasp/pair_bound.hpp"

#include <algorithm>
#include <cmath>

#include "common/geometry.hpp"

namespace gw::detail {
namespace {

constexpr double kSlack = 1e-9;  ///< bounds loosened by this against rounding
/// Every arc's half width is widened by this (rad): the angles come from fastAngleDeg()
/// (error < 1e-3 deg = 1.7e-5 rad each, a few per arc), not atan2.
constexpr double kAngleSlack = 1e-4;

/// Signed angle (rad) from a to b by fastAngleDeg (error < 1.7e-5 rad).
[[gnu::always_inline]] inline double fastSignedRad(cv::Point2d a, cv::Point2d b) {
  const double c = cross(a, b), t = fastAngleDeg(a.dot(b), c) * kDegToRad;
  return c < 0 ? -t : t;
}

struct Box {
  double x_lo, x_hi, y_lo, y_hi;
  bool holdsOrigin() const { return x_lo <= 0 && x_hi >= 0 && y_lo <= 0 && y_hi >= 0; }
  cv::Point2d corner(int k) const { return {k & 1 ? x_hi : x_lo, k & 2 ? y_hi : y_lo}; }
  double minNorm() const {
    const double dx = maxOf(0.0, maxOf(x_lo, -x_hi)), dy = maxOf(0.0, maxOf(y_lo, -y_hi));
    return std::sqrt(dx * dx + dy * dy);
  }
  double maxNorm() const {
    const double dx = maxOf(std::abs(x_lo), std::abs(x_hi)), dy = maxOf(std::abs(y_lo), std::abs(y_hi));
    return std::sqrt(dx * dx + dy * dy);
  }
  Box shifted(cv::Point2d o) const { return {x_lo - o.x, x_hi - o.x, y_lo - o.y, y_hi - o.y}; }
};

Box boxOf(const RangeSummary& s) { return {s.x_lo, s.x_hi, s.y_lo, s.y_hi}; }

/// An arc of directions: centre angle and half width (rad); half >= pi: every direction.
struct Arc {
  double centre = 0, half = CV_PI;
};

/// a wrapped to [-pi, pi] (|a| < 9 pi here).
double wrapPi(double a) {
  while (a > CV_PI) a -= 2.0 * CV_PI;
  while (a < -CV_PI) a += 2.0 * CV_PI;
  return a;
}

/// The directions of the vectors of a box that does not hold the origin (their span is
/// that of the box's corners, < pi): the arc between its extreme corners lo and hi (the
/// corners most clockwise and most counter-clockwise of the others, by cross products),
/// as absolute angles by fastAngleDeg (error < 1.7e-5 rad each: the half width widened
/// by 2 kAngleSlack); u0, the unit direction of the box centre (inside the arc), and a
/// bound of |u - u0| over the arc: 2 sin(h / 2) <= min(h, 2), h the largest angle from
/// u0 to an end of the arc (widened by kAngleSlack: two angles' errors).
struct BoxDirections {
  Arc arc;               ///< every direction (half pi) when the box holds the origin
  cv::Point2d u0{1, 0};  ///< unit direction of the box centre
  double chord = 2;      ///< >= max |u - u0| over the arc
  bool all = true;
};
BoxDirections directions(const Box& d) {
  BoxDirections r;
  if (d.holdsOrigin()) return r;
  const cv::Point2d c{0.5 * (d.x_lo + d.x_hi), 0.5 * (d.y_lo + d.y_hi)};
  cv::Point2d lo = d.corner(0), hi = lo;
  for (int k = 1; k < 4; ++k) {
    const cv::Point2d q = d.corner(k);
    if (cross(lo, q) < 0) lo = q;
    if (cross(hi, q) > 0) hi = q;
  }
  const cv::Point2d x_axis{1, 0};
  const double t_lo = fastSignedRad(x_axis, lo), t_hi = fastSignedRad(x_axis, hi),
               t_c = fastSignedRad(x_axis, c);
  double width = t_hi - t_lo;
  if (width < 0) width += 2.0 * CV_PI;
  r.arc = {t_lo + 0.5 * width, 0.5 * width + 2.0 * kAngleSlack};
  r.u0 = c * (1.0 / std::sqrt(c.dot(c)));
  const double h = maxOf(wrapPi(t_c - t_lo), wrapPi(t_hi - t_c)) + kAngleSlack;
  r.chord = minOf(maxOf(0.0, h), 2.0);
  r.all = false;
  return r;
}

/// Smallest angle (deg) between a direction of arc x and one of arc y.
double arcGapDeg(const Arc& x, const Arc& y) {
  if (x.half >= CV_PI || y.half >= CV_PI) return 0.0;
  return maxOf(0.0, std::abs(wrapPi(x.centre - y.centre)) - x.half - y.half) * kRadToDeg;
}

/// Lower bound of |u x (c - p)| over p in box b (centroid c) and unit u within `chord` of
/// the unit u0: |u x v| >= |u0 x v| - |v| |u - u0|. Over the box, u0 x (c - p) is linear in
/// p: its extremes are its value at the box centre -+ |u0.x| h_y + |u0.y| h_x (h: the
/// half widths), and |c - p| is largest at the farthest corner.
double lineDistanceBound(const Box& b, cv::Point2d c, cv::Point2d u0, double chord) {
  const double hx = 0.5 * (b.x_hi - b.x_lo), hy = 0.5 * (b.y_hi - b.y_lo);
  const double vx = c.x - 0.5 * (b.x_lo + b.x_hi), vy = c.y - 0.5 * (b.y_lo + b.y_hi);
  const double x0 = u0.x * vy - u0.y * vx, spread = std::abs(u0.x) * hy + std::abs(u0.y) * hx;
  const double near = maxOf(0.0, std::abs(x0) - spread);
  const double fx = std::abs(vx) + hx, fy = std::abs(vy) + hy;
  return near - std::sqrt(fx * fx + fy * fy) * chord;
}

/// Q_ends (grasp_quality.hpp) at major-axis coordinate s.
double endsAt(double s, const QualityFrame& f) {
  const double half = 0.5 * (f.major_hi_px - f.major_lo_px);
  return std::clamp(1.0 - std::min(s - f.major_lo_px, f.major_hi_px - s) / std::max(1e-9, half), 0.0, 1.0);
}

}  // namespace

void RangeSummary::setReference(cv::Point2d unit_ref) {
  ref = unit_ref;
  ref_rad = std::atan2(unit_ref.y, unit_ref.x);
}

void RangeSummary::add(cv::Point2d p, cv::Point2d n, double alpha_deg, double fit_px) {
  addWithAngle(p.x, p.y, fastSignedRad(ref, n), alpha_deg, fit_px);
}

void RangeSummary::addWithAngle(double x, double y, double normal_rad, double alpha_deg, double fit_px) {
  x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
  y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
  alpha_max_deg = std::max(alpha_max_deg, alpha_deg);
  fit_max_px = std::max(fit_max_px, fit_px);
  normal_lo_rad = std::min(normal_lo_rad, normal_rad), normal_hi_rad = std::max(normal_hi_rad, normal_rad);
}

void RangeSummary::merge(const RangeSummary& o) {
  x_lo = std::min(x_lo, o.x_lo), x_hi = std::max(x_hi, o.x_hi);
  y_lo = std::min(y_lo, o.y_lo), y_hi = std::max(y_hi, o.y_hi);
  alpha_max_deg = std::max(alpha_max_deg, o.alpha_max_deg);
  fit_max_px = std::max(fit_max_px, o.fit_max_px);
  normal_lo_rad = std::min(normal_lo_rad, o.normal_lo_rad);
  normal_hi_rad = std::max(normal_hi_rad, o.normal_hi_rad);
}

void BoundContext::prepare() {
  const GraspParams& p = prm;
  const QualityFrame& f = *frame;
  inv_alpha = 1.0 / (2.0 * std::max(1e-9, 180.0 - p.alpha_deg));
  inv_beta = 1.0 / (2.0 * std::max(1e-9, p.beta_deg));
  inv_gamma = 1.0 / std::max(1e-9, p.gamma_px);
  inv_gyration = 1.0 / f.gyration_radius_px;
  inv_fw = 1.0 / std::max(1e-9, p.finger_width_px);
  inv_usable = 1.0 / std::max(1e-9, std::min(p.max_opening_px, f.major_hi_px - f.major_lo_px));
  gripper = w.torque != 0 || w.jaw != 0 || w.range != 0 || w.ends != 0;
  prepared = true;
}

Score lowerBound(const RangeSummary& a, const RangeSummary& b, bool squeezing, const BoundContext& ctx,
                 const Score* cutoff) {
  if (!ctx.prepared) {
    BoundContext c = ctx;
    c.prepare();
    return lowerBound(a, b, squeezing, c, cutoff);
  }
  const GraspParams& prm = ctx.prm;
  const QualityWeights& w = ctx.w;
  const QualityFrame& f = *ctx.frame;
  // The terms of the range boxes first (cheap), the angles (dear) only when these do not
  // rule the ranges out already: a partial sum is a lower bound too (every term >= 0).
  const Box d{a.x_lo - b.x_hi, a.x_hi - b.x_lo, a.y_lo - b.y_hi, a.y_hi - b.y_lo};  // p1 - p2
  const double len_lo = d.minNorm() - kSlack, len_hi = d.maxNorm() + kSlack;
  const double min_open = squeezing ? prm.min_opening_px : std::max(prm.min_opening_px, prm.finger_width_px);
  Score s;
  s.failed = (a.alpha_max_deg < prm.alpha_deg) + (b.alpha_max_deg < prm.alpha_deg) + (len_hi < min_open) +
             (len_lo > prm.max_opening_px);
  QualityTerms t;
  t.alpha = ((180.0 - a.alpha_max_deg) + (180.0 - b.alpha_max_deg)) * ctx.inv_alpha;
  t.opening = std::max(0.0, len_lo) * f.inv_sqrt_area;
  if (ctx.gripper) {
    const Box m{0.5 * (a.x_lo + b.x_lo), 0.5 * (a.x_hi + b.x_hi), 0.5 * (a.y_lo + b.y_lo),
                0.5 * (a.y_hi + b.y_hi)};
    const Box arm = m.shifted(f.centroid_px);
    t.torque = arm.minNorm() * ctx.inv_gyration;
    t.jaw = 0.5 *
            (std::max(0.0, 1.0 - a.fit_max_px * ctx.inv_fw) + std::max(0.0, 1.0 - b.fit_max_px * ctx.inv_fw));
    t.range = (std::max(0.0, len_lo) + 2.0 * prm.clearance_px) * ctx.inv_usable;
    // arm . major over the box: its centre's value -+ |major.x| h_x + |major.y| h_y.
    const double s_mid =
        0.5 * ((arm.x_lo + arm.x_hi) * f.major_axis.x + (arm.y_lo + arm.y_hi) * f.major_axis.y);
    const double s_half = 0.5 * (std::abs(f.major_axis.x) * (arm.x_hi - arm.x_lo) +
                                 std::abs(f.major_axis.y) * (arm.y_hi - arm.y_lo)) +
                          kSlack;
    const double s_lo = s_mid - s_half, s_hi = s_mid + s_half;
    t.ends = endsAt(std::clamp(0.5 * (f.major_lo_px + f.major_hi_px), s_lo, s_hi), f);
  }
  s.quality = t.total(w) - kSlack;
  if (cutoff && !s.better(*cutoff)) return s;
  const BoxDirections dir = directions(d);
  // Ideal outward normals: at p1 along p1 - p2 (squeezing) or p2 - p1 (expansion), at p2
  // opposite; each compared with the range's normals (angles relative to its reference
  // direction, whose own angle is ref_rad).
  const Arc ideal1{dir.arc.centre + (squeezing ? 0.0 : CV_PI), dir.arc.half};
  const Arc ideal2{dir.arc.centre + (squeezing ? CV_PI : 0.0), dir.arc.half};
  const Arc na{a.ref_rad + 0.5 * (a.normal_lo_rad + a.normal_hi_rad),
               0.5 * (a.normal_hi_rad - a.normal_lo_rad) + kAngleSlack};
  const Arc nb{b.ref_rad + 0.5 * (b.normal_lo_rad + b.normal_hi_rad),
               0.5 * (b.normal_hi_rad - b.normal_lo_rad) + kAngleSlack};
  const double b1 = arcGapDeg(na, ideal1) - kSlack, b2 = arcGapDeg(nb, ideal2) - kSlack;
  double gamma = 0;
  if (!dir.all)
    gamma = maxOf(0.0, maxOf(lineDistanceBound(boxOf(a), f.centroid_px, dir.u0, dir.chord),
                             lineDistanceBound(boxOf(b), f.centroid_px, dir.u0, dir.chord))) -
            kSlack;
  s.failed += (b1 > prm.beta_deg) + (b2 > prm.beta_deg) + (gamma > prm.gamma_px);
  t.beta = (std::max(0.0, b1) + std::max(0.0, b2)) * ctx.inv_beta;
  t.gamma = std::max(0.0, gamma) * ctx.inv_gamma;
  s.quality = t.total(w) - kSlack;
  return s;
}

}  // namespace gw::detail

#include "grasp/grasp.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/cyclic_index.hpp"
#include "common/error.hpp"
#include "common/geometry.hpp"

namespace gw {
namespace {

CriterionCheck check(Criterion c, double value, double threshold, bool upper) {
  CriterionCheck k;
  k.criterion = c;
  k.value = value;
  k.threshold = threshold;
  const double e = upper ? value - threshold : threshold - value;
  k.failed = e > 0;
  k.excess = k.failed ? e : 0.0;
  return k;
}

/// Jaw fit of one contact: measured only with a quality frame, failed only with jaw_fit_check.
CriterionCheck jawFit(Criterion c, double fit_px, const GraspParams& prm, bool measured) {
  CriterionCheck k = check(c, fit_px, prm.finger_width_px, false);
  if (!measured || !prm.jaw_fit_check) k.failed = false, k.excess = 0;
  return k;
}

}  // namespace

std::string GraspEvaluation::reasons() const {
  std::string out;
  for (const auto& c : checks) {
    if (!c.failed) continue;
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s%s (%s%.1f %s)", out.empty() ? "" : ", ", name(c.criterion),
                  criterionIsLowerBound(c.criterion) ? "-" : "+", c.excess,
                  criterionInPx(c.criterion) ? "px" : "deg");
    out += buf;
  }
  return out;
}

std::string PairRefinement::reason() const {
  if (!pruned) return {};
  char buf[96];
  if (bound_failed != best_failed)
    std::snprintf(buf, sizeof buf, "pruned: bound fails %d >= best fails %d", bound_failed, best_failed);
  else
    std::snprintf(buf, sizeof buf, "pruned: bound %.4f >= best %.4f", bound_quality, best_quality);
  return buf;
}

GraspEvaluation evaluateMeasures(cv::Point2d p1, cv::Point2d p2, cv::Point2d n1, cv::Point2d n2,
                                 double alpha1_deg, double alpha2_deg, const ShapeMoments& moments,
                                 const GraspParams& prm, const QualityFrame* frame, double fit1_px,
                                 double fit2_px) {
  const cv::Point2d centroid = moments.centroid_px;
  GraspEvaluation e;
  e.alpha1_deg = alpha1_deg;
  e.alpha2_deg = alpha2_deg;
  const cv::Point2d d = p2 - p1;
  e.opening_px = std::hypot(d.x, d.y);
  const cv::Point2d u = unit(d);  // p1 -> p2
  // Squeezing: ideal outward normal at p1 is -u, at p2 is +u; expansion the opposite.
  const double bs1 = signedAngleDeg(-u, n1), bs2 = signedAngleDeg(u, n2);
  const double be1 = signedAngleDeg(u, n1), be2 = signedAngleDeg(-u, n2);
  if (std::abs(bs1) + std::abs(bs2) <= std::abs(be1) + std::abs(be2)) {
    e.type = GraspType::Squeezing;
    e.beta1_deg = bs1;
    e.beta2_deg = bs2;
  } else {
    e.type = GraspType::Expansion;
    e.beta1_deg = be1;
    e.beta2_deg = be2;
  }
  // gamma: distance from the centroid to the infinite line p1 p2.
  e.gamma_px =
      e.opening_px > 0 ? std::abs(cross(u, centroid - p1)) : std::hypot(centroid.x - p1.x, centroid.y - p1.y);

  e.checks = {check(Criterion::Alpha1, alpha1_deg, prm.alpha_deg, false),
              check(Criterion::Alpha2, alpha2_deg, prm.alpha_deg, false),
              check(Criterion::Beta1, std::abs(e.beta1_deg), prm.beta_deg, true),
              check(Criterion::Beta2, std::abs(e.beta2_deg), prm.beta_deg, true),
              check(Criterion::Gamma, e.gamma_px, prm.gamma_px, true),
              check(Criterion::OpeningMin, e.opening_px,
                    e.type == GraspType::Expansion ? std::max(prm.min_opening_px, prm.finger_width_px)
                                                   : prm.min_opening_px,
                    false),
              check(Criterion::OpeningMax, e.opening_px, prm.max_opening_px, true),
              jawFit(Criterion::JawFit1, fit1_px, prm, frame != nullptr),
              jawFit(Criterion::JawFit2, fit2_px, prm, frame != nullptr)};
  e.failed_count = static_cast<int>(
      std::count_if(e.checks.begin(), e.checks.end(), [](const auto& c) { return c.failed; }));
  e.feasible = !e.checks[5].failed && !e.checks[6].failed;

  QualityTerms& t = e.terms;
  t.alpha = ((180.0 - alpha1_deg) + (180.0 - alpha2_deg)) / (2.0 * std::max(1e-9, 180.0 - prm.alpha_deg));
  t.beta = (std::abs(e.beta1_deg) + std::abs(e.beta2_deg)) / (2.0 * std::max(1e-9, prm.beta_deg));
  t.gamma = e.gamma_px / std::max(1e-9, prm.gamma_px);
  t.opening = e.opening_px / (moments.area_px2 > 0 ? std::sqrt(moments.area_px2) : 1.0);
  if (frame)
    gripperTerms(p1, p2, fit1_px, fit2_px, *frame, prm.finger_width_px, prm.clearance_px, prm.max_opening_px,
                 t);
  if (frame && frame->gap_index && prm.quality_weight_gap != 0 && e.failed_count == 0)
    t.gap = gapFraction(p1, p2, *frame->gap_index, e.type == GraspType::Squeezing);
  e.quality = t.total(prm.weights());
  return e;
}

namespace {

/// Length (px) of the flat run (alpha >= alpha_deg) centred on point i, up to ~2 finger widths
/// (spacing_px: meanPointSpacing of pts).
double flatFitPx(const std::vector<cv::Point2d>& pts, int i, int k, double spacing_px,
                 const GraspParams& prm) {
  const double spacing = std::max(1e-9, spacing_px);
  const int n = static_cast<int>(pts.size());
  const int reach = std::min(n / 2, static_cast<int>(std::ceil(prm.finger_width_px / spacing)));
  auto run = [&](int dir) {
    int s = 0;
    while (s < reach &&
           curvatureAt(pts, wrapIndex(i + dir * (s + 1), n), k, prm.curvature_function) >= prm.alpha_deg)
      ++s;
    return s;
  };
  return (2.0 * std::min(run(1), run(-1)) + 1.0) * spacing;
}

/// What evaluateGrasp measures at one contour point: curvature angle, outward normal, flat fit.
struct PointMeasures {
  double alpha_deg = 180, fit_px = 0;
  cv::Point2d normal;
};

/// The measures at location l (the contour's mean spacing taken once for k and the fit).
PointMeasures measureAt(const ObjectDescription& obj, const LocationCoord& l, const GraspParams& prm) {
  const Contour& c = obj.contours.at(static_cast<std::size_t>(l.contour));
  if (l.point < 0 || static_cast<std::size_t>(l.point) >= c.points.size())
    throw std::out_of_range("grasp point index out of range");
  const double spacing = meanPointSpacing(c.points);
  const int k = kFromFingerWidth(prm.finger_width_px, spacing, c.points.size());
  PointMeasures m;
  m.alpha_deg = curvatureAt(c.points, l.point, k, prm.curvature_function);
  m.normal = normalAt(c.points, l.point, k);
  m.fit_px = flatFitPx(c.points, l.point, k, spacing, prm);
  return m;
}

GraspEvaluation evaluateMeasured(const ObjectDescription& obj, LocationCoord p1, LocationCoord p2,
                                 const PointMeasures& m1, const PointMeasures& m2, const GraspParams& prm,
                                 const QualityFrame& frame) {
  return evaluateMeasures(obj.point(p1), obj.point(p2), m1.normal, m2.normal, m1.alpha_deg, m2.alpha_deg,
                          obj.moments, prm, &frame, m1.fit_px, m2.fit_px);
}

}  // namespace

GraspEvaluation evaluateGrasp(const ObjectDescription& obj, LocationCoord p1, LocationCoord p2,
                              const GraspParams& prm) {
  const PointMeasures m1 = measureAt(obj, p1, prm), m2 = measureAt(obj, p2, prm);
  return evaluateMeasured(obj, p1, p2, m1, m2, prm, qualityFrame(obj));
}

Grasp makeGrasp(const ObjectDescription& obj, LocationCoord p1, LocationCoord p2, const GraspParams& prm) {
  return makeGrasp(obj, p1, p2, prm, qualityFrame(obj));
}

Grasp makeGrasp(const ObjectDescription& obj, LocationCoord p1, LocationCoord p2, const GraspParams& prm,
                const QualityFrame& frame) {
  const PointMeasures m1 = measureAt(obj, p1, prm), m2 = measureAt(obj, p2, prm);
  Grasp g;
  g.p1_loc = p1;
  g.p2_loc = p2;
  g.p1_rrp = obj.toRrp(p1);
  g.p2_rrp = obj.toRrp(p2);
  g.p1_px = obj.point(p1);
  g.p2_px = obj.point(p2);
  g.n1 = m1.normal;  // normalAt with the contour's k, as evaluateGrasp's
  g.n2 = m2.normal;
  g.eval = evaluateMeasured(obj, p1, p2, m1, m2, prm, frame);
  g.type = g.eval.type;
  g.relative = relativeCoords(obj.moments, g.p1_px, g.p2_px);
  return g;
}

RelativeGraspCoords relativeCoords(const ShapeMoments& m, cv::Point2d p1, cv::Point2d p2) {
  const double s = m.area_px2 > 0 ? std::sqrt(m.area_px2) : 1.0;
  const cv::Point2d c = m.centroid_px, e(std::cos(m.theta_min_rad), std::sin(m.theta_min_rad));
  cv::Point2d d = unit(p2 - p1);
  if (d.x == 0 && d.y == 0) d = cv::Point2d(-e.y, e.x);  // coincident points: any direction, take I_max
  const double den = cross(e, d);
  double along;  // signed position of X on the I_min axis, px
  if (std::abs(den) < 1e-12) {
    const cv::Point2d foot = p1 + d * (c - p1).dot(d);
    along = (foot - c).dot(e);
  } else {
    along = cross(p1 - c, d) / den;
  }
  const cv::Point2d x = c + e * along;
  RelativeGraspCoords r;
  r.dist_c = along / s;
  r.angle_w_imin_deg = signedAngleDeg(e, d);
  r.dist_gp1 = (p1 - x).dot(d) / s;
  r.dist_gp2 = (p2 - x).dot(d) / s;
  return r;
}

std::pair<cv::Point2d, cv::Point2d> graspLineFromRelative(const ShapeMoments& m,
                                                          const RelativeGraspCoords& r) {
  const double s = m.area_px2 > 0 ? std::sqrt(m.area_px2) : 1.0;
  const cv::Point2d e(std::cos(m.theta_min_rad), std::sin(m.theta_min_rad));
  const double a = r.angle_w_imin_deg / kRadToDeg;
  const cv::Point2d d(e.x * std::cos(a) - e.y * std::sin(a), e.x * std::sin(a) + e.y * std::cos(a));
  const cv::Point2d x = m.centroid_px + e * (r.dist_c * s);
  return {x + d * (r.dist_gp1 * s), x + d * (r.dist_gp2 * s)};
}

}  // namespace gw

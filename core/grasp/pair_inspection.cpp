#include "grasp/pair_inspection.hpp"

#include <cmath>
#include <stdexcept>

#include "common/cyclic_index.hpp"
#include "common/geometry.hpp"

namespace gw {
namespace {

PointInspection inspectPoint(const ObjectDescription& obj, LocationCoord l, const GraspParams& prm) {
  const Contour& c = obj.contours.at(static_cast<std::size_t>(l.contour));
  if (l.point < 0 || static_cast<std::size_t>(l.point) >= c.points.size())
    throw std::out_of_range("grasp point index out of range");
  PointInspection p;
  p.loc = l;
  const int n = static_cast<int>(c.points.size());
  p.k = kFromFingerWidth(prm.finger_width_px, meanPointSpacing(c.points), c.points.size());
  p.p_px = c.points[static_cast<std::size_t>(l.point)];
  p.before_px = c.points[static_cast<std::size_t>(wrapIndex(l.point - p.k, n))];
  p.after_px = c.points[static_cast<std::size_t>(wrapIndex(l.point + p.k, n))];
  p.normal = normalAt(c.points, l.point, p.k);
  p.alpha_deg = curvatureAt(c.points, l.point, p.k, prm.curvature_function);
  p.on_image_border =
      c.on_image_border.size() == c.points.size() && c.on_image_border[static_cast<std::size_t>(l.point)];
  return p;
}

}  // namespace

const CriterionCheck* PairInspection::firstFailed() const {
  for (const CriterionCheck& c : eval.checks)
    if (c.failed) return &c;
  return nullptr;
}

PairInspection inspectPair(const ObjectDescription& obj, LocationCoord p1, LocationCoord p2,
                           const GraspParams& prm) {
  PairInspection r;
  r.p1 = inspectPoint(obj, p1, prm);
  r.p2 = inspectPoint(obj, p2, prm);
  r.eval = evaluateGrasp(obj, p1, p2, prm);
  r.centroid_px = obj.moments.centroid_px;
  r.friction_half_angle_deg = prm.beta_deg;
  const cv::Point2d d = r.p2.p_px - r.p1.p_px;
  const double len2 = d.dot(d);
  r.gamma_foot_px = len2 > 0 ? r.p1.p_px + d * ((r.centroid_px - r.p1.p_px).dot(d) / len2) : r.p1.p_px;

  // Each term of the global quality (grasp_quality.hpp) with its weight: they sum to eval.quality.
  struct Term {
    const char* name;
    double GraspParams::*weight;
    double QualityTerms::*value;
  };
  static constexpr Term kTerms[] = {{"alpha", &GraspParams::quality_weight_alpha, &QualityTerms::alpha},
                                    {"beta", &GraspParams::quality_weight_beta, &QualityTerms::beta},
                                    {"gamma", &GraspParams::quality_weight_gamma, &QualityTerms::gamma},
                                    {"opening", &GraspParams::quality_weight_opening, &QualityTerms::opening},
                                    {"torque", &GraspParams::quality_weight_torque, &QualityTerms::torque},
                                    {"jaw", &GraspParams::quality_weight_jaw, &QualityTerms::jaw},
                                    {"range", &GraspParams::quality_weight_range, &QualityTerms::range},
                                    {"ends", &GraspParams::quality_weight_ends, &QualityTerms::ends},
                                    {"gap", &GraspParams::quality_weight_gap, &QualityTerms::gap}};
  for (const Term& t : kTerms) {
    QualityTermValue v;
    v.name = t.name;
    v.weight = prm.*(t.weight);
    v.term = r.eval.terms.*(t.value);
    v.contribution = v.weight * v.term;
    r.terms.push_back(v);
  }
  return r;
}

LocationCoord nearestContourPoint(const ObjectDescription& obj, cv::Point2d p_px) {
  LocationCoord best{-1, -1};
  double bd = 1e300;
  for (std::size_t c = 0; c < obj.contours.size(); ++c) {
    const auto& pts = obj.contours[c].points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const cv::Point2d v = pts[i] - p_px;
      const double d2 = v.dot(v);
      if (d2 < bd) bd = d2, best = {static_cast<int>(c), static_cast<int>(i)};
    }
  }
  return best;
}

}  // namespace gw

#pragma once
// The grasp search's score of a point pair (used by the refinement, pair_refinement.cpp):
// (failed criteria, quality) with the formulas of evaluateMeasures() (grasp.hpp), which
// gives the candidate's figures afterwards; the angles exact (atan2), so that the
// refinement ranks pairs as the exhaustive optimum (quality_map.hpp) does.
#include <algorithm>
#include <cmath>

#include "common/geometry.hpp"
#include "grasp/grasp.hpp"

namespace gw::detail {

/// Score of a point pair: (failed criteria, quality), lexicographic (fewer failures first).
struct Score {
  int failed = 1000;
  double quality = 1e300;
  bool better(const Score& o) const { return failed != o.failed ? failed < o.failed : quality < o.quality; }
};

/// Score of a point pair of known type: (failed criteria, quality),
/// same formulas as evaluateMeasures (which gives the candidate's figures afterwards).
/// kLowerBound: the beta angles by fastAngleDeg() less twice its error (1e-3 deg), so the score is
/// a lower bound of the exact one, at a fraction of atan2's cost (the refinement's first test).
/// Q_gap (>= 0, dear) is added only when the rest is better than `bound` (null:
/// always): a pair that loses without it loses with it.
template <bool kLowerBound = false>
inline Score scorePair(cv::Point2d p1, cv::Point2d p2, cv::Point2d n1, cv::Point2d n2, double a1, double a2,
                       double fit1, double fit2, const QualityFrame& f, bool squeezing,
                       const GraspParams& prm, const QualityWeights& w, const Score* bound) {
  const cv::Point2d d = p2 - p1;
  const double len = std::sqrt(d.x * d.x + d.y * d.y);
  Score s;
  if (!(len > 0)) return s;
  cv::Point2d u = d * (1.0 / len);  // ideal outward normal at p2 for squeezing, at p1 for expansion
  if (squeezing) u = -u;            // now: ideal outward normal at p1
  double b1, b2;
  if constexpr (kLowerBound) {
    b1 = std::max(0.0, fastAngleDeg(u.dot(n1), cross(u, n1)) - 2e-3);
    b2 = std::max(0.0, fastAngleDeg(-u.dot(n2), cross(u, n2)) - 2e-3);
  } else {
    b1 = std::atan2(std::abs(cross(u, n1)), u.dot(n1)) * kRadToDeg;
    b2 = std::atan2(std::abs(cross(u, n2)), -u.dot(n2)) * kRadToDeg;
  }
  const double gamma = std::abs(cross(u, f.centroid_px - p1));
  const double min_open = squeezing ? prm.min_opening_px : std::max(prm.min_opening_px, prm.finger_width_px);
  s.failed = (a1 < prm.alpha_deg) + (a2 < prm.alpha_deg) + (b1 > prm.beta_deg) + (b2 > prm.beta_deg) +
             (gamma > prm.gamma_px) + (len < min_open) + (len > prm.max_opening_px);
  if (prm.jaw_fit_check) s.failed += (fit1 < prm.finger_width_px) + (fit2 < prm.finger_width_px);
  QualityTerms t;
  t.alpha = ((180.0 - a1) + (180.0 - a2)) / (2.0 * std::max(1e-9, 180.0 - prm.alpha_deg));
  t.beta = (b1 + b2) / (2.0 * std::max(1e-9, prm.beta_deg));
  t.gamma = gamma / std::max(1e-9, prm.gamma_px);
  t.opening = len * f.inv_sqrt_area;
  if (w.torque != 0 || w.jaw != 0 || w.range != 0 || w.ends != 0)
    gripperTerms(p1, p2, fit1, fit2, f, prm.finger_width_px, prm.clearance_px, prm.max_opening_px, t);
  s.quality = t.total(w);
  if (!kLowerBound && w.gap != 0 && s.failed == 0 && f.gap_index && (!bound || s.better(*bound)))
    s.quality += w.gap * gapFraction(p1, p2, *f.gap_index, squeezing);
  return s;
}

}  // namespace gw::detail

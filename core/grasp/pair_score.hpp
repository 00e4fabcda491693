#pragma once
// The grasp search's cheap score of a point pair (used by grasp_search.cpp's
// refinement): (failed criteria, quality) with the formulas of
// evaluateMeasures() (grasp.hpp), which gives the exact figures afterwards.
#include <algorithm>
#include <cmath>
#include <vector>

#include "common/geometry.hpp"
#include "grasp/grasp.hpp"

namespace gw::detail {

/// Cheap score of a point pair: (failed criteria, quality), same formulas as evaluateMeasures.
struct Score {
  int failed = 1000;
  double quality = 1e300;
  bool better(const Score& o) const { return failed != o.failed ? failed < o.failed : quality < o.quality; }
};

/// Cheap score of a point pair of known type: (failed criteria, quality),
/// same formulas as evaluateMeasures (which gives the exact figures afterwards).
/// Q_gap (>= 0, dear) is added only when the rest is better than `bound` (null:
/// always): a pair that loses without it loses with it.
inline Score scorePair(cv::Point2d p1, cv::Point2d p2, cv::Point2d n1, cv::Point2d n2, double a1, double a2,
                       double fit1, double fit2, const QualityFrame& f, bool squeezing,
                       const GraspParams& prm, const QualityWeights& w, const Score* bound) {
  const cv::Point2d d = p2 - p1;
  const double len = std::sqrt(d.x * d.x + d.y * d.y);
  Score s;
  if (!(len > 0)) return s;
  cv::Point2d u = d * (1.0 / len);  // ideal outward normal at p2 for squeezing, at p1 for expansion
  if (squeezing) u = -u;            // now: ideal outward normal at p1
  const double b1 = fastAngleDeg(u.dot(n1), cross(u, n1));
  const double b2 = fastAngleDeg(-u.dot(n2), -cross(u, n2));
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
  if (w.gap != 0 && s.failed == 0 && f.gap_index && (!bound || s.better(*bound)))
    s.quality += w.gap * gapFraction(p1, p2, *f.gap_index, squeezing);
  return s;
}

/// At most this many pairs of a grid get their Q_gap, best first (a noisy contour's
/// segments cross dozens of holes: every pair would have a different gap).
constexpr int kMaxGapPairs = 32;
/// A bound no score beats: scorePair() then leaves Q_gap out.
constexpr Score kWithoutGap{-1, -1e300};

struct GridCell {
  Score s;  ///< without Q_gap
  std::size_t x, y;
};

/// Best pair of an nx x ny grid scored by score(x, y, bound) (scorePair's bound): every cell
/// without Q_gap, then best first (scan order among equals) the exact score while a cell
/// beats the best without it (Q_gap >= 0: no later one can), at most kMaxGapPairs of them.
/// Returns whether `best` was improved; (x, y) is then its cell.
template <class ScoreXY>
bool bestInGrid(std::size_t nx, std::size_t ny, const ScoreXY& score, bool with_gap,
                std::vector<GridCell>& cells, Score& best, std::size_t& x, std::size_t& y) {
  cells.clear();
  for (std::size_t i = 0; i < nx; ++i)
    for (std::size_t j = 0; j < ny; ++j) cells.push_back({score(i, j, &kWithoutGap), i, j});
  if (cells.empty()) return false;
  // The best cell without Q_gap (the first among equals), then its exact score.
  const GridCell* first = &cells.front();
  for (const GridCell& c : cells)
    if (c.s.better(first->s)) first = &c;
  bool improved = false;
  auto consider = [&](const GridCell& c) {
    const Score s = with_gap ? score(c.x, c.y, &best) : c.s;
    if (s.better(best)) best = s, x = c.x, y = c.y, improved = true;
  };
  consider(*first);
  if (!with_gap) return improved;
  // The cells that still beat the best without Q_gap, best first (scan order among equals).
  const GridCell picked = *first;
  const auto end = std::stable_partition(cells.begin(), cells.end(), [&](const GridCell& c) {
    return c.s.better(best) && !(c.x == picked.x && c.y == picked.y);
  });
  std::stable_sort(cells.begin(), end, [](const GridCell& p, const GridCell& q) { return p.s.better(q.s); });
  int exact = 1;
  for (auto it = cells.begin(); it != end; ++it) {
    if (!it->s.better(best) || exact++ == kMaxGapPairs) break;
    consider(*it);
  }
  return improved;
}

}  // namespace gw::detail

#pragma once
// Step 3 of algorithm 5.1 (thesis 5.2.7), exact: the best point pair of
// every compatible region pair by branch and bound (used by grasp_search.cpp).
//  - Each region's points are split in halves recursively into a tree of ranges
//    (kLeafPoints points at most per leaf), each range with its RangeSummary
//    (pair_bound.hpp).
//  - Every compatible pair gets the lower bound of the score (failed criteria, quality)
//    over all its point pairs (its two whole regions); the range pairs of all compatible
//    pairs wait in one heap, best bound first (best-first branch and bound: only range
//    pairs whose bound beats the optimum are ever split).
//  - A range pair whose bound does not beat the best grasp found so far (over all pairs)
//    is pruned; otherwise the larger range is split and both children enter the heap; two
//    leaves are scored point pair by point pair (scorePair, Q_gap when the rest beats the
//    pair's best). The search ends when the heap's best bound does not beat the best grasp.
// So the selected grasp is the best point pair of all compatible pairs (the score's order:
// fewer failed criteria, then lower quality), equal to what exhaustive_refinement (every
// point pair of every compatible pair, no bound) selects. Each compatible pair keeps one
// candidate: its best point pair when no part of it was pruned below that (its own
// optimum), else the best point pair found before the prune, or the points at the two
// region centres when none was scored, with refinement.pruned, the bound and the best it
// lost to (PairRefinement, grasp.hpp).
#include <vector>

#include "grasp/grasp.hpp"

namespace gw::detail {

inline constexpr int kLeafPoints = 8;  ///< points of a range scored pair by pair

/// The measures of one contour the refinement reads (index-aligned with its points).
struct ContourMeasuresView {
  const std::vector<cv::Point2d>* points = nullptr;
  const std::vector<cv::Point2d>* normals = nullptr;
  const std::vector<double>* curvature_deg = nullptr;
  double spacing_px = 1;  ///< mean point spacing: the flat runs' lengths (Q_jaw)
  double alpha_deg = 0;   ///< curvature threshold of a flat point
  bool fits = false;      ///< Q_jaw's flat-run fits taken (flatRunFits), 0 when not
};

/// One candidate per compatible pair of res.pairs (same order), figures by evaluateMeasures.
std::vector<Grasp> refinePairs(const ObjectDescription& obj, const GraspSearchResult& res,
                               const std::vector<ContourMeasuresView>& contours, const GraspParams& prm);

}  // namespace gw::detail

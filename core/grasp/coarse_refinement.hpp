#pragma once
// Coarse-to-fine completion of grasp refinement (algorithm 5.1 step 3, thesis
// l. 1454-1460; used by grasp_search.cpp). The thesis checks only a neighbourhood
// of the region centres instead of every point pair of the two regions; on long
// or curved regions (arcs of a circle cut by the bending limit, a long flat side
// whose best contact is off-centre) that neighbourhood misses the best pair
// (issue 15 quality map: the selection was within 2 % of the exhaustive optimum
// on ~66 % of the MPEG-7 shapes). This adds, per region pair:
//  1. a grid of at most kCoarseSamples x kCoarseSamples offsets spread over both
//     whole regions;
//  2. the neighbourhood (+- radius points) of the best coarse pair;
//  3. a descent by +-1 point on either or both sides while the score improves.
// Cost O(kCoarseSamples^2 + radius^2 + steps) per pair instead of |A| |B| for the
// exhaustive refinement. Offsets are positions inside the regions (0 = first point).
#include <algorithm>

namespace gw::detail {

inline constexpr int kCoarseSamples = 16;

/// `score(oa, ob)` returns a Score (with better()); best / best_oa / best_ob are the
/// refinement's best so far (in) and the improved one (out).
template <class Score, class ScoreAt>
void coarseToFine(int count_a, int count_b, int radius, const ScoreAt& score, Score& best, int& best_oa,
                  int& best_ob) {
  Score cur = best;
  int ca = best_oa, cb = best_ob;
  auto consider = [&](int oa, int ob) {
    if (oa < 0 || ob < 0 || oa >= count_a || ob >= count_b) return false;
    const Score s = score(oa, ob);
    if (!s.better(cur)) return false;
    cur = s, ca = oa, cb = ob;
    return true;
  };
  const int sa = std::max(1, (count_a + kCoarseSamples - 1) / kCoarseSamples);
  const int sb = std::max(1, (count_b + kCoarseSamples - 1) / kCoarseSamples);
  int ga = ca, gb = cb;
  Score coarse;  // worst
  for (int oa = sa / 2; oa < count_a; oa += sa)
    for (int ob = sb / 2; ob < count_b; ob += sb) {
      const Score s = score(oa, ob);
      if (s.better(coarse)) coarse = s, ga = oa, gb = ob;
    }
  const int r = std::max(1, radius);
  for (int oa = ga - r; oa <= ga + r; ++oa)
    for (int ob = gb - r; ob <= gb + r; ++ob) consider(oa, ob);
  static constexpr int kMoves[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
  for (int step = 0; step < count_a + count_b; ++step) {
    bool moved = false;
    for (const auto& m : kMoves) moved = consider(ca + m[0], cb + m[1]) || moved;
    if (!moved) break;
  }
  if (cur.better(best)) best = cur, best_oa = ca, best_ob = cb;
}

}  // namespace gw::detail

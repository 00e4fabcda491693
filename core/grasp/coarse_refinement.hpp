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
//  2. the neighbourhood (+- radius points) of each of the kCoarseSeeds best coarse
//     pairs;
//  3. from each of those and from the caller's best pair, a descent by +-1 point on either or both sides
//  while the score improves.
// Cost O(kCoarseSamples^2 + kCoarseSeeds (radius^2 + steps)) per pair instead of |A| |B| for the
// exhaustive refinement. Offsets are positions inside the regions (0 = first point).
#include <algorithm>

namespace gw::detail {

inline constexpr int kCoarseSamples = 16;
inline constexpr int kCoarseSeeds = 4;  ///< best coarse cells refined (neighbourhood + descent)

/// Neighbourhood (+- r) of (oa, ob), then a descent by +-1 point while the score improves;
/// cur/ca/cb: the best so far (in) and the improved one (out).
template <class Score, class ScoreAt>
void refineAround(int count_a, int count_b, int r, int oa0, int ob0, const ScoreAt& score, Score& cur,
                  int& ca, int& cb) {
  auto consider = [&](int oa, int ob) {
    if (oa < 0 || ob < 0 || oa >= count_a || ob >= count_b) return false;
    const Score s = score(oa, ob);
    if (!s.better(cur)) return false;
    cur = s, ca = oa, cb = ob;
    return true;
  };
  for (int oa = oa0 - r; oa <= oa0 + r; ++oa)
    for (int ob = ob0 - r; ob <= ob0 + r; ++ob) consider(oa, ob);
  static constexpr int kMoves[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
  for (int step = 0; step < count_a + count_b; ++step) {
    bool moved = false;
    for (const auto& m : kMoves) moved = consider(ca + m[0], cb + m[1]) || moved;
    if (!moved) break;
  }
}

/// `score(oa, ob)` returns a Score (with better()); best / best_oa / best_ob are the
/// refinement's best so far (in) and the improved one (out). The kCoarseSeeds best
/// coarse cells are each refined (one descent alone ends in a local optimum when the
/// stable pairs form a narrow band between coarse cells).
template <class Score, class ScoreAt>
void coarseToFine(int count_a, int count_b, int radius, const ScoreAt& score, Score& best, int& best_oa,
                  int& best_ob) {
  const int sa = std::max(1, (count_a + kCoarseSamples - 1) / kCoarseSamples);
  const int sb = std::max(1, (count_b + kCoarseSamples - 1) / kCoarseSamples);
  struct Cell {
    Score s;  // default: worst
    int oa = -1, ob = -1;
  };
  Cell seeds[kCoarseSeeds];  // best first
  for (int oa = sa / 2; oa < count_a; oa += sa)
    for (int ob = sb / 2; ob < count_b; ob += sb) {
      Cell c{score(oa, ob), oa, ob};
      for (Cell& k : seeds)
        if (c.s.better(k.s)) std::swap(c, k);
    }
  const int r = std::max(1, radius);
  // The incoming best first (its own neighbourhood was searched by the caller: descent only).
  Score cur = best;
  int ca = best_oa, cb = best_ob;
  refineAround(count_a, count_b, 0, best_oa, best_ob, score, cur, ca, cb);
  if (cur.better(best)) best = cur, best_oa = ca, best_ob = cb;
  for (const Cell& k : seeds) {
    if (k.oa < 0) break;
    cur = k.s, ca = k.oa, cb = k.ob;
    refineAround(count_a, count_b, r, k.oa, k.ob, score, cur, ca, cb);
    if (cur.better(best)) best = cur, best_oa = ca, best_ob = cb;
  }
}

}  // namespace gw::detail

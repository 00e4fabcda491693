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
//  2. the neighbourhood of each of the kCoarseSeeds best coarse pairs: its own
//     cell and one point more, at most +- radius points;
//  3. from each of those, from the caller's best pair and from its centroid seed (with its
//  neighbourhood too), a descent by +-1 point on either or both sides while the score improves.
// Cost O(kCoarseSamples^2 + kCoarseSeeds (cell + steps)) per pair instead of |A| |B| for the
// exhaustive refinement. Offsets are positions inside the regions (0 = first point).
#include <algorithm>

namespace gw::detail {

inline constexpr int kCoarseSamples = 16;
inline constexpr int kCoarseSeeds = 4;  ///< best coarse cells refined (neighbourhood + descent)

/// Neighbourhood (+- r) of (oa, ob), then a descent by +-1 point while the score improves;
/// cur/ca/cb: the best so far (in) and the improved one (out).
template <class Score, class ScoreAt>
void refineAround(int count_a, int count_b, int ra, int rb, int oa0, int ob0, const ScoreAt& score,
                  Score& cur, int& ca, int& cb) {
  auto consider = [&](int oa, int ob) {
    if (oa < 0 || ob < 0 || oa >= count_a || ob >= count_b) return false;
    const Score s = score(oa, ob, &cur);
    if (!s.better(cur)) return false;
    cur = s, ca = oa, cb = ob;
    return true;
  };
  for (int oa = oa0 - ra; oa <= oa0 + ra; ++oa)
    for (int ob = ob0 - rb; ob <= ob0 + rb; ++ob) consider(oa, ob);
  static constexpr int kMoves[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
  for (int step = 0; step < count_a + count_b; ++step) {
    bool moved = false;
    for (const auto& m : kMoves) moved = consider(ca + m[0], cb + m[1]) || moved;
    if (!moved) break;
  }
}

/// `score(oa, ob, bound)` returns a Score (with better()), exact when it beats *bound (null:
/// always; else it may be underestimated); best / best_oa / best_ob are the
/// refinement's best so far (in) and the improved one (out). The kCoarseSeeds best
/// coarse cells are each refined (one descent alone ends in a local optimum when the
/// stable pairs form a narrow band between coarse cells).
/// (seed_oa, seed_ob), when >= 0, is refined as one more seed (the caller's centroid seed).
template <class Score, class ScoreAt>
void coarseToFine(int count_a, int count_b, int radius, const ScoreAt& score, Score& best, int& best_oa,
                  int& best_ob, int seed_oa = -1, int seed_ob = -1) {
  const int sa = std::max(1, (count_a + kCoarseSamples - 1) / kCoarseSamples);
  const int sb = std::max(1, (count_b + kCoarseSamples - 1) / kCoarseSamples);
  struct Cell {
    Score s;  // default: worst
    int oa = -1, ob = -1;
  };
  Cell seeds[kCoarseSeeds];  // best first
  for (int oa = sa / 2; oa < count_a; oa += sa)
    for (int ob = sb / 2; ob < count_b; ob += sb) {
      Cell c{score(oa, ob, &seeds[kCoarseSeeds - 1].s), oa, ob};
      for (Cell& k : seeds)
        if (c.s.better(k.s)) std::swap(c, k);
    }
  // A seed's neighbourhood covers its own cell (half a stride each side, and one more point),
  // at most +- radius: wider, it would only re-evaluate the neighbouring cells' pairs.
  const int r = std::max(1, radius);
  const int ra = std::min(r, sa / 2 + 1), rb = std::min(r, sb / 2 + 1);
  // The incoming best first (its own neighbourhood was searched by the caller: descent only).
  Score cur = best;
  int ca = best_oa, cb = best_ob;
  refineAround(count_a, count_b, 0, 0, best_oa, best_ob, score, cur, ca, cb);
  if (cur.better(best)) best = cur, best_oa = ca, best_ob = cb;
  for (const Cell& k : seeds) {
    if (k.oa < 0) break;
    cur = k.s, ca = k.oa, cb = k.ob;
    refineAround(count_a, count_b, ra, rb, k.oa, k.ob, score, cur, ca, cb);
    if (cur.better(best)) best = cur, best_oa = ca, best_ob = cb;
  }
  if (seed_oa >= 0 && seed_ob >= 0 && seed_oa < count_a && seed_ob < count_b) {
    cur = score(seed_oa, seed_ob, nullptr), ca = seed_oa, cb = seed_ob;
    refineAround(count_a, count_b, ra, rb, seed_oa, seed_ob, score, cur, ca, cb);
    if (cur.better(best)) best = cur, best_oa = ca, best_ob = cb;
  }
}

}  // namespace gw::detail

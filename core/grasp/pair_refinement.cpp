#include "grasp/pair_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/cyclic_index.hpp"
#include "grasp/pair_bound.hpp"
#include "grasp/pair_score.hpp"

namespace gw::detail {
namespace {

/// A range [lo, hi) of region offsets with its summary; children -1 for a leaf.
struct RangeNode {
  int lo = 0, hi = 0;
  int child0 = -1, child1 = -1;
  RangeSummary s;
};

/// A region's points in order (offset 0 = region.first), their measures and the tree of
/// ranges (node 0 = the whole region).
struct RegionTree {
  int contour = 0;
  cv::Point2d ref{1, 0};   ///< the region's mean normal (unit: the summaries' reference)
  std::vector<int> index;  ///< contour point index of each offset
  std::vector<cv::Point2d> p, n;
  std::vector<double> alpha, fit;
  std::vector<RangeNode> nodes;
};

int buildNode(RegionTree& t, int lo, int hi) {
  const int id = static_cast<int>(t.nodes.size());
  t.nodes.push_back({lo, hi, -1, -1, {}});
  RangeSummary s;
  s.ref = t.ref;
  if (hi - lo <= kLeafPoints) {
    for (int o = lo; o < hi; ++o) {
      const auto u = static_cast<std::size_t>(o);
      s.add(t.p[u], t.n[u], t.alpha[u], t.fit[u]);
    }
  } else {
    const int mid = lo + (hi - lo) / 2;
    const int c0 = buildNode(t, lo, mid), c1 = buildNode(t, mid, hi);
    s = t.nodes[static_cast<std::size_t>(c0)].s;
    s.merge(t.nodes[static_cast<std::size_t>(c1)].s);
    t.nodes[static_cast<std::size_t>(id)].child0 = c0;
    t.nodes[static_cast<std::size_t>(id)].child1 = c1;
  }
  t.nodes[static_cast<std::size_t>(id)].s = s;
  return id;
}

RegionTree regionTree(const GraspRegion& r, const ContourMeasuresView& c) {
  RegionTree t;
  t.contour = r.contour;
  t.ref = r.normal * (1.0 / std::max(1e-12, std::sqrt(r.normal.dot(r.normal))));
  const int n = static_cast<int>(c.points->size());
  for (int o = 0; o < r.count; ++o) {
    const auto i = static_cast<std::size_t>(wrapIndex(r.first + o, n));
    t.index.push_back(static_cast<int>(i));
    t.p.push_back((*c.points)[i]);
    t.n.push_back((*c.normals)[i]);
    t.alpha.push_back((*c.curvature_deg)[i]);
    t.fit.push_back((*c.fit_px)[i]);
  }
  t.nodes.reserve(static_cast<std::size_t>(2 * (r.count / kLeafPoints + 2)));
  if (r.count > 0) buildNode(t, 0, r.count);
  return t;
}

/// What the refinement of one compatible pair found.
struct PairState {
  Score best;  ///< best scored point pair of the pair (Q_gap included when stable)
  int i = -1, j = -1;
  Score pruned;  ///< lowest bound of the ranges pruned below the pair's best (worst: none)
  bool any_pruned = false;
  void prune(const Score& bound) {
    any_pruned = true;
    if (bound.better(pruned)) pruned = bound;
  }
};

/// One region pair's ranges and the search's constants.
struct PairSearch {
  const RegionTree& a;
  const RegionTree& b;
  bool squeezing;
  const BoundContext& ctx;
};

/// Scores every point pair of ranges [a_lo, a_hi) x [b_lo, b_hi) into st (and *global).
void scoreRanges(const PairSearch& ps, const RangeNode& ra, const RangeNode& rb, PairState& st,
                 Score* global) {
  static constexpr Score kWithoutGap{-1, -1e300};  // no score beats it: scorePair leaves Q_gap out
  const QualityFrame& f = *ps.ctx.frame;
  const bool with_gap = ps.ctx.w.gap != 0 && f.gap_index;
  for (int i = ra.lo; i < ra.hi; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    for (int j = rb.lo; j < rb.hi; ++j) {
      const auto uj = static_cast<std::size_t>(j);
      const Score lb =
          scorePair<true>(ps.a.p[ui], ps.b.p[uj], ps.a.n[ui], ps.b.n[uj], ps.a.alpha[ui], ps.b.alpha[uj],
                          ps.a.fit[ui], ps.b.fit[uj], f, ps.squeezing, ps.ctx.prm, ps.ctx.w, &kWithoutGap);
      if (!lb.better(st.best)) continue;  // a lower bound of the exact score
      Score s = scorePair(ps.a.p[ui], ps.b.p[uj], ps.a.n[ui], ps.b.n[uj], ps.a.alpha[ui], ps.b.alpha[uj],
                          ps.a.fit[ui], ps.b.fit[uj], f, ps.squeezing, ps.ctx.prm, ps.ctx.w, &kWithoutGap);
      if (!s.better(st.best)) continue;  // Q_gap >= 0: no better with it
      if (with_gap && s.failed == 0)
        s.quality += ps.ctx.w.gap * gapFraction(ps.a.p[ui], ps.b.p[uj], *f.gap_index, ps.squeezing);
      if (!s.better(st.best)) continue;
      st.best = s, st.i = i, st.j = j;
      if (global && s.better(*global)) *global = s;
    }
  }
}

struct Item {
  int a = 0, b = 0;
  Score bound;
};

/// Branch and bound over the range pairs of one region pair (pair_refinement.hpp).
void searchPair(const PairSearch& ps, const Score& root_bound, PairState& st, Score& global,
                std::vector<Item>& stack) {
  stack.clear();
  stack.push_back({0, 0, root_bound});
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    if (!it.bound.better(st.best)) continue;  // cannot improve this pair: its optimum is unaffected
    if (!it.bound.better(global)) {
      st.prune(it.bound);
      continue;
    }
    const RangeNode& na = ps.a.nodes[static_cast<std::size_t>(it.a)];
    const RangeNode& nb = ps.b.nodes[static_cast<std::size_t>(it.b)];
    const bool leaf_a = na.child0 < 0, leaf_b = nb.child0 < 0;
    if (leaf_a && leaf_b) {
      scoreRanges(ps, na, nb, st, &global);
      continue;
    }
    const bool split_a = !leaf_a && (leaf_b || na.hi - na.lo >= nb.hi - nb.lo);
    Item c0 = it, c1 = it;
    if (split_a) {
      c0.a = na.child0, c1.a = na.child1;
    } else {
      c0.b = nb.child0, c1.b = nb.child1;
    }
    c0.bound = lowerBound(ps.a.nodes[static_cast<std::size_t>(c0.a)].s,
                          ps.b.nodes[static_cast<std::size_t>(c0.b)].s, ps.squeezing, ps.ctx);
    c1.bound = lowerBound(ps.a.nodes[static_cast<std::size_t>(c1.a)].s,
                          ps.b.nodes[static_cast<std::size_t>(c1.b)].s, ps.squeezing, ps.ctx);
    if (c0.bound.better(c1.bound)) std::swap(c0, c1);
    stack.push_back(c0);  // the worse one, visited second
    stack.push_back(c1);
  }
}

/// The candidate of a pair: its points at offsets (oa, ob), figures by evaluateMeasures.
Grasp candidate(const ObjectDescription& obj, const CompatiblePair& pr, const RegionTree& a,
                const RegionTree& b, int oa, int ob, const GraspParams& prm, const QualityFrame& frame) {
  const auto ua = static_cast<std::size_t>(oa), ub = static_cast<std::size_t>(ob);
  Grasp g;
  g.p1_loc = {a.contour, a.index[ua]};
  g.p2_loc = {b.contour, b.index[ub]};
  g.p1_rrp = obj.toRrp(g.p1_loc);
  g.p2_rrp = obj.toRrp(g.p2_loc);
  g.p1_px = a.p[ua];
  g.p2_px = b.p[ub];
  g.n1 = a.n[ua];
  g.n2 = b.n[ub];
  g.eval = evaluateMeasures(g.p1_px, g.p2_px, g.n1, g.n2, a.alpha[ua], b.alpha[ub], obj.moments, prm, &frame,
                            a.fit[ua], b.fit[ub]);
  g.type = g.eval.type;
  g.relative = relativeCoords(obj.moments, g.p1_px, g.p2_px);
  g.region1 = pr.region1;
  g.region2 = pr.region2;
  return g;
}

}  // namespace

std::vector<Grasp> refinePairs(const ObjectDescription& obj, const GraspSearchResult& res,
                               const std::vector<ContourMeasuresView>& contours, const GraspParams& prm) {
  const QualityFrame frame = qualityFrame(obj);
  const BoundContext ctx{&frame, prm, prm.weights()};
  std::vector<RegionTree> trees;
  trees.reserve(res.regions.size());
  for (const GraspRegion& r : res.regions)
    trees.push_back(regionTree(r, contours[static_cast<std::size_t>(r.contour)]));
  const std::size_t np = res.pairs.size();
  auto search = [&](std::size_t k) {
    const CompatiblePair& pr = res.pairs[k];
    return PairSearch{trees[static_cast<std::size_t>(pr.region1)],
                      trees[static_cast<std::size_t>(pr.region2)], pr.type == GraspType::Squeezing, ctx};
  };
  std::vector<Score> root(np);
  for (std::size_t k = 0; k < np; ++k) {
    const PairSearch ps = search(k);
    if (!ps.a.nodes.empty() && !ps.b.nodes.empty())
      root[k] = lowerBound(ps.a.nodes.front().s, ps.b.nodes.front().s, ps.squeezing, ctx);
  }
  std::vector<std::size_t> order(np);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return root[x].better(root[y]); });
  std::vector<PairState> states(np);
  Score global;
  std::vector<Item> stack;
  for (std::size_t k : order) {
    const PairSearch ps = search(k);
    if (ps.a.nodes.empty() || ps.b.nodes.empty()) continue;
    if (prm.exhaustive_refinement)
      scoreRanges(ps, ps.a.nodes.front(), ps.b.nodes.front(), states[k], &global);
    else
      searchPair(ps, root[k], states[k], global, stack);
  }
  std::vector<Grasp> out;
  out.reserve(np);
  for (std::size_t k = 0; k < np; ++k) {
    const CompatiblePair& pr = res.pairs[k];
    const RegionTree &a = trees[static_cast<std::size_t>(pr.region1)],
                     &b = trees[static_cast<std::size_t>(pr.region2)];
    const PairState& st = states[k];
    const GraspRegion &ra = res.regions[static_cast<std::size_t>(pr.region1)],
                      &rb = res.regions[static_cast<std::size_t>(pr.region2)];
    if (a.nodes.empty() || b.nodes.empty()) continue;
    auto centre = [&](const GraspRegion& r) {
      return wrapIndex(r.center - r.first,
                       static_cast<int>(contours[static_cast<std::size_t>(r.contour)].points->size()));
    };
    const int oa = st.i >= 0 ? st.i : centre(ra), ob = st.i >= 0 ? st.j : centre(rb);
    Grasp g = candidate(obj, pr, a, b, oa, ob, prm, frame);
    PairRefinement& note = g.refinement;
    note.pruned = st.any_pruned && (st.i < 0 || st.pruned.better(st.best));
    if (note.pruned) {
      note.bound_failed = st.pruned.failed;
      note.bound_quality = st.pruned.quality;
      note.best_failed = global.failed;
      note.best_quality = global.quality;
    }
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace gw::detail

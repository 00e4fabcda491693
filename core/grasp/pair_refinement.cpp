#include "grasp/pair_refinement.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/cyclic_index.hpp"
#include "common/geometry.hpp"
#include "grasp/grasp_quality.hpp"
#include "grasp/pair_bound.hpp"
#include "grasp/pair_kernels.hpp"
#include "grasp/pair_score.hpp"

namespace gw::detail {
namespace {

/// A range [lo, hi) of the points of one region (offsets into RegionPoints) with its
/// summary; children -1 for a leaf.
struct RangeNode {
  int lo = 0, hi = 0;
  int child0 = -1, child1 = -1;
  RangeSummary s;
};

/// The points of every region in order (region r at [begin[r], begin[r + 1]), offset 0 =
/// its first point, centre[r] its centre point), structure of arrays, and the trees of ranges of all regions
/// in one vector (region r's root: root[r], -1 for an empty region).
struct RegionPoints {
  std::vector<int> begin, root, contour, centre, index;  ///< per region (begin: + 1), per point
  std::vector<double> x, y, nx, ny, alpha, fit, angle;
  std::vector<RangeNode> nodes;
  PointArrays at(int o) const {
    const auto u = static_cast<std::size_t>(o);
    return {x.data() + u, y.data() + u, nx.data() + u, ny.data() + u, alpha.data() + u, fit.data() + u};
  }
  cv::Point2d p(int o) const { return {x[static_cast<std::size_t>(o)], y[static_cast<std::size_t>(o)]}; }
  cv::Point2d n(int o) const { return {nx[static_cast<std::size_t>(o)], ny[static_cast<std::size_t>(o)]}; }
  const RangeNode& node(int id) const { return nodes[static_cast<std::size_t>(id)]; }
};

/// RangeSummary::addWithAngle over the points [lo, hi), inlined, into d (its box, alpha,
/// fit and angle fields): the running extremes in registers (not inlined: in the recursive
/// caller they spill to memory, a store and a reload per point), stored once.
[[gnu::noinline]] void leafSummary(const RegionPoints& t, int lo, int hi, RangeSummary& d) {
  const RangeSummary e;  // the empty summary's extremes
  double x_lo = e.x_lo, x_hi = e.x_hi, y_lo = e.y_lo, y_hi = e.y_hi, a_hi = e.alpha_max_deg,
         f_hi = e.fit_max_px, n_lo = e.normal_lo_rad, n_hi = e.normal_hi_rad;
  for (int o = lo; o < hi; ++o) {
    const auto u = static_cast<std::size_t>(o);
    x_lo = minOf(x_lo, t.x[u]), x_hi = maxOf(x_hi, t.x[u]);
    y_lo = minOf(y_lo, t.y[u]), y_hi = maxOf(y_hi, t.y[u]);
    a_hi = maxOf(a_hi, t.alpha[u]), f_hi = maxOf(f_hi, t.fit[u]);
    n_lo = minOf(n_lo, t.angle[u]), n_hi = maxOf(n_hi, t.angle[u]);
  }
  d.x_lo = x_lo, d.x_hi = x_hi, d.y_lo = y_lo, d.y_hi = y_hi, d.alpha_max_deg = a_hi, d.fit_max_px = f_hi;
  d.normal_lo_rad = n_lo, d.normal_hi_rad = n_hi;
}

int buildNode(RegionPoints& t, const RangeSummary& ref, int lo, int hi) {
  const int id = static_cast<int>(t.nodes.size());
  t.nodes.push_back({lo, hi, -1, -1, {}});
  if (hi - lo <= kLeafPoints) {
    RangeSummary& d = t.nodes[static_cast<std::size_t>(id)].s;
    d.ref = ref.ref, d.ref_rad = ref.ref_rad;
    leafSummary(t, lo, hi, d);
    return id;
  }
  const int mid = lo + (hi - lo) / 2;
  const int c0 = buildNode(t, ref, lo, mid), c1 = buildNode(t, ref, mid, hi);
  RangeNode& nd = t.nodes[static_cast<std::size_t>(id)];  // taken after the children's push_back
  nd.s = t.node(c0).s;
  nd.s.merge(t.node(c1).s);
  nd.child0 = c0;
  nd.child1 = c1;
  return id;
}

/// Q_jaw's flat-run fits of the regions' points (flatRunFits' values: a region's points are
/// flat). Consecutive regions of one flat run share its walk: the flat points before a
/// region that starts where the last one ended are the last one's plus its points.
void regionFits(const std::vector<GraspRegion>& regions, const std::vector<ContourMeasuresView>& cs,
                RegionPoints& t) {
  const std::size_t nr = regions.size();
  thread_local std::vector<int> before, after;
  before.assign(nr, 0), after.assign(nr, 0);
  auto size = [&](std::size_t r) {
    return static_cast<int>(cs[static_cast<std::size_t>(regions[r].contour)].points->size());
  };
  auto follows = [&](std::size_t a, std::size_t b) {  // region b starts right after region a
    return regions[a].contour == regions[b].contour && regions[a].count > 0 &&
           wrapIndex(regions[a].first + regions[a].count, size(a)) == regions[b].first;
  };
  for (std::size_t r = 0; r < nr; ++r) {
    const ContourMeasuresView& c = cs[static_cast<std::size_t>(regions[r].contour)];
    if (!c.fits || regions[r].count <= 0) continue;
    before[r] = r > 0 && follows(r - 1, r)
                    ? before[r - 1] + regions[r - 1].count
                    : flatPointsBeside(*c.curvature_deg, c.alpha_deg, regions[r].first, -1);
  }
  for (std::size_t r = nr; r-- > 0;) {
    const ContourMeasuresView& c = cs[static_cast<std::size_t>(regions[r].contour)];
    if (!c.fits || regions[r].count <= 0) continue;
    const int n = size(r);
    if (before[r] >= n) continue;  // every point flat
    after[r] =
        r + 1 < nr && follows(r, r + 1)
            ? after[r + 1] + regions[r + 1].count
            : flatPointsBeside(*c.curvature_deg, c.alpha_deg, regions[r].first + regions[r].count - 1, +1);
  }
  for (std::size_t r = 0; r < nr; ++r) {
    const ContourMeasuresView& c = cs[static_cast<std::size_t>(regions[r].contour)];
    if (c.fits && regions[r].count > 0)
      flatRunFitsFromCounts(size(r), before[r], after[r], regions[r].count, c.spacing_px,
                            t.fit.data() + static_cast<std::size_t>(t.begin[r]));
  }
}

/// Fills t (its buffers reused from the last search: no allocation once they are large enough).
void regionPoints(const std::vector<GraspRegion>& regions, const std::vector<ContourMeasuresView>& cs,
                  RegionPoints& t) {
  for (auto* v : {&t.begin, &t.root, &t.contour, &t.centre}) v->clear();
  t.nodes.clear();
  std::size_t total = 0;
  for (const GraspRegion& r : regions) total += static_cast<std::size_t>(std::max(0, r.count));
  for (auto* v : {&t.x, &t.y, &t.nx, &t.ny, &t.alpha, &t.fit, &t.angle}) v->resize(total);
  t.index.resize(total);
  t.nodes.reserve(2 * (total / kLeafPoints + 2 * regions.size()));
  std::size_t o = 0;
  for (const GraspRegion& r : regions) {
    const ContourMeasuresView& c = cs[static_cast<std::size_t>(r.contour)];
    const int n = static_cast<int>(c.points->size()), first = static_cast<int>(o);
    t.begin.push_back(first);
    t.contour.push_back(r.contour);
    t.centre.push_back(first + wrapIndex(r.center - r.first, n));
    // The region's points in contour order: at most two contiguous spans (no index wrap).
    const int from = wrapIndex(r.first, n), count = std::min(std::max(0, r.count), n);
    const cv::Point2d* pts = c.points->data();
    const cv::Point2d* nrm = c.normals->data();
    const double* curv = c.curvature_deg->data();
    auto span = [&](int lo, int hi) {
      for (int i = lo; i < hi; ++i, ++o) {
        const auto ui = static_cast<std::size_t>(i);
        t.index[o] = i;
        t.x[o] = pts[ui].x, t.y[o] = pts[ui].y;
        t.nx[o] = nrm[ui].x, t.ny[o] = nrm[ui].y;
        t.alpha[o] = curv[ui];
      }
    };
    span(from, std::min(n, from + count));
    span(0, from + count - n);
    const auto f = static_cast<std::size_t>(first);
    std::fill_n(t.fit.data() + f, r.count, 0.0);
    // The region's mean normal, unit: the summaries' reference direction.
    const cv::Point2d ref = r.normal * (1.0 / std::max(1e-12, std::sqrt(r.normal.dot(r.normal))));
    normalAnglesRad(ref.x, ref.y, t.nx.data() + f, t.ny.data() + f, r.count, t.angle.data() + f);
  }
  t.begin.push_back(static_cast<int>(o));
  regionFits(regions, cs, t);
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const cv::Point2d nr = regions[r].normal;
    RangeSummary ref;
    ref.setReference(nr * (1.0 / std::max(1e-12, std::sqrt(nr.dot(nr)))));
    t.root.push_back(regions[r].count > 0 ? buildNode(t, ref, t.begin[r], t.begin[r] + regions[r].count)
                                          : -1);
  }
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

/// The search's constants and buffers.
struct SearchContext {
  const RegionPoints& pts;
  BoundContext bound;
  LeafConstants leaf;
  std::vector<double> failed, quality;  ///< leafLowerBounds' outputs
};

LeafConstants leafConstants(const QualityFrame& f, const GraspParams& prm, const QualityWeights& w,
                            bool squeezing) {
  LeafConstants k;
  k.cx = f.centroid_px.x, k.cy = f.centroid_px.y;
  k.alpha_deg = prm.alpha_deg, k.beta_deg = prm.beta_deg, k.gamma_px = prm.gamma_px;
  k.min_open_px = squeezing ? prm.min_opening_px : std::max(prm.min_opening_px, prm.finger_width_px);
  k.max_open_px = prm.max_opening_px;
  k.fw_px = prm.finger_width_px, k.jaw_check = prm.jaw_fit_check, k.squeezing = squeezing;
  k.alpha_norm = 1.0 / (2.0 * std::max(1e-9, 180.0 - prm.alpha_deg));
  k.beta_norm = 1.0 / (2.0 * std::max(1e-9, prm.beta_deg));
  k.gamma_norm = 1.0 / std::max(1e-9, prm.gamma_px);
  k.inv_sqrt_area = f.inv_sqrt_area, k.inv_gyration = 1.0 / f.gyration_radius_px;
  k.inv_fw = 1.0 / std::max(1e-9, prm.finger_width_px), k.clearance2_px = 2.0 * prm.clearance_px;
  k.inv_usable = 1.0 / std::max(1e-9, std::min(prm.max_opening_px, f.major_hi_px - f.major_lo_px));
  k.major_x = f.major_axis.x, k.major_y = f.major_axis.y, k.major_lo = f.major_lo_px,
  k.major_hi = f.major_hi_px;
  k.inv_half = 1.0 / std::max(1e-9, 0.5 * (f.major_hi_px - f.major_lo_px));
  const bool gripper = w.torque != 0 || w.jaw != 0 || w.range != 0 || w.ends != 0;
  k.w_alpha = w.alpha, k.w_beta = w.beta, k.w_gamma = w.gamma, k.w_open = w.opening;
  k.w_torque = gripper ? w.torque : 0, k.w_jaw = gripper ? w.jaw : 0, k.w_range = gripper ? w.range : 0;
  k.w_ends = gripper ? w.ends : 0;
  return k;
}

/// Scores every point pair of ranges ra x rb into st (and global): the vectorized lower
/// bound first, scorePair for the pairs it does not rule out, Q_gap last.
void scoreRanges(SearchContext& sc, bool squeezing, const RangeNode& ra, const RangeNode& rb, PairState& st,
                 Score& global) {
  static constexpr Score kWithoutGap{-1, -1e300};  // no score beats it: scorePair leaves Q_gap out
  const RegionPoints& t = sc.pts;
  const QualityFrame& f = *sc.bound.frame;
  const bool with_gap = sc.bound.w.gap != 0 && f.gap_index;
  sc.leaf.squeezing = squeezing;
  sc.leaf.min_open_px = squeezing ? sc.bound.prm.min_opening_px
                                  : std::max(sc.bound.prm.min_opening_px, sc.bound.prm.finger_width_px);
  const int nb = rb.hi - rb.lo;
  const PointArrays a = t.at(0), b = t.at(rb.lo);
  for (int i = ra.lo; i < ra.hi; ++i) {
    leafLowerBounds(sc.leaf, a, i, b, nb, sc.failed.data(), sc.quality.data());
    for (int jj = 0; jj < nb; ++jj) {
      const auto ujj = static_cast<std::size_t>(jj);
      if (!Score{static_cast<int>(sc.failed[ujj]), sc.quality[ujj]}.better(st.best)) continue;
      const int j = rb.lo + jj;
      const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
      Score s = scorePair(t.p(i), t.p(j), t.n(i), t.n(j), t.alpha[ui], t.alpha[uj], t.fit[ui], t.fit[uj], f,
                          squeezing, sc.bound.prm, sc.bound.w, &kWithoutGap);
      if (!s.better(st.best)) continue;  // Q_gap >= 0: no better with it
      if (with_gap && s.failed == 0)
        s.quality += sc.bound.w.gap * gapFraction(t.p(i), t.p(j), *f.gap_index, squeezing);
      if (!s.better(st.best)) continue;
      st.best = s, st.i = i, st.j = j;
      if (s.better(global)) global = s;
    }
  }
}

struct Item {
  int a = 0, b = 0;  ///< range nodes
  int pair = 0;      ///< compatible pair
  Score bound;
};

/// Branch and bound over the range pairs of every compatible pair at once, best bound
/// first (one heap): a range pair is split (or, two leaves, scored) only when its bound
/// beats both its pair's best and the best over all pairs; once the heap's best bound does
/// not beat the search's best, what remains is pruned (pair_refinement.hpp).
void bestFirst(SearchContext& sc, const GraspSearchResult& res, const std::vector<Score>& root,
               std::vector<PairState>& states, Score& global) {
  const RegionPoints& t = sc.pts;
  auto worse = [](const Item& x, const Item& y) { return y.bound.better(x.bound); };
  std::vector<Item> heap;
  heap.reserve(4 * root.size() + 64);
  for (std::size_t k = 0; k < root.size(); ++k) {
    const int ra = t.root[static_cast<std::size_t>(res.pairs[k].region1)];
    const int rb = t.root[static_cast<std::size_t>(res.pairs[k].region2)];
    if (ra >= 0 && rb >= 0) heap.push_back({ra, rb, static_cast<int>(k), root[k]});
  }
  std::make_heap(heap.begin(), heap.end(), worse);
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), worse);
    const Item it = heap.back();
    heap.pop_back();
    PairState& st = states[static_cast<std::size_t>(it.pair)];
    if (!it.bound.better(st.best)) continue;  // cannot improve this pair: its optimum is unaffected
    if (!it.bound.better(global)) {           // nor anything left: the rest is pruned
      st.prune(it.bound);
      for (const Item& r : heap)
        if (r.bound.better(states[static_cast<std::size_t>(r.pair)].best))
          states[static_cast<std::size_t>(r.pair)].prune(r.bound);
      return;
    }
    const bool squeezing = res.pairs[static_cast<std::size_t>(it.pair)].type == GraspType::Squeezing;
    const RangeNode& na = t.node(it.a);
    const RangeNode& nb = t.node(it.b);
    const bool leaf_a = na.child0 < 0, leaf_b = nb.child0 < 0;
    if (leaf_a && leaf_b) {
      scoreRanges(sc, squeezing, na, nb, st, global);
      continue;
    }
    const bool split_a = !leaf_a && (leaf_b || na.hi - na.lo >= nb.hi - nb.lo);
    const Score& cut = st.best.better(global) ? st.best : global;  // what a child must beat
    for (int c = 0; c < 2; ++c) {
      Item ch = it;
      if (split_a)
        ch.a = c == 0 ? na.child0 : na.child1;
      else
        ch.b = c == 0 ? nb.child0 : nb.child1;
      ch.bound = lowerBound(t.node(ch.a).s, t.node(ch.b).s, squeezing, sc.bound, &cut);
      if (!ch.bound.better(cut)) {  // pruned now: recorded as the heap's end would
        if (ch.bound.better(st.best)) st.prune(ch.bound);
        continue;
      }
      heap.push_back(ch);
      std::push_heap(heap.begin(), heap.end(), worse);
    }
  }
}

/// The candidate of a pair: its points at offsets (oa, ob), figures by evaluateMeasures.
Grasp candidate(const ObjectDescription& obj, const CompatiblePair& pr, const RegionPoints& t, int oa, int ob,
                const GraspParams& prm, const QualityFrame& frame) {
  const auto ua = static_cast<std::size_t>(oa), ub = static_cast<std::size_t>(ob);
  Grasp g;
  g.p1_loc = {t.contour[static_cast<std::size_t>(pr.region1)], t.index[ua]};
  g.p2_loc = {t.contour[static_cast<std::size_t>(pr.region2)], t.index[ub]};
  g.p1_rrp = obj.toRrp(g.p1_loc);
  g.p2_rrp = obj.toRrp(g.p2_loc);
  g.p1_px = t.p(oa);
  g.p2_px = t.p(ob);
  g.n1 = t.n(oa);
  g.n2 = t.n(ob);
  g.eval = evaluateMeasures(g.p1_px, g.p2_px, g.n1, g.n2, t.alpha[ua], t.alpha[ub], obj.moments, prm, &frame,
                            t.fit[ua], t.fit[ub]);
  g.type = g.eval.type;
  g.relative = relativeCoords(obj.moments, g.p1_px, g.p2_px);
  g.region1 = pr.region1;
  g.region2 = pr.region2;
  return g;
}

/// The candidate of pair k from its state (pair_refinement.hpp).
Grasp pairCandidate(const ObjectDescription& obj, const GraspSearchResult& res, const RegionPoints& t,
                    std::size_t k, const PairState& st, const Score& global, const GraspParams& prm,
                    const QualityFrame& frame) {
  const CompatiblePair& pr = res.pairs[k];
  auto centre = [&](int r) { return t.centre[static_cast<std::size_t>(r)]; };
  const int oa = st.i >= 0 ? st.i : centre(pr.region1), ob = st.i >= 0 ? st.j : centre(pr.region2);
  Grasp g = candidate(obj, pr, t, oa, ob, prm, frame);
  PairRefinement& note = g.refinement;
  note.pruned = st.any_pruned && (st.i < 0 || st.pruned.better(st.best));
  if (note.pruned) {
    note.bound_failed = st.pruned.failed;
    note.bound_quality = st.pruned.quality;
    note.best_failed = global.failed;
    note.best_quality = global.quality;
  }
  return g;
}

}  // namespace

std::vector<Grasp> refinePairs(const ObjectDescription& obj, const GraspSearchResult& res,
                               const std::vector<ContourMeasuresView>& contours, const GraspParams& prm) {
  const QualityFrame frame = qualityFrame(obj);
  thread_local RegionPoints buffers;
  regionPoints(res.regions, contours, buffers);
  const RegionPoints& pts = buffers;
  SearchContext sc{pts, BoundContext{&frame, prm, prm.weights()}, {}, {}, {}};
  sc.bound.prepare();
  sc.leaf = leafConstants(frame, prm, sc.bound.w, true);
  int most = 0;
  for (const GraspRegion& r : res.regions) most = std::max(most, r.count);
  sc.failed.resize(static_cast<std::size_t>(most));
  sc.quality.resize(static_cast<std::size_t>(most));
  const std::size_t np = res.pairs.size();
  auto roots = [&](std::size_t k) {
    return std::pair{pts.root[static_cast<std::size_t>(res.pairs[k].region1)],
                     pts.root[static_cast<std::size_t>(res.pairs[k].region2)]};
  };
  std::vector<Score> root(np);
  for (std::size_t k = 0; k < np; ++k) {
    const auto [ra, rb] = roots(k);
    if (ra >= 0 && rb >= 0)
      root[k] =
          lowerBound(pts.node(ra).s, pts.node(rb).s, res.pairs[k].type == GraspType::Squeezing, sc.bound);
  }
  std::vector<std::size_t> order(np);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return root[x].better(root[y]); });
  std::vector<PairState> states(np);
  Score global;
  if (prm.exhaustive_refinement) {
    for (std::size_t k : order) {
      const auto [ra, rb] = roots(k);
      if (ra >= 0 && rb >= 0)
        scoreRanges(sc, res.pairs[k].type == GraspType::Squeezing, pts.node(ra), pts.node(rb), states[k],
                    global);
    }
  } else {
    bestFirst(sc, res, root, states, global);
  }
  std::vector<Grasp> out;
  out.reserve(np);
  for (std::size_t k = 0; k < np; ++k) {
    const auto [ra, rb] = roots(k);
    if (ra >= 0 && rb >= 0) out.push_back(pairCandidate(obj, res, pts, k, states[k], global, prm, frame));
  }
  return out;
}

}  // namespace gw::detail

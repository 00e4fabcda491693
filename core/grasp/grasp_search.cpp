#include "grasp/grasp_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/cyclic_index.hpp"
#include "common/geometry.hpp"
#include "grasp/coarse_refinement.hpp"
#include "grasp/grasp_regions.hpp"
#include "grasp/pair_score.hpp"

namespace gw {
namespace {

using detail::Score;
using detail::scorePair;

constexpr int kMinContourPoints = 8;
/// Refined pairs at most (a jagged contour can give thousands, ~0.2 ms each).
constexpr std::size_t kMaxRefinedPairs = 1500;
/// Region pairs of at most this many point pairs are refined exhaustively (about what
/// coarse-to-fine evaluates: 16 x 16 coarse cells + 4 neighbourhoods of 13 x 13).
constexpr int kExhaustivePairCells = 1024;

/// Per-contour data prepared once per search.
struct ContourData {
  const Contour* contour = nullptr;
  int k = 1;
  double spacing = 1;
  std::vector<cv::Point2d> normal;
  std::vector<int> sign;
  std::vector<double> fit_px;  ///< length of the flat run (alpha >= alpha_deg) centred on each point
};

/// Geometry of a region kept for the pair tests.
struct RegionGeom {
  cv::Point2d center_px;
  double radius_px = 0;   // max distance from center_px to a region point
  double spread_deg = 0;  // max angle between a point's normal and the region's mean normal
};

/// Indices of the points of region r to try in the refinement: the whole
/// region (exhaustive) or the points within the refinement radius of the
/// region point at offset `mid` (0 <= mid < r.count).
void candidates(const GraspRegion& r, int mid, int n, double spacing, const GraspParams& prm, bool exhaustive,
                const std::vector<double>& fit_px, std::vector<int>& out, std::vector<double>& fit) {
  out.clear();
  fit.clear();
  int lo = 0, hi = r.count - 1;
  if (!exhaustive) {
    const int rad = static_cast<int>(std::lround(prm.refine_radius_px / std::max(1e-9, spacing)));
    lo = std::max(0, mid - rad);
    hi = std::min(r.count - 1, mid + rad);
  }
  for (int o = lo; o <= hi; ++o) {
    out.push_back(wrapIndex(r.first + o, n));
    fit.push_back(fit_px[static_cast<std::size_t>(out.back())]);
  }
}

/// Offset in region r of the point whose projection on e is closest to `target`.
int seedOffset(const GraspRegion& r, const std::vector<cv::Point2d>& pts, cv::Point2d e, double target) {
  const int n = static_cast<int>(pts.size());
  int best = (r.count - 1) / 2;
  double bd = 1e300;
  for (int o = 0; o < r.count; ++o) {
    const double dd = std::abs(e.dot(pts[static_cast<std::size_t>(wrapIndex(r.first + o, n))]) - target);
    if (dd < bd) bd = dd, best = o;
  }
  return best;
}

/// Step 1: curvature, normals and grasp regions on every contour (into res).
std::vector<ContourData> findRegions(const ObjectDescription& obj, const GraspParams& prm,
                                     GraspSearchResult& res) {
  const std::size_t nc = obj.contours.size();
  std::vector<ContourData> cd(nc);
  for (std::size_t c = 0; c < nc; ++c) {
    const Contour& ct = obj.contours[c];
    if ((c > 0 && !prm.use_holes) || ct.points.size() < static_cast<std::size_t>(kMinContourPoints)) continue;
    ContourData& d = cd[c];
    d.contour = &ct;
    d.spacing = std::max(1e-9, meanPointSpacing(ct.points));
    d.k = kFromFingerWidth(prm.finger_width_px, d.spacing, ct.points.size());
    res.k_points[c] = d.k;
    contourGeometry(ct.points, d.k, prm.curvature_function, &res.curvature_deg[c], &d.normal,
                    prm.region_accumulation == RegionAccumulation::Bending ? &d.sign : nullptr);
    // The image frame is not an object edge: points on it never enter a grasp region.
    std::vector<double> region_curv = res.curvature_deg[c];
    if (ct.on_image_border.size() == region_curv.size())
      for (std::size_t i = 0; i < region_curv.size(); ++i)
        if (ct.on_image_border[i]) region_curv[i] = -1;
    auto regs = regionsFromCurvature(static_cast<int>(c), region_curv, d.normal, d.sign, d.spacing, d.k, prm);
    res.regions.insert(res.regions.end(), regs.begin(), regs.end());
    if (prm.quality_weight_jaw != 0)
      d.fit_px = flatRunFits(res.curvature_deg[c], prm.alpha_deg, d.spacing);
    else
      d.fit_px.assign(ct.points.size(), 0.0);
  }
  return cd;
}

/// Centre and radius of each region, for the pair tests.
std::vector<RegionGeom> regionGeometry(const ObjectDescription& obj, const std::vector<ContourData>& cd,
                                       const std::vector<GraspRegion>& regions) {
  std::vector<RegionGeom> geom(regions.size());
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const GraspRegion& g = regions[r];
    const auto& pts = obj.contours[static_cast<std::size_t>(g.contour)].points;
    const int n = static_cast<int>(pts.size());
    geom[r].center_px = pts[static_cast<std::size_t>(g.center)];
    const auto& nrm = cd[static_cast<std::size_t>(g.contour)].normal;
    double rad2 = 0, min_cos = 1;
    for (int o = 0; o < g.count; ++o) {
      const auto i = static_cast<std::size_t>(wrapIndex(g.first + o, n));
      const cv::Point2d v = pts[i] - geom[r].center_px;
      rad2 = std::max(rad2, v.dot(v));
      min_cos = std::min(min_cos, nrm[i].dot(g.normal));
    }
    geom[r].radius_px = std::sqrt(rad2);
    geom[r].spread_deg = std::acos(std::clamp(min_cos, -1.0, 1.0)) * kRadToDeg;
  }
  return geom;
}

/// [min, max] of e . p over the points p of region r.
std::pair<double, double> projection(const ObjectDescription& obj, const GraspRegion& r, cv::Point2d e) {
  const auto& pts = obj.contours[static_cast<std::size_t>(r.contour)].points;
  const int n = static_cast<int>(pts.size());
  double lo = 1e300, hi = -1e300;
  for (int o = 0; o < r.count; ++o) {
    const double v = e.dot(pts[static_cast<std::size_t>(wrapIndex(r.first + o, n))]);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {lo, hi};
}

/// Step 2: compatible pairs of regions.
std::vector<CompatiblePair> compatiblePairs(const ObjectDescription& obj, const std::vector<ContourData>& cd,
                                            const std::vector<GraspRegion>& regions, const GraspParams& prm) {
  const std::vector<RegionGeom> geom = regionGeometry(obj, cd, regions);
  const std::size_t nr = regions.size();
  std::vector<CompatiblePair> pairs;
  for (std::size_t a = 0; a < nr; ++a) {
    for (std::size_t b = a + 1; b < nr; ++b) {
      const GraspRegion &ra = regions[a], &rb = regions[b];
      // (a) not opposite within pi +- (2 beta + the two regions' normal spreads)
      const double tol_deg = 2.0 * prm.beta_deg + geom[a].spread_deg + geom[b].spread_deg;
      const double dev_deg = std::acos(std::clamp(-ra.normal.dot(rb.normal), -1.0, 1.0)) * kRadToDeg;
      if (dev_deg > tol_deg) continue;
      const cv::Point2d gap = geom[b].center_px - geom[a].center_px;
      const double dist = std::hypot(gap.x, gap.y), reach = geom[a].radius_px + geom[b].radius_px;
      if (dist - reach > prm.max_opening_px || dist + reach < prm.min_opening_px) continue;  // gripper limits
      const double sa = ra.normal.dot(gap), sb = -rb.normal.dot(gap);
      if (sa == 0 || (sa > 0) != (sb > 0)) continue;  // (c) normals disagree on the side of the gap
      // (b) confronted: projections on the axis e across the common direction d overlap,
      // within what a grasp line at most beta off a point normal can bridge.
      const cv::Point2d d = unit(ra.normal - rb.normal), e(-d.y, d.x);
      const auto [la, ha] = projection(obj, ra, e);
      const auto [lb, hb] = projection(obj, rb, e);
      const double skew_deg = prm.beta_deg + 0.5 * dev_deg + std::min(geom[a].spread_deg, geom[b].spread_deg);
      const double bridge_px =
          std::min(dist + reach, prm.max_opening_px) * std::sin(std::min(90.0, skew_deg) / kRadToDeg);
      if (std::max(la, lb) - std::min(ha, hb) > bridge_px) continue;
      pairs.push_back(
          {static_cast<int>(a), static_cast<int>(b), sa < 0 ? GraspType::Squeezing : GraspType::Expansion});
    }
  }
  return pairs;
}

/// Per-search data of the refinement: the object's quality frame and reused candidate buffers.
struct RefineBuffers {
  QualityFrame frame;
  std::vector<int> ca, cb;              // refinement candidates
  std::vector<double> fa, fb;           // their flat-run lengths, px
  std::vector<detail::GridCell> cells;  // a grid's pairs (bestInGrid)
};

/// Steps 3-4: the refined, evaluated grasp of one compatible pair.
Grasp refinePair(const ObjectDescription& obj, const CompatiblePair& pr, const GraspSearchResult& res,
                 const std::vector<ContourData>& cd, const GraspParams& prm, RefineBuffers& buf) {
  const cv::Point2d centroid = obj.moments.centroid_px;
  const QualityWeights weights = prm.weights();
  auto &ca = buf.ca, &cb = buf.cb;
  auto &fa = buf.fa, &fb = buf.fb;
  const GraspRegion &ra = res.regions[static_cast<std::size_t>(pr.region1)],
                    &rb = res.regions[static_cast<std::size_t>(pr.region2)];
  const ContourData &da = cd[static_cast<std::size_t>(ra.contour)],
                    &db = cd[static_cast<std::size_t>(rb.contour)];
  const auto &pa = da.contour->points, &pb = db.contour->points;
  const auto &ka = res.curvature_deg[static_cast<std::size_t>(ra.contour)],
             &kb = res.curvature_deg[static_cast<std::size_t>(rb.contour)];
  const bool squeezing = pr.type == GraspType::Squeezing;
  // A small pair is searched exhaustively: no dearer than coarse-to-fine, and its optimum.
  const bool exhaustive = prm.exhaustive_refinement || ra.count * rb.count <= kExhaustivePairCells;
  Score best;
  int bi = ra.center, bj = rb.center;
  double bfa = 0, bfb = 0;
  auto grid = [&](int mid_a, int mid_b) {
    candidates(ra, mid_a, static_cast<int>(pa.size()), da.spacing, prm, exhaustive, da.fit_px, ca, fa);
    candidates(rb, mid_b, static_cast<int>(pb.size()), db.spacing, prm, exhaustive, db.fit_px, cb, fb);
    auto score = [&](std::size_t x, std::size_t y, const Score* bound) {
      const auto ui = static_cast<std::size_t>(ca[x]), uj = static_cast<std::size_t>(cb[y]);
      return scorePair(pa[ui], pb[uj], da.normal[ui], db.normal[uj], ka[ui], kb[uj], fa[x], fb[y], buf.frame,
                       squeezing, prm, weights, bound);
    };
    std::size_t x = 0, y = 0;
    if (detail::bestInGrid(ca.size(), cb.size(), score, weights.gap != 0, buf.cells, best, x, y))
      bi = ca[x], bj = cb[y], bfa = fa[x], bfb = fb[y];
  };
  // Neighbourhood of the region centres (l. 1460).
  grid((ra.count - 1) / 2, (rb.count - 1) / 2);
  if (!exhaustive) {  // coarse grid over the whole regions, then descent
    const int na = static_cast<int>(pa.size()), nb = static_cast<int>(pb.size());
    auto score = [&](int oa, int ob, const Score* bound) {
      const auto i = static_cast<std::size_t>(wrapIndex(ra.first + oa, na)),
                 j = static_cast<std::size_t>(wrapIndex(rb.first + ob, nb));
      return scorePair(pa[i], pb[j], da.normal[i], db.normal[j], ka[i], kb[j], da.fit_px[i], db.fit_px[j],
                       buf.frame, squeezing, prm, weights, bound);
    };
    // One more seed: the points where the ideal grasp line through the centroid
    // (direction n_a - n_b) meets the regions.
    int seed_a = -1, seed_b = -1;
    if (prm.refine_centroid_seed) {
      const cv::Point2d d = unit(ra.normal - rb.normal), e(-d.y, d.x);
      const double target = e.dot(centroid);
      seed_a = seedOffset(ra, pa, e, target), seed_b = seedOffset(rb, pb, e, target);
    }
    int oa = wrapIndex(bi - ra.first, na), ob = wrapIndex(bj - rb.first, nb);
    detail::coarseToFine(ra.count, rb.count, static_cast<int>(std::lround(prm.refine_radius_px / da.spacing)),
                         score, best, oa, ob, seed_a, seed_b);
    bi = wrapIndex(ra.first + oa, na);
    bj = wrapIndex(rb.first + ob, nb);
    bfa = da.fit_px[static_cast<std::size_t>(bi)];
    bfb = db.fit_px[static_cast<std::size_t>(bj)];
  }
  Grasp g;
  g.p1_loc = {ra.contour, bi};
  g.p2_loc = {rb.contour, bj};
  g.p1_rrp = obj.toRrp(g.p1_loc);
  g.p2_rrp = obj.toRrp(g.p2_loc);
  g.p1_px = pa[static_cast<std::size_t>(bi)];
  g.p2_px = pb[static_cast<std::size_t>(bj)];
  g.n1 = da.normal[static_cast<std::size_t>(bi)];
  g.n2 = db.normal[static_cast<std::size_t>(bj)];
  g.eval = evaluateMeasures(g.p1_px, g.p2_px, g.n1, g.n2, ka[static_cast<std::size_t>(bi)],
                            kb[static_cast<std::size_t>(bj)], obj.moments, prm, &buf.frame, bfa, bfb);
  g.type = g.eval.type;
  g.relative = relativeCoords(obj.moments, g.p1_px, g.p2_px);
  g.region1 = pr.region1;
  g.region2 = pr.region2;
  return g;
}

/// The pairs step 3 refines (in pair order): all, or the kMaxRefinedPairs whose points at
/// the two region centres score best.
std::vector<std::size_t> pairsToRefine(const GraspSearchResult& res, const std::vector<ContourData>& cd,
                                       const GraspParams& prm, const QualityFrame& frame) {
  std::vector<std::size_t> order(res.pairs.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (order.size() <= kMaxRefinedPairs) return order;
  const QualityWeights weights = prm.weights();
  std::vector<Score> seed(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const CompatiblePair& pr = res.pairs[k];
    const GraspRegion &ra = res.regions[static_cast<std::size_t>(pr.region1)],
                      &rb = res.regions[static_cast<std::size_t>(pr.region2)];
    const ContourData &da = cd[static_cast<std::size_t>(ra.contour)],
                      &db = cd[static_cast<std::size_t>(rb.contour)];
    const auto i = static_cast<std::size_t>(ra.center), j = static_cast<std::size_t>(rb.center);
    seed[k] = scorePair(da.contour->points[i], db.contour->points[j], da.normal[i], db.normal[j],
                        res.curvature_deg[static_cast<std::size_t>(ra.contour)][i],
                        res.curvature_deg[static_cast<std::size_t>(rb.contour)][j], da.fit_px[i],
                        db.fit_px[j], frame, pr.type == GraspType::Squeezing, prm, weights, nullptr);
  }
  std::nth_element(order.begin(), order.begin() + kMaxRefinedPairs, order.end(),
                   [&](std::size_t x, std::size_t y) { return seed[x].better(seed[y]); });
  order.resize(kMaxRefinedPairs);
  std::sort(order.begin(), order.end());
  return order;
}

/// Step 5: sort (stable first, then fewer failures, then quality) and select.
void sortAndSelect(GraspSearchResult& res) {
  std::stable_sort(res.grasps.begin(), res.grasps.end(), [](const Grasp& x, const Grasp& y) {
    if (x.eval.failed_count != y.eval.failed_count) return x.eval.failed_count < y.eval.failed_count;
    return x.eval.quality < y.eval.quality;
  });
  if (res.grasps.front().eval.stable()) {
    res.selected = 0;
    res.status = GraspSearchStatus::Ok;
    res.message = std::to_string(res.grasps.size()) + " grasps, best quality " +
                  std::to_string(res.grasps.front().eval.quality);
  } else {
    res.status = GraspSearchStatus::NoStableGrasp;
    res.message = std::to_string(res.grasps.size()) + " grasps, none stable; best fails " +
                  res.grasps.front().eval.reasons();
  }
}

}  // namespace

GraspSearchResult GraspSearch::search(const ObjectDescription& obj) const {
  const GraspParams& prm = params_;
  GraspSearchResult res;
  if (obj.empty()) {
    res.status = GraspSearchStatus::NoObject;
    res.message = "no object to search grasps on";
    return res;
  }
  const std::size_t nc = obj.contours.size();
  res.curvature_deg.resize(nc);
  res.k_points.assign(nc, 0);
  if (obj.external().points.size() < static_cast<std::size_t>(kMinContourPoints)) {
    res.status = GraspSearchStatus::ContourTooSmall;
    res.message = "external contour has " + std::to_string(obj.external().points.size()) + " points (needs " +
                  std::to_string(kMinContourPoints) + ")";
    return res;
  }
  const std::vector<ContourData> cd = findRegions(obj, prm, res);
  if (res.regions.empty()) {
    res.status = GraspSearchStatus::NoRegions;
    res.message =
        "no grasp region: no run of points with curvature angle >= " + std::to_string(prm.alpha_deg) + " deg";
    return res;
  }
  res.pairs = compatiblePairs(obj, cd, res.regions, prm);
  if (res.pairs.empty()) {
    res.status = GraspSearchStatus::NoCompatiblePair;
    res.message = std::to_string(res.regions.size()) + " grasp regions but no compatible pair";
    return res;
  }
  RefineBuffers buf;
  buf.frame = qualityFrame(obj);
  const std::vector<std::size_t> refined = pairsToRefine(res, cd, prm, buf.frame);
  res.grasps.reserve(refined.size());
  for (std::size_t k : refined) res.grasps.push_back(refinePair(obj, res.pairs[k], res, cd, prm, buf));
  sortAndSelect(res);
  if (refined.size() < res.pairs.size())
    res.message += " (refined the " + std::to_string(refined.size()) + " of " +
                   std::to_string(res.pairs.size()) +
                   " compatible pairs that score best at their region centres)";
  return res;
}

GraspSearchResult searchGrasps(const ObjectDescription& obj, const GraspParams& params) {
  return GraspSearch(params).search(obj);
}

GraspSearchResult searchSelected(const PerceptionResult& perception, const GraspParams& params) {
  const ObjectDescription* obj = perception.selectedObject();
  if (!obj) {
    GraspSearchResult r;
    r.status = GraspSearchStatus::NoObject;
    r.message =
        "no object selected by perception" + (perception.message.empty() ? "" : ": " + perception.message);
    return r;
  }
  return GraspSearch(params).search(*obj);
}

}  // namespace gw

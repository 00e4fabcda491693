#include "grasp/grasp_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/cyclic_index.hpp"
#include "common/geometry.hpp"
#include "grasp/grasp_regions.hpp"
#include "grasp/pair_refinement.hpp"

namespace gw {
namespace {

/// Per-contour data prepared once per search.
struct ContourData {
  const Contour* contour = nullptr;
  int k = 1;
  double spacing = 1;
  std::vector<cv::Point2d> normal;
  std::vector<int> sign;
};

/// Geometry of a region kept for the pair tests.
struct RegionGeom {
  cv::Point2d center_px;
  double radius_px = 0;   // max distance from center_px to a region point
  double spread_deg = 0;  // max angle between a point's normal and the region's mean normal
};

/// Step 1: curvature, normals and grasp regions on every contour (into res).
/// cd's vectors are reused from the last search (sized again, not reallocated).
void findRegions(const ObjectDescription& obj, const GraspParams& prm, GraspSearchResult& res,
                 std::vector<ContourData>& cd) {
  const std::size_t nc = obj.contours.size();
  cd.resize(nc);
  for (ContourData& d : cd) d.contour = nullptr;
  for (std::size_t c = 0; c < nc; ++c) {
    const Contour& ct = obj.contours[c];
    if ((c > 0 && !prm.use_holes) || ct.points.size() < kMinSearchContourPoints) continue;
    ContourData& d = cd[c];
    d.contour = &ct;
    d.spacing = std::max(1e-9, meanPointSpacing(ct.points));
    d.k = kFromFingerWidth(prm.finger_width_px, d.spacing, ct.points.size());
    res.k_points[c] = d.k;
    contourGeometry(ct.points, d.k, prm.curvature_function, &res.curvature_deg[c], &d.normal,
                    prm.region_accumulation == RegionAccumulation::Bending ? &d.sign : nullptr);
    // The image frame is not an object edge: points on it never enter a grasp region.
    const std::vector<double>* region_curv = &res.curvature_deg[c];
    std::vector<double> masked;  // a copy only when some points lie on the image frame
    if (ct.on_image_border.size() == region_curv->size()) {
      masked = *region_curv;
      for (std::size_t i = 0; i < masked.size(); ++i)
        if (ct.on_image_border[i]) masked[i] = -1;
      region_curv = &masked;
    }
    auto regs =
        regionsFromCurvature(static_cast<int>(c), *region_curv, d.normal, d.sign, d.spacing, d.k, prm);
    res.regions.insert(res.regions.end(), regs.begin(), regs.end());
  }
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
  auto span = [&](int from, int to) {  // contiguous: no index wrap per point
    for (int i = from; i < to; ++i) {
      const double v = e.dot(pts[static_cast<std::size_t>(i)]);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  };
  const int first = wrapIndex(r.first, n), count = std::min(std::max(0, r.count), n);
  span(first, std::min(n, first + count));
  span(0, first + count - n);
  return {lo, hi};
}

/// Test (b) of compatiblePairs: the gap between the projections of the regions' points on e,
/// max(lo_a, lo_b) - min(hi_a, hi_b), is at most bridge_px. Decided from the centres first
/// (a centre is a region point, so lo <= e . centre <= hi: the gap is at most
/// |e . (centre_a - centre_b)|; and every point is within the radius of its centre, so
/// lo >= e . centre - radius, hi <= e . centre + radius, |e| = 1 up to rounding, hence the
/// 1e-6 px slack), the points' projections only when these do not settle it.
bool confronted(const ObjectDescription& obj, const GraspRegion& ra, const GraspRegion& rb,
                const RegionGeom& ga, const RegionGeom& gb, cv::Point2d e, double bridge_px) {
  const auto& pa = obj.contours[static_cast<std::size_t>(ra.contour)].points;
  const auto& pb = obj.contours[static_cast<std::size_t>(rb.contour)].points;
  const double ca = e.dot(pa[static_cast<std::size_t>(ra.center)]);
  const double cb = e.dot(pb[static_cast<std::size_t>(rb.center)]);
  if (std::max(ca, cb) - std::min(ca, cb) <= bridge_px) return true;
  constexpr double kSlackPx = 1e-6;
  const double lo_gap =
      std::max(ca - ga.radius_px, cb - gb.radius_px) - std::min(ca + ga.radius_px, cb + gb.radius_px);
  if (lo_gap > bridge_px + kSlackPx) return false;
  const auto [la, ha] = projection(obj, ra, e);
  const auto [lb, hb] = projection(obj, rb, e);
  return !(std::max(la, lb) - std::min(ha, hb) > bridge_px);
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
      const double skew_deg = prm.beta_deg + 0.5 * dev_deg + std::min(geom[a].spread_deg, geom[b].spread_deg);
      const double bridge_px =
          std::min(dist + reach, prm.max_opening_px) * std::sin(std::min(90.0, skew_deg) / kRadToDeg);
      if (!confronted(obj, ra, rb, geom[a], geom[b], e, bridge_px)) continue;
      pairs.push_back(
          {static_cast<int>(a), static_cast<int>(b), sa < 0 ? GraspType::Squeezing : GraspType::Expansion});
    }
  }
  return pairs;
}

/// Step 5: sort (stable first, then fewer failures, then quality, then not pruned) and select.
void sortAndSelect(GraspSearchResult& res) {
  std::stable_sort(res.grasps.begin(), res.grasps.end(), [](const Grasp& x, const Grasp& y) {
    if (x.eval.failed_count != y.eval.failed_count) return x.eval.failed_count < y.eval.failed_count;
    if (x.eval.quality != y.eval.quality) return x.eval.quality < y.eval.quality;
    return !x.refinement.pruned && y.refinement.pruned;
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
  if (obj.external().points.size() < kMinSearchContourPoints) {
    res.status = GraspSearchStatus::ContourTooSmall;
    res.message = "external contour has " + std::to_string(obj.external().points.size()) + " points (needs " +
                  std::to_string(kMinSearchContourPoints) + ")";
    return res;
  }
  thread_local std::vector<ContourData> cd;  // its normals' buffers reused
  findRegions(obj, prm, res, cd);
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
  std::vector<detail::ContourMeasuresView> views(nc);
  for (std::size_t c = 0; c < nc; ++c)
    if (cd[c].contour)
      views[c] = {&cd[c].contour->points, &cd[c].normal, &res.curvature_deg[c],
                  cd[c].spacing,          prm.alpha_deg, prm.quality_weight_jaw != 0};
  res.grasps = detail::refinePairs(obj, res, views, prm);
  sortAndSelect(res);
  const auto pruned =
      std::count_if(res.grasps.begin(), res.grasps.end(), [](const Grasp& g) { return g.refinement.pruned; });
  if (pruned > 0)
    res.message += " (" + std::to_string(pruned) + " of " + std::to_string(res.pairs.size()) +
                   " compatible pairs pruned by bound)";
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

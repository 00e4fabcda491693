#pragma once
// Grasp search, algorithm 5.1 of the thesis (5.2.7).
//
//  1. Grasp regions (thesis 5.2.7): the curvature function alpha_i (deg, 180 =
//     flat) is computed on every contour (external and, if use_holes, the
//     holes). Consecutive points with alpha_i >= alpha_deg form a region. While
//     points are added an accumulated quantity grows; when it reaches its limit
//     the region is closed and the next point starts a new one:
//       Bending (default): |sum_i s_i (180 - alpha_i)| / g >= region_bending_limit_deg,
//         s_i = turnSigns() (+1 convex, -1 concave), g = bendingGain() (so the
//         sum estimates the real turning angle of the region, deg). Signed, so
//         that pixel noise on a straight side cancels out: a straight side
//         stays one region while a circle is cut into arcs (fig. 5.4);
//       Excess (literal thesis 5.2.7, step 1): sum(alpha_i - alpha) >= region_excess_limit_deg.
//     The limit closes a region only once it is min_region_length_px long, a shorter
//     tail joins the region before it, shorter runs are dropped. Points on the image border
//     (Contour::on_image_border: the image frame, not an object edge) are never in a region.
//  2. Compatible pairs (thesis 5.2.7, step 2), over all pairs of regions of all contours.
//     With s_a, s_b the regions' normal spreads (largest angle between a point's
//     normal and the region's mean normal n_a, deg) -- so that a curved region whose
//     mean normal is off but which holds a point facing the other region is kept
//     (such pairs were most of the misses against the exhaustive optimum):
//     (a) normals opposite within pi +- (2 beta + s_a + s_b): the angle dev between
//         n_a and -n_b is <= 2 beta + s_a + s_b (the thesis's pi +- 2 beta when both
//         regions are straight);
//     (b) confronted: with d = normalized(n_a - n_b) and e = d rotated by 90 deg,
//         the projections of both regions on e overlap, or their gap is at most
//         L sin(beta + dev / 2 + min(s_a, s_b)), L = min(centre distance + both
//         radii, max_opening_px): what a grasp line at most beta off a point
//         normal can bridge (each region projected along its normal meets the other);
//     (c) type from the outward normals and the gap g = centre_b - centre_a:
//         squeezing if n_a . g < 0 (normals point away from each other: the
//         object lies between), expansion if n_a . g > 0 (the gap is free space).
//     Pairs whose opening is out of [min_opening_px, max_opening_px] for every
//     point pair are pruned with a bounding-distance test.
//  3. Refinement (thesis 5.2.7, step 2), exact: the thesis checks a neighbourhood of the region
//     centres; here every point pair of every compatible pair is covered by a branch and
//     bound (pair_refinement.hpp, bounds in pair_bound.hpp): pairs visited best lower
//     bound first, ranges of points split recursively, a range pair pruned when its bound
//     cannot beat the best grasp found. The selection is the best point pair (fewest failed
//     criteria, then lowest quality) of all compatible pairs -- what exhaustive_refinement
//     (every point pair scored, no bound) selects. Each compatible pair keeps one candidate,
//     with Grasp::refinement saying whether it was pruned and by which bound.
//  4-5. Global evaluation, sort (stable grasps first, then fewer failures, then
//     quality), select the best stable grasp (thesis 5.2.7).
#include "grasp/grasp.hpp"
#include "perception/perception.hpp"

namespace gw {

/// Contours with fewer points are not searched (too few for the curvature's k-vectors and the
/// regions of algorithm 5.1); the quality map skips them the same way.
inline constexpr std::size_t kMinSearchContourPoints = 8;

class GraspSearch {
 public:
  explicit GraspSearch(GraspParams params = {}) : params_(params) {}
  const GraspParams& params() const { return params_; }
  void setParams(const GraspParams& p) { params_ = p; }

  /// Runs algorithm 5.1 on `obj`. Never throws for degenerate input: the
  /// result's status explains why no grasp was selected.
  GraspSearchResult search(const ObjectDescription& obj) const;

 private:
  GraspParams params_;
};

/// Convenience: GraspSearch(params).search(obj).
GraspSearchResult searchGrasps(const ObjectDescription& obj, const GraspParams& params = {});
/// Search on the selected object of a perception result (status NoObject when none).
GraspSearchResult searchSelected(const PerceptionResult& perception, const GraspParams& params);

/// Step 1 alone on one contour (used by the search and by tests):
/// regions of `curvature_deg` (index-aligned with contour.points).
std::vector<GraspRegion> extractRegions(const Contour& contour, int contour_index,
                                        const std::vector<double>& curvature_deg,
                                        const std::vector<cv::Point2d>& normals, const GraspParams& params);

}  // namespace gw

#include "grasp/grasp_regions.hpp"

#include <cmath>

#include "common/cyclic_index.hpp"
#include "common/geometry.hpp"
#include "grasp/curvature.hpp"
#include "grasp/grasp_search.hpp"

namespace gw {

std::vector<GraspRegion> regionsFromCurvature(int contour_index, const std::vector<double>& curv,
                                              const std::vector<cv::Point2d>& nrm,
                                              const std::vector<int>& sign, double spacing, int k,
                                              const GraspParams& prm) {
  std::vector<GraspRegion> out;
  const int n = static_cast<int>(curv.size());
  if (n < 3 || static_cast<int>(nrm.size()) != n) return out;
  const bool bending = prm.region_accumulation == RegionAccumulation::Bending;
  if (bending && static_cast<int>(sign.size()) != n) return out;
  const double limit = bending ? prm.region_bending_limit_deg : prm.region_excess_limit_deg;
  const double inv_gain = 1.0 / bendingGain(prm.curvature_function, k);
  double acc = 0;
  // Start right after a non-flat point so that no region is cut by the index origin.
  int start = 0;
  for (int i = 0; i < n; ++i)
    if (curv[static_cast<std::size_t>(i)] < prm.alpha_deg) {
      start = i + 1;
      break;
    }
  GraspRegion cur;
  bool open = false, continues = false;  // continues: cur goes on from the region closed by the limit
  auto finish = [&](GraspRegion& r) {
    cv::Point2d ns(0, 0);
    for (int o = 0; o < r.count; ++o) ns += nrm[static_cast<std::size_t>(wrapIndex(r.first + o, n))];
    r.normal = unit(ns);
    r.center = wrapIndex(r.first + (r.count - 1) / 2, n);
  };
  auto longEnough = [&](const GraspRegion& r) {
    return r.count >= 1 && r.count * spacing >= prm.min_region_length_px;
  };
  auto close = [&] {
    if (!open) return;
    open = false;
    if (!longEnough(cur)) {
      // The short tail of a run cut by the limit joins the region before it (every point of
      // a long enough run can hold a finger); a whole run this short is dropped (thesis 5.2.7, step 1).
      if (continues && !out.empty()) {
        GraspRegion& prev = out.back();
        prev.last = cur.last;
        prev.count += cur.count;
        prev.accumulated_curvature += cur.accumulated_curvature;
        finish(prev);
      }
      return;
    }
    finish(cur);
    out.push_back(cur);
  };
  for (int s = 0; s < n; ++s) {
    const int i = wrapIndex(start + s, n);
    const double a = curv[static_cast<std::size_t>(i)];
    if (a < prm.alpha_deg) {
      close();
      continues = false;
      continue;
    }
    if (!open) {
      acc = 0;
      cur = GraspRegion{};
      cur.contour = contour_index;
      cur.first = i;
      open = true;
    }
    cur.last = i;
    ++cur.count;
    acc += bending ? sign[static_cast<std::size_t>(i)] * (180.0 - a) * inv_gain : a - prm.alpha_deg;
    cur.accumulated_curvature = std::abs(acc);
    if (cur.accumulated_curvature >= limit && longEnough(cur)) {
      close();
      continues = true;
    }
  }
  close();
  return out;
}

std::vector<GraspRegion> extractRegions(const Contour& contour, int contour_index,
                                        const std::vector<double>& curv, const std::vector<cv::Point2d>& nrm,
                                        const GraspParams& prm) {
  const double spacing = std::max(1e-9, meanPointSpacing(contour.points));
  const int k = kFromFingerWidth(prm.finger_width_px, spacing, contour.points.size());
  std::vector<int> sign;
  if (prm.region_accumulation == RegionAccumulation::Bending) sign = turnSigns(contour.points, k);
  if (curv.size() != contour.points.size()) return {};
  return regionsFromCurvature(contour_index, curv, nrm, sign, spacing, k, prm);
}

}  // namespace gw

#include "grasp/grasp_regions.hpp"

#include <cmath>

#include "common/cyclic_index.hpp"
#include "common/geometry.hpp"
#include "grasp/curvature.hpp"
#include "grasp/grasp_search.hpp"

namespace gw {

namespace {

/// Where accumulateRun stopped.
struct RunStep {
  int s = 0, count = 0, last = -1;  ///< next step, the region's points, its last index (-1: none added)
  double acc = 0;                   ///< the accumulated (signed) curvature
  bool limit_hit = false;
};

/// regionsFromCurvature's inner loop: adds the flat points from step s (index start + s,
/// wrapped) to the open region until a point that is not flat or the limit. Not inlined:
/// its running values stay in registers (in the caller, live across its calls, they spill).
[[gnu::noinline]] RunStep accumulateRun(const double* curv, const int* sign, int n, int start, int s,
                                        int count, double acc, double alpha_deg, double inv_gain,
                                        double limit, double spacing, double min_length_px) {
  RunStep r;
  for (; s < n; ++s) {
    const int i = start + s >= n ? start + s - n : start + s;  // wrapIndex(start + s, n)
    const double a = curv[i];
    if (a < alpha_deg) break;
    r.last = i;
    ++count;
    acc += sign ? sign[i] * (180.0 - a) * inv_gain : a - alpha_deg;
    if (std::abs(acc) >= limit && count >= 1 && count * spacing >= min_length_px) {
      r.limit_hit = true;
      ++s;
      break;
    }
  }
  r.s = s, r.count = count, r.acc = acc;
  return r;
}

}  // namespace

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
  for (int s = 0; s < n;) {
    const int i = start + s >= n ? start + s - n : start + s;  // wrapIndex(start + s, n)
    if (curv[static_cast<std::size_t>(i)] < prm.alpha_deg) {
      close();
      continues = false;
      ++s;
      continue;
    }
    if (!open) {
      acc = 0;
      cur = GraspRegion{};
      cur.contour = contour_index;
      cur.first = i;
      open = true;
    }
    const RunStep st = accumulateRun(curv.data(), bending ? sign.data() : nullptr, n, start, s, cur.count,
                                     acc, prm.alpha_deg, inv_gain, limit, spacing, prm.min_region_length_px);
    s = st.s, acc = st.acc;
    cur.count = st.count, cur.accumulated_curvature = std::abs(st.acc);
    if (st.last >= 0) cur.last = st.last;
    if (st.limit_hit) {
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

#pragma once
// The quality map coloured by grasp success: the robust success (execution/
// robust_success.hpp: P(holds) under seeded perturbations of the grasp, mu and the
// object's pose) of the quality map's pairs (grasp/quality_map.hpp), so a teacher
// sees where the thesis quality and the mechanics agree.
//
// Pair (a, b) of map samples is executed as a searched grasp would be
// (executionGraspOf: centre (p_a + p_b)/2, closing direction p_a -> p_b, pre-grasp
// opening |p_a p_b| + 2 clearance_px clamped to the stroke) with the gripper of the
// grasp parameters and mu = frictionFor(friction_mu, beta_deg). Robust success costs
// N simulations per pair, so it is computed on a coarser grid: every `stride`-th map
// sample (stride = ceil(map rows / max_rows)); a map cell takes the value of the grid
// cell holding it. (a, b) and (b, a) are the same grasp turned by 180 deg: the grid is
// computed for a < b and mirrored. Every pair uses the same seed (reproducible).
#include <atomic>
#include <functional>
#include <vector>

#include "execution/execution.hpp"
#include "grasp/quality_map.hpp"

namespace gw {

struct SuccessMapOptions {
  int max_rows = 32;  ///< grid rows (= columns) at most
  int samples = 8;    ///< Monte-Carlo samples per pair when ExecutionParams::samples is 0
};

struct SuccessMap {
  int stride = 1;         ///< one grid row every `stride` map samples
  int samples = 0;        ///< Monte-Carlo samples per pair
  int map_samples = 0;    ///< rows (= columns) of the quality map it covers
  std::vector<int> rows;  ///< grid row -> map sample index
  cv::Mat1f probability;  ///< grid rows x rows, P(holds) in [0, 1], NaN on the diagonal
  bool complete = false;  ///< false when cancelled part way (the rest is NaN)
  /// P(holds) of map cell (r, c) (map sample indices): its grid cell's value; NaN off the grid.
  float at(int r, int c) const;
};

/// Robust success of the map's pairs of `obj` (the object the map was computed on).
/// `cancel` (optional) stops between pairs; `progress(done, total)` after each grid row.
SuccessMap computeSuccessMap(const QualityMap& map, const ObjectDescription& obj, const GraspParams& grasp,
                             const ExecutionParams& exec, const SuccessMapOptions& options = {},
                             const std::atomic<bool>* cancel = nullptr,
                             const std::function<void(int, int)>& progress = {});

}  // namespace gw

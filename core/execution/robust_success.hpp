#pragma once
// Robust success of a grasp: the probability that it `holds` under random
// perturbations (as Dex-Net's robust quality, here with the analytic simulator
// of execution.hpp): grasp centre ~ N(c, sigma_center_px^2) per axis, angle ~
// N(a, sigma_angle_deg^2), mu ~ max(0, N(mu, sigma_mu^2)), object pose:
// rotation ~ N(0, sigma_pose_deg^2) about its centroid, translation ~
// N(0, sigma_pose_px^2) per axis. Draws from one std::mt19937_64 seeded with
// `seed`, in a fixed order: the same seed gives the same answer.
#include <array>
#include <atomic>
#include <cstdint>

#include "execution/execution.hpp"

namespace gw {

struct RobustSuccess {
  int samples = 0;
  int holds = 0;
  double probability = 0;           ///< holds / samples (0 for 0 samples)
  std::array<int, 4> by_outcome{};  ///< count per ExecutionOutcome, in enum order
};

/// params.samples draws (0: an empty result); params.mu must be resolved (>= 0).
/// `cancel` (optional): once true, no further sample is drawn; `samples` then counts the
/// draws made and `probability` is over them (a run stopped before its first draw is empty).
RobustSuccess robustSuccess(const ExecutionObject& obj, const ExecutionGrasp& g,
                            const GripperProfile& gripper, const ExecutionParams& params,
                            const std::atomic<bool>* cancel = nullptr);

}  // namespace gw

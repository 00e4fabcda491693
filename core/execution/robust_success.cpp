#include "execution/robust_success.hpp"

#include <random>

#include "common/error.hpp"
#include "execution/resistance.hpp"

namespace gw {

RobustSuccess robustSuccess(const ExecutionObject& obj, const ExecutionGrasp& g,
                            const GripperProfile& gripper, const ExecutionParams& params,
                            const std::atomic<bool>* cancel) {
  RobustSuccess r;
  if (params.samples <= 0) return r;
  if (!(params.mu >= 0)) throw ParameterError("robust success: mu must be resolved to >= 0 (frictionFor)");
  std::mt19937_64 rng(static_cast<std::uint64_t>(params.seed));
  std::normal_distribution<double> n01(0.0, 1.0);
  const cv::Point2d pivot = materialCentroid(obj);
  ExecutionParams p = params;
  p.record_trace = false;
  ExecutionObject moved;
  moved.contours.resize(obj.contours.size());
  int drawn = 0;
  for (; drawn < params.samples; ++drawn) {
    if (cancel && *cancel) break;
    ExecutionGrasp q = g;
    q.center_px.x += params.sigma_center_px * n01(rng);
    q.center_px.y += params.sigma_center_px * n01(rng);
    q.angle_deg += params.sigma_angle_deg * n01(rng);
    p.mu = std::max(0.0, params.mu + params.sigma_mu * n01(rng));
    ObjectPose pose;
    pose.pivot_px = pivot;
    pose.rotation_deg = params.sigma_pose_deg * n01(rng);
    pose.translation_px.x = params.sigma_pose_px * n01(rng);
    pose.translation_px.y = params.sigma_pose_px * n01(rng);
    for (std::size_t c = 0; c < obj.contours.size(); ++c) {
      moved.contours[c].resize(obj.contours[c].size());
      for (std::size_t i = 0; i < obj.contours[c].size(); ++i)
        moved.contours[c][i] = pose.apply(obj.contours[c][i]);
    }
    const ExecutionResult e = simulateExecution(moved, q, gripper, p);
    ++r.by_outcome[static_cast<std::size_t>(e.outcome)];
    if (e.outcome == ExecutionOutcome::Holds) ++r.holds;
  }
  r.samples = drawn;
  r.probability = drawn > 0 ? static_cast<double>(r.holds) / drawn : 0.0;
  return r;
}

}  // namespace gw

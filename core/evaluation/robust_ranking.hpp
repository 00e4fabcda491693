#pragma once
// The `mechanics` quality preset's ranking (grasp_quality.hpp): the search
// ranks its candidates by the cheap quality (the default preset's: alpha,
// beta, gamma and the gripper terms, grasp_quality.hpp); the first K squeezing
// candidates are then simulated
// (execution/robust_success.hpp: the probability of `holds` under seeded
// perturbations of centre, angle, friction and pose) and reordered by that
// probability, ties by the search's order. Stable candidates stay before
// unstable ones (the search's invariant: `selected` is the first stable one).
// Deterministic for a seed: every candidate draws from its own generator
// seeded with the same `robust_seed`.
#include <vector>

#include "common/parameters.hpp"
#include "execution/execution.hpp"
#include "execution/robust_success.hpp"
#include "grasp/grasp.hpp"

namespace gw {

/// Parameters of the re-ranking (group "mechanics").
struct RobustRankingParams {
  int candidates = 10;  ///< K: the first K squeezing candidates of the cheap quality are simulated
  int samples = 32;     ///< Monte-Carlo samples per candidate

  static std::vector<ParamSpec> specs();
  static RobustRankingParams fromParameters(const ParameterSet& p);
  void toParameters(ParameterSet& p) const;
};

/// Robust success of each grasp of `result` after the re-ranking, index-aligned
/// with result.grasps; probability -1 for a grasp that was not simulated.
struct RobustRanking {
  std::vector<RobustSuccess> success;
  std::vector<double> probability;
};

/// Reorders result.grasps (and `selected`) as described above when
/// grasp.quality_preset is Mechanics; otherwise returns an empty ranking and
/// leaves `result` unchanged. exec.samples is replaced by ranking.samples;
/// mu = frictionFor(exec, grasp.beta_deg).
RobustRanking rankByRobustSuccess(GraspSearchResult& result, const ObjectDescription& obj,
                                  const GraspParams& grasp, const ExecutionParams& exec,
                                  const RobustRankingParams& ranking);

}  // namespace gw

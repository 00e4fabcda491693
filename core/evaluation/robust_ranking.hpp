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
// A probability estimated from N draws is known to +- sqrt(p (1 - p) / N)
// (binomial standard error): with N = 32, 31/32 and 32/32 holds are the same
// grasp. Candidates within `tie_z` standard errors of the best are therefore
// tied and keep the cheap order (robustTier below); only the clearly less
// robust ones are moved back, by their probability.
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
  /// z: a candidate whose robust success p_i is within z binomial standard errors
  /// of the best p* (two-proportion test, p* - p_i <= z sqrt(2 pbar (1 - pbar) / N),
  /// pbar = (p* + p_i) / 2, N = samples) ties with it and keeps the cheap order;
  /// 0 = order by the estimated probability alone.
  double tie_z = 2;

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

/// 0 when probability p (of `samples` draws) ties with the best p_best by the
/// test of RobustRankingParams::tie_z, 1 when it is clearly lower, 2 when it was
/// not simulated (p < 0).
int robustTier(double p, double p_best, int samples, double tie_z);

/// Reorders result.grasps (and `selected`) as described above when
/// grasp.quality_preset is Mechanics; otherwise returns an empty ranking and
/// leaves `result` unchanged. exec.samples is replaced by ranking.samples;
/// mu = frictionFor(exec, grasp.beta_deg).
RobustRanking rankByRobustSuccess(GraspSearchResult& result, const ObjectDescription& obj,
                                  const GraspParams& grasp, const ExecutionParams& exec,
                                  const RobustRankingParams& ranking);

}  // namespace gw

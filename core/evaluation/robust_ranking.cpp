#include "evaluation/robust_ranking.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/param_table.hpp"
#include "execution/grasp_execution.hpp"

namespace gw {

namespace {
const ParamTable<RobustRankingParams>& table() {
  using F = ParamFields<RobustRankingParams>;
  using P = RobustRankingParams;
  static const ParamTable<RobustRankingParams> t(
      "mechanics",
      {
          F::integer(
              "mechanics_candidates", &P::candidates, 1, 100000, "",
              "mechanics preset: the first K squeezing candidates of the default quality are simulated "
              "and reordered by robust success"),
          F::integer("mechanics_samples", &P::samples, 1, 100000, "",
                     "mechanics preset: Monte-Carlo samples of robust success per candidate"),
          F::real("mechanics_tie_z", &P::tie_z, 0, 10, "",
                  "mechanics preset: robust successes within z binomial standard errors of the best tie "
                  "and keep the default quality's order (0: order by the probability alone)"),
      });
  return t;
}
}  // namespace

std::vector<ParamSpec> RobustRankingParams::specs() { return table().specs(); }
RobustRankingParams RobustRankingParams::fromParameters(const ParameterSet& p) {
  return table().fromParameters(p);
}
void RobustRankingParams::toParameters(ParameterSet& p) const { table().toParameters(*this, p); }

int robustTier(double p, double p_best, int samples, double tie_z) {
  if (p < 0) return 2;
  const double p_bar = 0.5 * (p + p_best);
  const double se = std::sqrt(2.0 * p_bar * (1.0 - p_bar) / std::max(1, samples));
  return p_best - p <= tie_z * se + 1e-12 ? 0 : 1;
}

RobustRanking rankByRobustSuccess(GraspSearchResult& result, const ObjectDescription& obj,
                                  const GraspParams& grasp, const ExecutionParams& exec,
                                  const RobustRankingParams& ranking) {
  RobustRanking out;
  if (grasp.quality_preset != QualityPreset::Mechanics) return out;
  const std::size_t n = result.grasps.size();
  ExecutionParams ep = exec;
  ep.samples = ranking.samples;
  ep.record_trace = false;
  ep.mu = frictionFor(exec, grasp.beta_deg);
  const ExecutionObject object = ExecutionObject::fromDescription(obj);
  const GripperProfile gripper = gripperOf(grasp);
  std::vector<RobustSuccess> success(n);
  std::vector<double> prob(n, -1.0);
  int simulated = 0;
  std::size_t last = 0;  // grasps [0, last) take part in the reordering
  for (std::size_t i = 0; i < n && simulated < ranking.candidates; ++i) {
    last = i + 1;
    if (result.grasps[i].type != GraspType::Squeezing) continue;
    success[i] = robustSuccess(object, executionGraspOf(result.grasps[i], grasp), gripper, ep);
    prob[i] = success[i].probability;
    ++simulated;
  }
  double best[2] = {-1.0, -1.0};  // best probability of the unstable [0] and stable [1] candidates
  for (std::size_t i = 0; i < last; ++i) {
    double& b = best[result.grasps[i].eval.stable() ? 1 : 0];
    b = std::max(b, prob[i]);
  }
  std::vector<int> tier(n, 2);
  for (std::size_t i = 0; i < last; ++i)
    tier[i] =
        robustTier(prob[i], best[result.grasps[i].eval.stable() ? 1 : 0], ranking.samples, ranking.tie_z);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(last),
                   [&](std::size_t a, std::size_t b) {
                     const bool sa = result.grasps[a].eval.stable(), sb = result.grasps[b].eval.stable();
                     if (sa != sb) return sa;
                     if (tier[a] != tier[b]) return tier[a] < tier[b];
                     return tier[a] == 1 && prob[a] > prob[b];
                   });
  std::vector<Grasp> grasps;
  grasps.reserve(n);
  for (std::size_t i : order) {
    grasps.push_back(std::move(result.grasps[i]));
    out.success.push_back(success[i]);
    out.probability.push_back(prob[i]);
  }
  result.grasps = std::move(grasps);
  if (result.selected >= 0) {
    result.selected = -1;
    for (std::size_t i = 0; i < n && result.selected < 0; ++i)
      if (result.grasps[i].eval.stable()) result.selected = static_cast<int>(i);
  }
  return out;
}

}  // namespace gw

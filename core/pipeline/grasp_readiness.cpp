#include "pipeline/grasp_readiness.hpp"

#include "common/param_table.hpp"
#include "execution/grasp_execution.hpp"
#include "polygon/polygon_baselines.hpp"

namespace gw {

namespace {
const ParamTable<ReadinessParams>& table() {
  using F = ParamFields<ReadinessParams>;
  static const ParamTable<ReadinessParams> t(
      "control",
      {F::boolean("converge_on_hold", &ReadinessParams::converge_on_hold,
                  "converge only on a grasp that passes every criterion and whose simulated "
                  "closing at the target points holds on the perceived left object; "
                  "otherwise keep moving and select another grasp (the first stable one "
                  "that holds)"),
       F::integer("hold_reselections", &ReadinessParams::max_reselections, 0, 1000, "",
                  "converge_on_hold: grasps a run may select anew waiting for one that "
                  "holds; then it converges on the grasp it has"),
       F::real("hold_polygon_tolerance_px", &ReadinessParams::polygon_tolerance_px, 0.0, 10.0, "px",
               "converge_on_hold: the closings are simulated on the Douglas-Peucker polygon of "
               "the perceived contours with this tolerance (0.5: half a pixel, the grid's "
               "quantisation; 0: the contours as sampled)")});
  return t;
}

ExecutionResult closing(const ExecutionObject& obj, const Grasp& jaws, const GraspParams& gp,
                        const ExecutionParams& exec) {
  ExecutionParams p = exec;
  p.mu = frictionFor(exec, gp.beta_deg);
  p.record_trace = false;
  p.samples = 0;
  return simulateExecution(obj, executionGraspOf(jaws, gp), gripperOf(gp), p);
}
}  // namespace

ExecutionObject readinessObject(const ObjectDescription& obj, double tolerance_px) {
  ExecutionObject o = ExecutionObject::fromDescription(obj);
  if (tolerance_px <= 0) return o;
  for (auto& ring : o.contours) {
    if (ring.size() < 4) continue;
    const PolygonApprox dp = douglasPeucker(ring, tolerance_px);
    if (dp.vertices.size() < 3) continue;
    std::vector<cv::Point2d> poly;
    poly.reserve(dp.vertices.size());
    for (int i : dp.vertices) poly.push_back(ring[static_cast<std::size_t>(i)]);
    ring = std::move(poly);
  }
  return o;
}

std::vector<ParamSpec> ReadinessParams::specs() { return table().specs(); }
ReadinessParams ReadinessParams::fromParameters(const ParameterSet& p) { return table().fromParameters(p); }

ExecutionResult closingAtTarget(const ObjectDescription& left_obj, const TargetResult& target,
                                const GraspParams& gp, const ExecutionParams& exec,
                                double polygon_tolerance_px) {
  if (!target.valid() || left_obj.empty()) {
    ExecutionResult x;
    x.message = left_obj.empty() ? "no object in the left image" : "no target grasp points";
    return x;
  }
  Grasp jaws;
  jaws.p1_px = target.target_px[0][0];
  jaws.p2_px = target.target_px[0][1];
  return closing(readinessObject(left_obj, polygon_tolerance_px), jaws, gp, exec);
}

int selectHoldingGrasp(GraspSearchResult& r, const ObjectDescription& obj, const GraspParams& gp,
                       const ExecutionParams& exec, double polygon_tolerance_px) {
  const ExecutionObject o = readinessObject(obj, polygon_tolerance_px);
  for (std::size_t i = 0; i < r.grasps.size(); ++i) {
    const Grasp& g = r.grasps[i];
    if (!g.eval.stable()) break;  // stable candidates come first (grasp_search.hpp)
    if (g.type != GraspType::Squeezing) continue;
    if (closing(o, g, gp, exec).outcome != ExecutionOutcome::Holds) continue;
    r.selected = static_cast<int>(i);
    return r.selected;
  }
  return -1;
}

std::string notReadyNote(const ExecutionResult& x) {
  const std::string why =
      x.outcome == ExecutionOutcome::Blocked && !x.blocked_by.empty() ? x.blocked_by : x.message;
  return std::string("at the target, not converged: the simulated closing there ends ") + name(x.outcome) +
         " (" + why + ")";
}

}  // namespace gw

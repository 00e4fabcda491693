#include "pipeline/loop_execution.hpp"

#include <cmath>
#include <cstdio>

#include "common/param_table.hpp"
#include "execution/grasp_execution.hpp"
#include "grasp/grasp.hpp"
#include "perception/perception.hpp"

namespace gw {

namespace {
const ParamTable<LoopExecutionParams>& loopExecutionTable() {
  using F = ParamFields<LoopExecutionParams>;
  static const ParamTable<LoopExecutionParams> t(
      "execution", {F::boolean("servo_execute", &LoopExecutionParams::execute,
                               "when the servo converges on a simulated scene, close the gripper: the "
                               "object is squeezed in the scene and the run ends with the outcome")});
  return t;
}

LoopExecution missed(LoopExecution e, const std::string& why) {
  e.result.outcome = ExecutionOutcome::Misses;
  e.result.message = why;
  return e;
}

/// Even-odd: `p` inside an odd number of the rings.
bool inside(const std::vector<Ring2d>& rings, cv::Point2d p) {
  bool in = false;
  for (const Ring2d& r : rings)
    for (std::size_t i = 0, j = r.size() - 1; i < r.size(); j = i++)
      if ((r[i].y > p.y) != (r[j].y > p.y) &&
          p.x < (r[j].x - r[i].x) * (p.y - r[i].y) / (r[j].y - r[i].y) + r[i].x)
        in = !in;
  return in;
}

/// The object the jaws close on: the first object (not a distractor) whose left-image
/// projection holds the jaws' centre, else the scene's object to grasp; size() if none.
std::size_t graspedIndex(const SimulatedWorld& world, cv::Point2d center_px) {
  const Scene& scene = world.scene();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].role == ObjectRole::Distractor) continue;
    const auto rings = world.projectedObject(CameraSide::Left, i);
    if (rings && inside(*rings, center_px)) return i;
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (&scene.objects[i] == scene.target()) return i;
  return scene.objects.size();
}
}  // namespace

std::vector<ParamSpec> LoopExecutionParams::specs() { return loopExecutionTable().specs(); }
LoopExecutionParams LoopExecutionParams::fromParameters(const ParameterSet& p) {
  return loopExecutionTable().fromParameters(p);
}
void LoopExecutionParams::toParameters(ParameterSet& p) const { loopExecutionTable().toParameters(*this, p); }

LoopExecution executeInWorld(SimulatedWorld& world, const FrameResult& converged,
                             const ParameterSet& params) {
  world.robot().stop();
  LoopExecution e;
  e.converged_frame = converged.frame_index;
  if (!converged.target_ran || !converged.target.valid())
    return missed(e, "no target grasp points: the jaws' position is unknown");
  const GraspParams gp = GraspParams::fromParameters(params);
  ExecutionParams ep = ExecutionParams::fromParameters(params);
  ep.mu = frictionFor(ep, gp.beta_deg);
  Grasp jaws;
  jaws.p1_px = converged.target.target_px[0][0];
  jaws.p2_px = converged.target.target_px[0][1];
  e.grasp = executionGraspOf(jaws, gp);
  const std::size_t idx = graspedIndex(world, e.grasp.center_px);
  if (idx >= world.scene().objects.size()) return missed(e, "the scene has no object to grasp");
  const std::optional<std::vector<Ring2d>> rings = world.projectedObject(CameraSide::Left, idx);
  if (!rings) return missed(e, "the object is not in front of the left camera");
  e.result = simulateExecution(ExecutionObject{*rings}, e.grasp, gripperOf(gp), ep);
  const PlanarObject before = world.scene().objects[idx];
  const Eigen::Isometry3d wMc = world.renderer().cameraPose(CameraSide::Left, world.robot().pose());
  const ObjectPose pose = e.result.pose;
  if (pose.rotation_deg == 0 && pose.translation_px == cv::Point2d(0, 0)) {  // not moved (blocked, misses)
    world.robot().stop();
    return e;
  }
  const std::optional<Placement> after = placementAfterImageMotion(
      before, wMc, world.scene().calibration.left, [&](cv::Point2d p) { return pose.apply(p); });
  if (after) {
    world.placeObject(idx, *after);
    double dyaw = (after->yaw_rad - before.yaw_rad) * 180 / M_PI;
    while (dyaw > 180) dyaw -= 360;
    while (dyaw <= -180) dyaw += 360;
    e.rotation_deg = dyaw;
    e.translation_m = std::hypot(after->x_m - before.x_m, after->y_m - before.y_m);
  }
  world.robot().stop();
  return e;
}

std::shared_ptr<FrameResult> executionFrame(const FrameResult& converged, const StereoFrame& after,
                                            const LoopExecution& execution, const ParameterSet& params) {
  auto r = std::make_shared<FrameResult>(converged);
  r->frame_index = after.index;
  r->time_s = after.time_s;
  r->reprocessed = false;
  r->parameters = std::make_shared<const ParameterSet>(params);
  r->left_gray = after.left;
  r->right_gray = after.right;
  r->left_colour = cv::Mat();
  const PerceptionParams pp = PerceptionParams::fromParameters(params);
  r->left_perception = perceive(after.left, pp);
  r->right_perception = after.stereo() ? perceive(after.right, pp) : PerceptionResult{};
  r->search_ran = false;
  r->control.velocity.setZero();
  r->control.velocity_unsaturated.setZero();
  if (after.wMe_truth) r->robot.wMe = *after.wMe_truth;
  r->execution = execution;
  r->timings = StageTimings{};
  r->messages = {"execution: " + executionSummary(execution)};
  return r;
}

std::string executionSummary(const LoopExecution& e) {
  const ExecutionResult& x = e.result;
  const std::string outcome = name(x.outcome);
  if (x.outcome == ExecutionOutcome::Blocked)
    return outcome + ": " + (x.blocked_by.empty() ? x.message : x.blocked_by);
  if (x.outcome == ExecutionOutcome::Misses) return outcome + ": " + x.message;
  char buf[160];
  std::snprintf(buf, sizeof buf, " (epsilon %.3g, turned %.3g deg, moved %.3g mm, mu %.3g)", x.epsilon,
                e.rotation_deg, e.translation_m * 1000, x.mu);
  return outcome + buf + (x.outcome == ExecutionOutcome::Slips ? ": " + x.message : std::string());
}

}  // namespace gw

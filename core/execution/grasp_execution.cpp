#include "execution/grasp_execution.hpp"

#include <algorithm>
#include <cmath>

#include "common/geometry.hpp"
#include "execution/jaw_strip.hpp"
#include "grasp/grasp_rectangle.hpp"

namespace gw {

ExecutionGrasp executionGraspOf(const Grasp& g, const GraspParams& params) {
  const GraspRectangle r = graspRectangle(g.p1_px, g.p2_px, params.clearance_px, params.finger_width_px,
                                          params.min_opening_px, params.max_opening_px);
  return {r.center_px, r.angle_deg, r.opening_px};
}

double preGraspOpening(const ExecutionObject& obj, cv::Point2d center_px, double angle_deg,
                       const GraspParams& params) {
  const JawFrame f = jawFrame(center_px, angle_deg, params.finger_width_px);
  const StripExtent x = stripExtent(obj.contours, f, -1e12, 1e12);
  if (!x.any) return params.max_opening_px;
  const double contact = 2.0 * std::max(std::abs(x.t_min), std::abs(x.t_max));
  return std::clamp(contact + 2.0 * params.clearance_px, params.min_opening_px, params.max_opening_px);
}

GraspExecution executeGrasp(const ObjectDescription& obj, const ExecutionGrasp& g,
                            const GraspParams& grasp_params, const ExecutionParams& exec,
                            const std::atomic<bool>* cancel) {
  GraspExecution out;
  out.grasp = g;
  const ExecutionObject o = ExecutionObject::fromDescription(obj);
  const GripperProfile gripper = gripperOf(grasp_params);
  ExecutionParams p = exec;
  p.mu = frictionFor(exec, grasp_params.beta_deg);
  out.result = simulateExecution(o, g, gripper, p);
  if (p.samples > 0) out.robust = robustSuccess(o, g, gripper, p, cancel);
  return out;
}

}  // namespace gw

#pragma once
// One call from a searched grasp (or a grasp given by centre and angle) to its
// simulated execution, epsilon and robust success: what `grasp-cli execute` and
// the workbench's Execution view run.
#include <optional>

#include "execution/execution.hpp"
#include "execution/robust_success.hpp"
#include "grasp/grasp.hpp"

namespace gw {

/// The execution grasp of a searched grasp: centre (p1 + p2) / 2, angle from p1
/// to p2, opening = the pre-grasp opening of its rectangle (grasp_rectangle.hpp:
/// |p1 p2| + 2 clearance_px, clamped to the stroke).
ExecutionGrasp executionGraspOf(const Grasp& g, const GraspParams& params);

/// The pre-grasp opening for a grasp given by centre and angle only: the
/// distance between the first touches of the two jaws' strips (the object's
/// extent along the grasp line within the pads) + 2 clearance_px, clamped to the
/// stroke; max_opening_px when nothing lies in the strip.
double preGraspOpening(const ExecutionObject& obj, cv::Point2d center_px, double angle_deg,
                       const GraspParams& params);

struct GraspExecution {
  ExecutionGrasp grasp;                 ///< what was executed
  ExecutionResult result;               ///< outcome, pose change, contacts, epsilon, trace
  std::optional<RobustSuccess> robust;  ///< with params.samples > 0
};

/// Runs simulateExecution with the gripper of `grasp_params` (gripperOf) and
/// mu = frictionFor(exec, grasp_params.beta_deg), then robustSuccess when
/// exec.samples > 0 (`cancel`: robustSuccess's, stops its draws).
GraspExecution executeGrasp(const ObjectDescription& obj, const ExecutionGrasp& g,
                            const GraspParams& grasp_params, const ExecutionParams& exec,
                            const std::atomic<bool>* cancel = nullptr);

}  // namespace gw

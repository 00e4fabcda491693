#pragma once
// Grasp execution at the end of the closed loop: when the servo converges on a
// simulated scene, the gripper closes (thesis 7.3 names the execution of the
// grasp as the step after positioning; the simulator is execution/execution.hpp).
//
// At the converged frame the jaws are where the control law brought the
// fingers: on the target grasp points p_g1*, p_g2* of the left image (thesis ch. 6,
// TargetResult::target_px[0]). The executed grasp there is centre (p_g1* + p_g2*)/2,
// closing direction p_g1* -> p_g2*, pre-grasp opening |p_g1* p_g2*| + 2 clearance_px
// clamped to the stroke (grasp_rectangle.hpp), with the gripper of the "grasp"
// parameters (gripperOf) and mu = frictionFor(friction_mu, beta_deg). The object
// squeezed is the true object under the jaws: the first object (distractors aside)
// whose exact left-image projection holds the jaws' centre, else the scene's object to
// grasp (holes included; the other objects are not simulated). Its pose change, in left
// image px, is carried back onto its plane (placementAfterImageMotion) and the
// world moves it, so the next rendered frame shows the object where the squeeze
// left it. The robot is stopped (zero velocity) before and after.
#include <memory>
#include <optional>
#include <string>

#include "common/parameters.hpp"
#include "execution/execution.hpp"
#include "pipeline/frame_result.hpp"
#include "simulation/simulated_world.hpp"

namespace gw {

/// Group "execution": whether the servo closes the gripper when it converges.
struct LoopExecutionParams {
  bool execute = false;  ///< "servo_execute"

  static std::vector<ParamSpec> specs();
  static LoopExecutionParams fromParameters(const ParameterSet& p);
  void toParameters(ParameterSet& p) const;  ///< `p` must hold specs()
};

/// Runs the execution on `world` for the converged frame `converged` with the
/// parameters `params` (groups "grasp" and "execution"): simulates the squeeze,
/// moves the object in the world and stops the robot. Without a target in the
/// frame or a target object in the scene: outcome `misses` with the reason in
/// result.message, nothing moved.
LoopExecution executeInWorld(SimulatedWorld& world, const FrameResult& converged, const ParameterSet& params);

/// The frame that shows the executed grasp: `converged`'s records (grasp, target,
/// control: converged, zero velocity) with the images of `after` (rendered once
/// the object moved), both images perceived again with `perception` parameters,
/// and `execution` set; one message gives the outcome.
std::shared_ptr<FrameResult> executionFrame(const FrameResult& converged, const StereoFrame& after,
                                            const LoopExecution& execution, const ParameterSet& params);

/// "holds (eps 0.12, turned 3.1 deg, moved 0.4 mm)", "blocked: <blocked_by>", "misses: <message>".
std::string executionSummary(const LoopExecution& e);

}  // namespace gw

#pragma once
// Convergence on a grasp that holds: the closed loop tolerates a failed criterion
// while it moves (grasp_tolerance, thesis 5.4), but it declares convergence only on a
// stable grasp (every criterion of thesis 5.2.6 passed) whose closing the execution
// simulator (execution/execution.hpp) expects to hold.
//
// At a frame that could converge (the grasp-point error below
// convergence_threshold_px for convergence_frames frames, thesis 6.5) the tracked left grasp
// must pass every criterion, and the jaws, closed where the control law brought the fingers
// (the left image's target points p_g1*, p_g2*, ch. 6), must hold: closingAtTarget()
// simulates that closing — the grasp of loop_execution.hpp, executionGraspOf(p_g1*, p_g2*) —
// on the PERCEIVED left object (what the loop knows; the world's true object is only closed
// after convergence). Otherwise the control law keeps moving (ControlInput::grasp_ready) and
// the next frame's tracking selects anew (GraspTracker::reselectNext): the first stable
// candidate of a new search whose own simulated closing holds (selectHoldingGrasp), the
// search's selection when none does; the new grasp is the tracking window's only entry, and
// every later search of the run selects the same way. A run selects anew at most
// hold_reselections times; then it converges on the grasp it has.
#include <string>

#include "common/parameters.hpp"
#include "execution/execution.hpp"
#include "grasp/grasp.hpp"
#include "target/target_generator.hpp"

namespace gw {

/// Group "control": whether convergence waits for a grasp that holds.
struct ReadinessParams {
  bool converge_on_hold = false;  ///< "converge_on_hold"
  /// "hold_reselections": grasps a run may select anew waiting for one that holds; once
  /// spent, the loop converges on the grasp it has (as without converge_on_hold).
  int max_reselections = 3;

  static std::vector<ParamSpec> specs();
  static ReadinessParams fromParameters(const ParameterSet& p);
};

/// The simulated closing of the jaws at `target`'s left points on `left_obj`, with the
/// gripper of `gp` (gripperOf) and mu = frictionFor(exec, gp.beta_deg); no trace.
/// `misses` with a message when the target has no points.
ExecutionResult closingAtTarget(const ObjectDescription& left_obj, const TargetResult& target,
                                const GraspParams& gp, const ExecutionParams& exec);

/// Makes the first stable candidate of `r` (search order) whose simulated closing on `obj`
/// (executionGraspOf, as closingAtTarget) holds the selected one. Returns its index, or -1
/// when none holds (`r` unchanged).
int selectHoldingGrasp(GraspSearchResult& r, const ObjectDescription& obj, const GraspParams& gp,
                       const ExecutionParams& exec);

/// "at the target, not converged: the simulated closing there ends <outcome> (<why>)".
std::string notReadyNote(const ExecutionResult& x);

}  // namespace gw

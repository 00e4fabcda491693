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
//
// The perceived contour is traced on the pixel grid and smoothed along itself (sigma 1 px):
// a straight edge inclined to the grid becomes a staircase of 1 px steps whose local normals
// scatter by up to ~20 deg about the edge's, so a pad landing on it finds stretches parallel
// to itself that the true edge does not have (an edge 10 deg off the closing direction holds
// on the staircase under a 10 deg cone, and slips on the true polygon). The readiness
// closings are simulated on the Douglas-Peucker polygon (Ramer 1972) of the perceived
// contours with tolerance hold_polygon_tolerance_px (0.5 px: the grid's quantisation, half a
// pixel), whose edges follow the straight edges; 0 simulates on the contour as sampled.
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
  /// "hold_polygon_tolerance_px": Douglas-Peucker tolerance of the perceived contours the
  /// readiness closings are simulated on (0: the contours as sampled).
  double polygon_tolerance_px = 0.5;

  static std::vector<ParamSpec> specs();
  static ReadinessParams fromParameters(const ParameterSet& p);
};

/// The simulated closing of the jaws at `target`'s left points on `left_obj`, with the
/// gripper of `gp` (gripperOf) and mu = frictionFor(exec, gp.beta_deg); no trace.
/// `misses` with a message when the target has no points.
ExecutionResult closingAtTarget(const ObjectDescription& left_obj, const TargetResult& target,
                                const GraspParams& gp, const ExecutionParams& exec,
                                double polygon_tolerance_px = 0);

/// The object the readiness closings run on: `obj`'s contours, each replaced by its
/// Douglas-Peucker polygon of tolerance `tolerance_px` when > 0 (a contour that would keep
/// fewer than 3 vertices stays as sampled).
ExecutionObject readinessObject(const ObjectDescription& obj, double tolerance_px);

/// Makes the first stable candidate of `r` (search order) whose simulated closing on `obj`
/// (executionGraspOf, as closingAtTarget) holds the selected one. Returns its index, or -1
/// when none holds (`r` unchanged).
int selectHoldingGrasp(GraspSearchResult& r, const ObjectDescription& obj, const GraspParams& gp,
                       const ExecutionParams& exec, double polygon_tolerance_px = 0);

/// "at the target, not converged: the simulated closing there ends <outcome> (<why>)".
std::string notReadyNote(const ExecutionResult& x);

}  // namespace gw

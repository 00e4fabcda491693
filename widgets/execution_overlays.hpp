#pragma once
// Overlay layers and verdict of the Execution view, read from the simulator's plain
// result (execution/execution.hpp): the viewer draws, it never simulates.
//
// Layers, in image px (u right, v down), at one step of ExecutionResult::trace:
//  "exec_start"    the object's contours before the grasp (dashed grey);
//  "exec_object"   the contours moved by the step's pose, p' = pivot + R(rotation)(p - pivot) + t
//                  (ObjectPose::apply), coloured by the outcome once the trace has ended;
//  "exec_jaws"     the two pads: jaw i's face at distance half_opening_i from the grasp centre c
//                  along the closing direction d = (cos a, sin a), jaw_width_px long along
//                  e = (-sin a, cos a), drawn as a plate behind the face;
//  "exec_contacts" each contact of the step: its point, its outward normal n and its friction
//                  cone, the two edges at +-atan(mu) around the pushing direction -n (Coulomb,
//                  Nguyen 1988; mu = tan beta by default, thesis 5.2.6);
//  "exec_path"     the grasp line and the path of the object's centroid so far.
#include <QString>
#include <vector>

#include "execution/execution.hpp"
#include "execution/robust_success.hpp"
#include "widgets/overlay.hpp"
#include "widgets/verdict_view.hpp"

namespace gw::widgets {

/// The layers above at trace step `step` (clamped to the trace; the final state, pose and
/// contacts of `r`, when the trace is empty or `step` < 0).
std::vector<OverlayLayer> executionLayers(const ExecutionObject& obj, const ExecutionGrasp& g,
                                          const ExecutionResult& r, int step, double jaw_width_px);

/// The colour of an outcome: holds green, slips orange, blocked red, misses grey.
QColor outcomeColor(ExecutionOutcome o);

/// What the robust-success part of the verdict shows.
struct RobustShown {
  const RobustSuccess* result = nullptr;  ///< nullptr: none yet
  bool computing = false;                 ///< a computation is running for this grasp
  int samples = 0;                        ///< N asked for (0: not asked)
  std::int64_t seed = 0;
};

/// The verdict of an execution: the outcome with its reason, the pose change (rotation deg,
/// translation px), the contacts, mu, epsilon (resistance.hpp), the robust success.
Verdict executionVerdict(const ExecutionResult& r, const RobustShown& robust);

/// Appends "would it hold?" (teaching mode): the outcome, its reason, rotation and epsilon.
void appendWouldItHold(Verdict& v, const ExecutionResult& r);

}  // namespace gw::widgets

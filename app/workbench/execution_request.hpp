#pragma once
// What the Execution view and teaching mode hand to the simulator
// (execution/grasp_execution.hpp), taken from the Session's document: the shown
// frame's selected object and grasp (the candidate table's selection, else the
// search's, else the grasp the tracker applies to the frame), the grasp and
// execution parameters. Plain data: it can be copied to a worker thread.
#include <QString>

#include "execution/grasp_execution.hpp"
#include "session.hpp"

namespace gw::app {

/// Names of the ExecutionParams fields the Execution dock edits (its field table).
inline constexpr const char* kFrictionParam = "friction_mu";
inline constexpr const char* kSamplesParam = "robust_samples";
inline constexpr const char* kSeedParam = "robust_seed";

struct ExecutionRequest {
  FramePtr frame;  ///< keeps `object` alive
  const ObjectDescription* object =
      nullptr;               ///< the frame's selected left object; nullptr: nothing to execute
  ExecutionGrasp grasp;      ///< centre, closing angle, pre-grasp opening (executionGraspOf)
  GraspParams grasp_params;  ///< gripper fields (gripperOf) and beta (mu = tan beta by default)
  ExecutionParams exec;      ///< mu, samples, seed, sigmas
  QString description;       ///< "grasp #2 (selected) · frame 0"
  QString missing;           ///< why there is nothing to execute (empty when there is)
};

/// The request of the Session's shown frame and selection (parameters read once).
ExecutionRequest executionRequestOf(const Session& s);

/// The traced simulation of `r` (no robust success: samples forced to 0).
ExecutionResult simulateRequest(const ExecutionRequest& r);

/// Teaching mode's "would it hold?": the grasp through p1 and p2 (centre, angle, pre-grasp
/// opening |p1 p2| + 2 clearance clamped to the stroke, as executionGraspOf) simulated on
/// `obj` with the session's parameters, without trace nor robust success.
ExecutionResult simulatePair(const ObjectDescription& obj, cv::Point2d p1_px, cv::Point2d p2_px,
                             const ParameterSet& params);

}  // namespace gw::app

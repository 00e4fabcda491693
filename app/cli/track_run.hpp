#pragma once
// Grasp tracking along a sequence (thesis 5.4, algorithm 5.2), with optional external
// tracking to the right images: the loop of `grasp-cli track` and of the Python module's
// track(). It runs the workbench's behavior (pipeline/engine.hpp, Engine::observeSource):
// the same perception, tracking, point order, left/right pairing and epipolar snapping as
// the workbench on the same sequence, commanding no robot. One JSON object per frame:
//   {"frame", "status", "message", "searched", "window_entry",
//    "left": graspJson (p1, p2, alpha, beta, gamma, failed_criteria, relative, ...) or null,
//    "right", "right_status", "right_message" (stereo only)}
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "common/parameters.hpp"
#include "pipeline/frame_result.hpp"

namespace gw::cli {

/// Perception + grasp search (4.2, 5.2) + tracking (5.4) parameters.
ParameterSet trackParameters();

/// --method: moments, bspline, homography-first or homography-previous sets the tracker's
/// translation method (and homography reference); UsageError for anything else.
void applyTrackMethod(ParameterSet& set, const std::string& method);

/// What one frame gave, for a caller that prints it (the CLI's text lines).
struct TrackedFrame {
  const nlohmann::json& row;
  const FrameResult& frame;  ///< the behavior's result: grasp[0] left, grasp[1] right
};

/// Opens `spec` (sources/open_source.hpp), tracks at most `max_frames` frames (<= 0: the
/// whole sequence, 20 for an endless source) and returns the rows. `on_frame` (optional)
/// sees each frame; returning false stops the run (the rows so far are returned).
/// InputError when the source cannot be opened or `stereo` is asked of a mono source.
nlohmann::json trackSequence(const std::string& spec, const ParameterSet& set, long max_frames, bool stereo,
                             const std::function<bool(const TrackedFrame&)>& on_frame = {});

}  // namespace gw::cli

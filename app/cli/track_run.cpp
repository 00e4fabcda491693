#include "track_run.hpp"

#include <iostream>

#include "command.hpp"
#include "common/error.hpp"
#include "grasp_json.hpp"
#include "options.hpp"
#include "pipeline/engine.hpp"
#include "sources/open_source.hpp"

namespace gw::cli {
namespace {

/// The row of one frame the behavior processed (see track_run.hpp for the keys).
nlohmann::json frameRow(const FrameResult& r, const GraspParams& gp, bool stereo) {
  nlohmann::json j;
  j["frame"] = r.frame_index;
  const ImageGrasp& left = r.grasp[0];
  if (r.left_tracking) {
    const TrackingResult& t = *r.left_tracking;
    j["status"] = name(t.status);
    j["message"] = t.has_grasp ? t.message : left.status;
    j["searched"] = t.searched;
    j["window_entry"] = t.window_entry_id;
  } else {  // the behavior skipped the frame (unusable) or its tracker is not algorithm 5.2
    j["status"] = name(TrackingStatus::Lost);
    j["message"] = r.messages.empty() ? left.status : r.messages.front();
    j["searched"] = false;
    j["window_entry"] = -1;
  }
  j["left"] = left.valid && left.grasp ? graspJson(*left.grasp, gp) : nlohmann::json(nullptr);
  if (stereo) {
    const ImageGrasp& right = r.grasp[1];
    const bool has = right.valid && right.grasp;
    j["right_status"] = has ? std::string(enumName(right.state)) : std::string(name(TrackingStatus::Lost));
    j["right"] = has ? graspJson(*right.grasp, gp) : nlohmann::json(nullptr);
    j["right_message"] = right.status.empty() ? std::string("lost: no right image") : right.status;
  }
  return j;
}

}  // namespace

ParameterSet trackParameters() {
  ParameterSet set = perceptionGraspParameters();
  set.add(TrackingParams::specs());
  return set;
}

void applyTrackMethod(ParameterSet& set, const std::string& method) {
  if (method == "moments" || method == "bspline") {
    set.set("translation_method", method);
  } else if (method == "homography-first" || method == "homography-previous") {
    set.set("translation_method", std::string("homography"));
    set.set("homography_reference", std::string(method == "homography-first" ? "first" : "previous"));
  } else {
    throw UsageError("--method expects moments, bspline, homography-first or homography-previous, got '" +
                     method + "'");
  }
}

nlohmann::json trackSequence(const std::string& spec, const ParameterSet& set, long max_frames, bool stereo,
                             const std::function<bool(const TrackedFrame&)>& on_frame) {
  auto source = openSource(spec);
  if (classifySource(spec) == SourceKind::Remote)  // the link and its security, on stderr (--json -)
    std::cerr << "track: " << source->description() << std::endl;
  if (stereo && !source->isStereo())
    throw InputError(spec, "--stereo needs a stereo source (no right images)");
  const long limit = max_frames > 0 ? max_frames : (source->frameCount() >= 0 ? source->frameCount() : 20);
  // The workbench's behavior (pipeline/behavior.hpp) with algorithm 5.2's tracker, on the
  // source's frames, commanding no robot: the same left and right grasps as the workbench.
  Engine engine;
  for (const ParamSpec& s : set.specs())
    if (engine.parameters().has(s.name)) engine.parameters().set(s.name, set.value(s.name));
  engine.parameters().set("closed_loop_tracker", std::string("grasp_tracker"));
  engine.observeSource(std::move(source));
  const GraspParams gp = GraspParams::fromParameters(set);
  nlohmann::json frames = nlohmann::json::array();
  for (long f = 0; f < limit; ++f) {
    const std::shared_ptr<const FrameResult> r = engine.step();
    if (!r) break;
    frames.push_back(frameRow(*r, gp, stereo));
    if (on_frame && !on_frame(TrackedFrame{frames.back(), *r})) break;
  }
  return frames;
}

}  // namespace gw::cli

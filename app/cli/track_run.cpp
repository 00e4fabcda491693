#include "track_run.hpp"

#include "command.hpp"
#include "common/error.hpp"
#include "grasp_json.hpp"
#include "options.hpp"
#include "perception/perception.hpp"
#include "sources/open_source.hpp"

namespace gw::cli {
namespace {

/// External grasp tracking of one frame (left -> right image), into the frame's JSON row.
template <class Frame, class Translator>
ExternalTrackingResult trackRight(const Frame& frame, const TrackingResult& r, const PerceptionParams& pp,
                                  const GraspParams& gp, const TrackingParams& tp, const Translator& external,
                                  nlohmann::json& j) {
  ExternalTrackingResult e;
  if (frame.stereo()) {
    const PerceptionResult per = perceive(frame.right, pp);
    const ObjectDescription* obj = per.selectedObject();
    e = trackExternal(r, obj ? *obj : ObjectDescription{}, external, gp, tp.grasp_tolerance);
  } else {
    e.message = "lost: no right image";
  }
  j["right_status"] = name(e.status);
  j["right"] = e.has_grasp ? graspJson(e.grasp, gp) : nlohmann::json(nullptr);
  j["right_message"] = e.message;
  return e;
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
  if (stereo && !source->isStereo())
    throw InputError(spec, "--stereo needs a stereo source (no right images)");
  const long limit = max_frames > 0 ? max_frames : (source->frameCount() >= 0 ? source->frameCount() : 20);
  const PerceptionParams pp = PerceptionParams::fromParameters(set);
  const GraspParams gp = GraspParams::fromParameters(set);
  const TrackingParams tp = TrackingParams::fromParameters(set);
  GraspTracker tracker(tp, gp);
  const auto external = makeTranslator(tp);
  nlohmann::json frames = nlohmann::json::array();
  for (long f = 0; f < limit; ++f) {
    auto frame = source->next();
    if (!frame) break;
    nlohmann::json j;
    j["frame"] = frame->index;
    TrackingResult r;
    if (!frame->usable()) {
      r = tracker.update(ObjectDescription{});
      r.message =
          "unusable frame: " + (frame->errors.empty() ? std::string("no image") : frame->errors.front());
    } else {
      const PerceptionResult per = perceive(frame->left, pp);
      const ObjectDescription* obj = per.selectedObject();
      r = tracker.update(obj ? *obj : ObjectDescription{});
      if (!obj) r.message = "lost: " + per.message;
    }
    j["status"] = name(r.status);
    j["message"] = r.message;
    j["searched"] = r.searched;
    j["window_entry"] = r.window_entry_id;
    j["left"] = r.has_grasp ? graspJson(r.grasp, gp) : nlohmann::json(nullptr);
    ExternalTrackingResult right;
    if (stereo) right = trackRight(*frame, r, pp, gp, tp, *external, j);
    frames.push_back(j);
    if (on_frame && !on_frame(TrackedFrame{frames.back(), r, stereo ? &right : nullptr})) break;
  }
  return frames;
}

}  // namespace gw::cli

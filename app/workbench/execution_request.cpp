#include "execution_request.hpp"

namespace gw::app {
namespace {

template <class P>
P paramsOr(const ParameterSet& s) {
  try {
    return P::fromParameters(s);
  } catch (const std::exception&) {
    return P{};  // an inconsistent set is refused by the parameter edit already
  }
}

/// The grasp shown by the left image dock (frame_overlays.cpp's addSelectedShapes).
const Grasp* shownGrasp(const FrameResult& f, int selected, QString* what) {
  const GraspSearchResult& gs = f.left_search;
  if (!f.search_ran && selected < 0 && f.left_tracking && f.left_tracking->has_grasp) {
    *what = QObject::tr("tracked grasp");
    return &f.left_tracking->grasp;
  }
  const int idx = selected >= 0 ? selected : gs.selected;
  if (idx < 0 || idx >= static_cast<int>(gs.grasps.size())) return nullptr;
  *what = selected >= 0 ? QObject::tr("candidate #%1 (selected in the table)").arg(idx + 1)
                        : QObject::tr("candidate #%1 (the search's choice)").arg(idx + 1);
  return &gs.grasps[static_cast<std::size_t>(idx)];
}

}  // namespace

ExecutionRequest executionRequestOf(const Session& s) {
  ExecutionRequest r;
  r.grasp_params = paramsOr<GraspParams>(s.parameters());
  r.exec = paramsOr<ExecutionParams>(s.parameters());
  r.frame = s.playback()->currentFrame();
  if (!r.frame) {
    r.missing = QObject::tr("No frame: open a scene or an image.");
    return r;
  }
  const ObjectDescription* obj = r.frame->left_perception.selectedObject();
  QString what;
  const Grasp* g = obj ? shownGrasp(*r.frame, s.selectedGraspIndex(), &what) : nullptr;
  if (!obj || !g) {
    r.missing = obj ? QObject::tr("No grasp on the selected object of frame %1.").arg(r.frame->frame_index)
                    : QObject::tr("No object in frame %1.").arg(r.frame->frame_index);
    return r;
  }
  r.object = obj;
  r.grasp = executionGraspOf(*g, r.grasp_params);
  r.description = QObject::tr("%1 · frame %2").arg(what).arg(r.frame->frame_index);
  return r;
}

ExecutionResult simulateRequest(const ExecutionRequest& r) {
  ExecutionParams p = r.exec;
  p.samples = 0;
  p.record_trace = true;
  return executeGrasp(*r.object, r.grasp, r.grasp_params, p).result;
}

ExecutionResult simulatePair(const ObjectDescription& obj, cv::Point2d p1_px, cv::Point2d p2_px,
                             const ParameterSet& params) {
  const GraspParams gp = paramsOr<GraspParams>(params);
  ExecutionParams p = paramsOr<ExecutionParams>(params);
  p.samples = 0;
  p.record_trace = false;
  Grasp g;
  g.p1_px = p1_px;
  g.p2_px = p2_px;
  return executeGrasp(obj, executionGraspOf(g, gp), gp, p).result;
}

}  // namespace gw::app

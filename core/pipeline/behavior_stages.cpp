#include "pipeline/behavior_stages.hpp"

#include <chrono>

#include "target/stereo_pairing.hpp"

namespace gw {

namespace {
using Clock = std::chrono::steady_clock;
using OptCalib = std::optional<StereoCalibration>;

double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// A tracked grasp keeps the p1/p2 order of the previous frame (see BehaviorState).
void keepPointOrder(TrackedGrasp& g, std::optional<std::array<cv::Point2d, 2>>& previous) {
  if (g.valid && !g.new_grasp && previous) {
    const auto& q = *previous;
    const double kept = cv::norm(g.p1_px - q[0]) + cv::norm(g.p2_px - q[1]);
    const double swapped = cv::norm(g.p1_px - q[1]) + cv::norm(g.p2_px - q[0]);
    if (swapped < kept) std::swap(g.p1_px, g.p2_px);
  }
  previous = g.valid ? std::optional<std::array<cv::Point2d, 2>>({g.p1_px, g.p2_px}) : std::nullopt;
}

/// What the restrictions of thesis 6.3.1 need: the tracked object of each image and the
/// d.o.f. the grasp translation in use is invariant to (moments 4, homography 6).
void fillRestrictions(ControlInput& in, const PerceptionResult& lp, const PerceptionResult& rp,
                      const LeftTracking& lt) {
  const PerceptionResult* per[2] = {&lp, &rp};
  for (int c = 0; c < 2; ++c) {
    const ObjectDescription* obj = per[c]->selectedObject();
    if (!obj || obj->empty()) continue;
    in.object[c] = ObjectView{true, obj->external().touches_border, cv::Rect2d(obj->bounding_box)};
  }
  const bool homography = lt.alg52 && lt.tracking.method == TranslationMethod::Homography;
  in.translation_dof = homography ? 6 : 4;
  in.translation_name = lt.alg52 ? name(lt.tracking.method) : "moments follower";
}
}  // namespace

const ParamTable<BehaviorParams>& BehaviorParams::table() {
  using F = ParamFields<BehaviorParams>;
  static const ParamTable<BehaviorParams> t(
      "tracking",
      {F::choice("closed_loop_tracker", &BehaviorParams::tracker, kClosedLoopTrackerTable,
                 "grasp tracking in the closed loop: algorithm 5.2 (window, tolerance) or the simple "
                 "moments follower with continuity")});
  return t;
}

std::vector<ParamSpec> BehaviorParams::specs() { return table().specs(); }
BehaviorParams BehaviorParams::fromParameters(const ParameterSet& p) { return table().fromParameters(p); }

VelocityScrew toScrew(const Vector6& v) {
  VelocityScrew s;
  s.v_mps = v.head<3>();
  s.w_radps = v.tail<3>();
  return s;
}

// ------------------------------------------------------------------ perception

PerceptionStage::PerceptionStage(BehaviorState& s, StageTimings& t) : Filter("perception"), s_(s), t_(t) {
  params_.add(PerceptionParams::specs());
  params_.add(WindowParams::specs());
}

std::vector<PortSpec> PerceptionStage::inputs() const {
  return {PortSpec::of<cv::Mat>("left", "left image: gray, or BGR from a colour image file"),
          PortSpec::of<cv::Mat>("right", "right gray image", true)};
}

std::vector<PortSpec> PerceptionStage::outputs() const {
  return {PortSpec::of<PerceptionResult>("left_perception", "objects of the left image"),
          PortSpec::of<PerceptionResult>("right_perception", "objects of the right image")};
}

void PerceptionStage::process(Ports& p) {
  const PerceptionParams& pp = params_cache_.get(params_);
  const WindowParams& wp = window_cache_.get(params_);
  auto t0 = Clock::now();
  PerceptionResult left;
  perceiveTracked(*p.requireIn<cv::Mat>("left"), s_.previous_left_px.has_value(), pp, wp, s_.window[0], left);
  p.out<PerceptionResult>("left_perception", std::move(left));
  t_.perception_left_ms = msSince(t0);
  auto right = p.in<cv::Mat>("right");
  t0 = Clock::now();
  PerceptionResult rp;
  if (right && !right->empty()) perceiveTracked(*right, s_.right_tracked, pp, wp, s_.window[1], rp);
  p.out<PerceptionResult>("right_perception", std::move(rp));
  t_.perception_right_ms = right && !right->empty() ? msSince(t0) : 0.0;
}

// ------------------------------------------------------------------ tracking

TrackingStage::TrackingStage(BehaviorState& s, StageTimings& t) : Filter("tracking"), s_(s), t_(t) {
  params_.add(GraspParams::specs());
  params_.add(TrackingParams::specs());
  params_.add(BehaviorParams::specs());
}

std::vector<PortSpec> TrackingStage::inputs() const {
  return {PortSpec::of<PerceptionResult>("left_perception", "objects of the left image")};
}

std::vector<PortSpec> TrackingStage::outputs() const {
  return {
      PortSpec::of<TrackedGrasp>("left_grasp", "grasp followed in the left image"),
      PortSpec::of<LeftTracking>("left_tracking", "how the left grasp was tracked (for external tracking)"),
      PortSpec::of<GraspSearchResult>("search", "last grasp search (ranked list)"),
      PortSpec::of<bool>("search_ran", "a search ran this frame")};
}

TrackedGrasp TrackingStage::trackAlg52(const PerceptionResult& lp, const GraspParams& gp,
                                       const TrackingParams& tp, GraspSearchResult& sr, bool& ran,
                                       LeftTracking& lt) {
  s_.tracker.setParams(tp, gp);
  const ObjectDescription* obj = lp.selectedObject();
  TrackingResult tr = s_.tracker.update(obj ? *obj : ObjectDescription{}, &sr);
  ran = tr.searched;
  TrackedGrasp g;
  g.valid = tr.has_grasp;
  g.p1_px = tr.grasp.p1_px;
  g.p2_px = tr.grasp.p2_px;
  g.new_grasp =
      tr.has_grasp && (tr.status == TrackingStatus::NewGrasp || tr.window_entry_id != s_.last_entry_id);
  g.state = followStatus(tr.status);
  g.status = std::string(gw::name(tr.status)) + (tr.has_grasp ? "" : ": " + tr.message);
  if (!obj) {
    g.state = FollowStatus::Lost;
    g.status = "lost: no object in the left image (" + lp.message + ")";
  }
  s_.last_entry_id = tr.has_grasp ? tr.window_entry_id : -1;
  lt.alg52 = std::move(tr);
  return g;
}

void TrackingStage::process(Ports& p) {
  const auto t0 = Clock::now();
  bool ran = false;
  GraspSearchResult sr;
  const PerceptionResult& lp = *p.requireIn<PerceptionResult>("left_perception");
  LeftTracking lt;
  lt.grasp = grasp_.get(params_);
  lt.tracking = tracking_.get(params_);
  // The mechanics preset's re-ranking, the same function as grasp-cli search/eval (simulator
  // and K at their parameter defaults: the stage carries neither the execution nor the
  // mechanics group).
  GraspTracker::SearchRanker ranker;
  if (lt.grasp.quality_preset == QualityPreset::Mechanics)
    ranker = [gp = lt.grasp, rp = RobustRankingParams{}](GraspSearchResult& r, const ObjectDescription& o) {
      rankByRobustSuccess(r, o, gp, ExecutionParams{}, rp);
    };
  s_.tracker.setRanker(ranker);
  s_.follower.setRanker(ranker);
  TrackedGrasp g;
  if (behavior_.get(params_).tracker == ClosedLoopTracker::GraspTracker) {
    g = trackAlg52(lp, lt.grasp, lt.tracking, sr, ran, lt);
  } else {
    g = s_.follower.update(lp, lt.grasp, &sr, &ran);
    lt.relative = s_.follower.relative();
  }
  if (ran) s_.last_search = std::move(sr);
  keepPointOrder(g, s_.previous_left_px);
  p.out<TrackedGrasp>("left_grasp", g);
  p.out<LeftTracking>("left_tracking", std::move(lt));
  p.out<GraspSearchResult>("search", s_.last_search);
  p.out<bool>("search_ran", ran);
  t_.tracking_ms = msSince(t0);
}

// ------------------------------------------------------------------ external tracking

ExternalStage::ExternalStage(BehaviorState& s, StageTimings& t) : Filter("external"), s_(s), t_(t) {}

std::vector<PortSpec> ExternalStage::inputs() const {
  return {PortSpec::of<PerceptionResult>("right_perception", "objects of the right image"),
          PortSpec::of<TrackedGrasp>("left_grasp", "grasp of the left image"),
          PortSpec::of<LeftTracking>("left_tracking", "how the left grasp was tracked"),
          PortSpec::of<OptCalib>("calibration", "pairs p1/p2 with the left image (epipolar rows)", true)};
}

std::vector<PortSpec> ExternalStage::outputs() const {
  return {PortSpec::of<TrackedGrasp>("right_grasp", "the left grasp applied to the right object")};
}

void ExternalStage::process(Ports& p) {
  const auto t0 = Clock::now();
  const PerceptionResult& rp = *p.requireIn<PerceptionResult>("right_perception");
  const TrackedGrasp& lg = *p.requireIn<TrackedGrasp>("left_grasp");
  const LeftTracking& lt = *p.requireIn<LeftTracking>("left_tracking");
  TrackedGrasp g;
  if (lt.alg52) {
    const ObjectDescription* obj = rp.selectedObject();
    if (!lg.valid) {
      g.status = "no grasp in the left image";
    } else if (!obj) {
      g.state = FollowStatus::Lost;
      g.status = "lost: no object in the right image (" + rp.message + ")";
    } else {
      const ExternalTrackingResult er =
          trackExternal(*lt.alg52, *obj, *makeTranslator(lt.tracking), lt.grasp, lt.tracking.grasp_tolerance);
      g.valid = er.has_grasp;
      g.new_grasp = lg.new_grasp;
      g.p1_px = er.grasp.p1_px;
      g.p2_px = er.grasp.p2_px;
      g.state = followStatus(er.status);
      g.status = std::string(gw::name(er.status)) + (er.has_grasp ? "" : ": " + er.message);
    }
  } else {
    g = followExternal(rp, lg, lt.relative);
  }
  const auto calib = p.in<OptCalib>("calibration");
  if (g.valid && calib && *calib && rightGraspSwapped(**calib, {lg.p1_px, lg.p2_px}, {g.p1_px, g.p2_px})) {
    std::swap(g.p1_px, g.p2_px);  // 180-deg symmetric shape: keep p1, p2 the stereo pairs
    g.status += " (p1/p2 swapped to pair with the left image)";
  }
  if (g.valid && calib && *calib && rp.selectedObject()) {
    std::array<cv::Point2d, 2> r{g.p1_px, g.p2_px};
    if (snapToEpipolarRows(**calib, {lg.p1_px, lg.p2_px}, *rp.selectedObject(), r) > 0) {
      g.p1_px = r[0], g.p2_px = r[1];
      g.status += " (on the epipolar rows)";
    }
  }
  s_.right_tracked = g.valid;
  p.out<TrackedGrasp>("right_grasp", g);
  t_.external_ms = msSince(t0);
}

// ------------------------------------------------------------------ target

TargetStage::TargetStage(BehaviorState& s, StageTimings& t) : Filter("target"), s_(s), t_(t) {
  params_.add(TargetParams::specs());
}

std::vector<PortSpec> TargetStage::inputs() const {
  return {PortSpec::of<TrackedGrasp>("left_grasp", ""), PortSpec::of<TrackedGrasp>("right_grasp", ""),
          PortSpec::of<PerceptionResult>("left_perception", ""),
          PortSpec::of<PerceptionResult>("right_perception", ""),
          PortSpec::of<OptCalib>("calibration", "stereo calibration", true)};
}

std::vector<PortSpec> TargetStage::outputs() const {
  return {PortSpec::of<TargetResult>("target", "target grasp")};
}

void TargetStage::process(Ports& p) {
  const auto t0 = Clock::now();
  s_.target.setParams(params_cache_.get(params_));
  auto calib = p.in<OptCalib>("calibration");
  const auto lg = p.requireIn<TrackedGrasp>("left_grasp"), rg = p.requireIn<TrackedGrasp>("right_grasp");
  const auto lp = p.requireIn<PerceptionResult>("left_perception"),
             rp = p.requireIn<PerceptionResult>("right_perception");
  TargetResult r;
  if (!calib || !*calib) {
    r.status = TargetStatus::NoCalibration;
    r.message = "no stereo calibration: the target generator needs a calibrated stereo head";
  } else {
    TargetInput in;
    in.grasp_valid = lg->valid && rg->valid;
    in.new_grasp = lg->new_grasp;
    in.grasp_px = {{{lg->p1_px, lg->p2_px}, {rg->p1_px, rg->p2_px}}};
    in.objects = {lp->selectedObject(), rp->selectedObject()};
    r = s_.target.update(in, **calib);
  }
  p.out<TargetResult>("target", r);
  t_.target_ms = msSince(t0);
}

// ------------------------------------------------------------------ control

ControlStage::ControlStage(BehaviorState& s, StageTimings& t) : Filter("control"), s_(s), t_(t) {
  params_.add(ControlParams::specs());
}

std::vector<PortSpec> ControlStage::inputs() const {
  return {PortSpec::of<TrackedGrasp>("left_grasp", ""),
          PortSpec::of<TrackedGrasp>("right_grasp", ""),
          PortSpec::of<TargetResult>("target", ""),
          PortSpec::of<OptCalib>("calibration", "", true),
          PortSpec::of<PerceptionResult>("left_perception", "tracked object (full observability)"),
          PortSpec::of<PerceptionResult>("right_perception", "tracked object (full observability)"),
          PortSpec::of<LeftTracking>("left_tracking", "translation in use (d.o.f. restriction)")};
}

std::vector<PortSpec> ControlStage::outputs() const {
  return {PortSpec::of<ControlOutput>("control", "features, velocity screw, state and reason"),
          PortSpec::of<VelocityScrew>("velocity", "gripper velocity screw (e frame)")};
}

void ControlStage::process(Ports& p) {
  const auto t0 = Clock::now();
  s_.control.setParams(params_cache_.get(params_));
  auto calib = p.in<OptCalib>("calibration");
  const auto lg = p.requireIn<TrackedGrasp>("left_grasp"), rg = p.requireIn<TrackedGrasp>("right_grasp");
  const auto tg = p.requireIn<TargetResult>("target");
  ControlOutput o;  // written in place by the law (ControlLaw::compute)
  if (!calib || !*calib) {
    o.reason = StopReason::NoTarget;
    o.reason_text = "no stereo calibration";
  } else {
    ControlInput in;
    in.grasp_valid = lg->valid && rg->valid;
    in.new_grasp = lg->new_grasp;
    if (!in.grasp_valid) in.tracking_note = lg->valid ? rg->status : lg->status;
    if (lg->state != FollowStatus::Lost && rg->state != FollowStatus::Lost && !in.grasp_valid)
      in.tracking_note.clear();
    in.current_px = {{{lg->p1_px, lg->p2_px}, {rg->p1_px, rg->p2_px}}};
    for (int i = 0; i < 2 && in.grasp_valid; ++i) {
      const StereoPoint sp = triangulate(**calib, in.current_px[0][i], in.current_px[1][i]);
      const bool ok = sp.valid && sp.disparity > 0;
      in.current_Z_m[0][i] = ok ? sp.P_l_m.z() : -1.0;  // -1: implausible (wrong stereo match)
      in.current_Z_m[1][i] = ok ? sp.P_r_m.z() : -1.0;
    }
    in.target_valid = tg->valid();
    in.target_feasible = tg->feasible();
    in.target_note = tg->message;
    in.target_px = tg->target_px;
    for (int c = 0; c < 2; ++c)
      for (int i = 0; i < 2; ++i) in.target_Z_m[c][i] = tg->target_P_m[c][i].z();
    fillRestrictions(in, *p.requireIn<PerceptionResult>("left_perception"),
                     *p.requireIn<PerceptionResult>("right_perception"),
                     *p.requireIn<LeftTracking>("left_tracking"));
    s_.control.compute(in, controlCameras(**calib), o);
  }
  p.out<ControlOutput>("control", o);
  p.out<VelocityScrew>("velocity", toScrew(o.velocity));
  t_.control_ms = msSince(t0);
}

}  // namespace gw

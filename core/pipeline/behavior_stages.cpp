#include "pipeline/behavior_stages.hpp"

#include <chrono>
#include <utility>

#include "common/elapsed.hpp"
#include "grasp/pair_inspection.hpp"
#include "target/stereo_pairing.hpp"

namespace gw {

namespace {
using Clock = std::chrono::steady_clock;
using ports::OptCalib;

/// The full grasp of `g` again after its points were swapped or moved along the contour
/// (makeGrasp at the contour points nearest to p1_px, p2_px, in that order; the points
/// themselves are kept as they are).
void regrasp(TrackedGrasp& g, const ObjectDescription* obj, const GraspParams& gp) {
  if (!g.grasp || !obj || obj->empty()) return;
  const bool swapped = g.p1_px == g.grasp->p2_px && g.p2_px == g.grasp->p1_px;
  const LocationCoord l1 = swapped ? g.grasp->p2_loc : nearestContourPoint(*obj, g.p1_px);
  const LocationCoord l2 = swapped ? g.grasp->p1_loc : nearestContourPoint(*obj, g.p2_px);
  g.grasp = makeGrasp(*obj, l1, l2, gp);
  g.grasp->p1_px = g.p1_px;
  g.grasp->p2_px = g.p2_px;
}

/// A tracked grasp keeps the p1/p2 order of the previous frame (see BehaviorState).
void keepPointOrder(TrackedGrasp& g, std::optional<std::array<cv::Point2d, 2>>& previous,
                    const ObjectDescription* obj, const GraspParams& gp) {
  if (g.valid && !g.new_grasp && previous) {
    const auto& q = *previous;
    const double kept = cv::norm(g.p1_px - q[0]) + cv::norm(g.p2_px - q[1]);
    const double swapped = cv::norm(g.p1_px - q[1]) + cv::norm(g.p2_px - q[0]);
    if (swapped < kept) {
      std::swap(g.p1_px, g.p2_px);
      regrasp(g, obj, gp);
    }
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

PerceptionStage::PerceptionStage(BehaviorState& s, StageTimings& t)
    : Filter(std::string(stage::kPerception)), s_(s), t_(t) {
  params_.add(PerceptionParams::specs());
  params_.add(WindowParams::specs());
}

std::vector<PortSpec> PerceptionStage::inputs() const {
  return {PortSpec::of(ports::kLeft, "left image: gray, or BGR from a colour image file"),
          PortSpec::of(ports::kRight, "right gray image", true)};
}

std::vector<PortSpec> PerceptionStage::outputs() const {
  return {PortSpec::of(ports::kLeftPerception, "objects of the left image"),
          PortSpec::of(ports::kRightPerception, "objects of the right image")};
}

void PerceptionStage::process(Ports& p) {
  const PerceptionParams& pp = params_cache_.get(params_);
  const WindowParams& wp = window_cache_.get(params_);
  auto t0 = Clock::now();
  PerceptionResult left;
  perceiveTracked(*p.requireIn(ports::kLeft), s_.previous_left_px.has_value(), pp, wp, s_.window[0], left);
  p.out(ports::kLeftPerception, std::move(left));
  t_.perception_left_ms = msSince(t0);
  auto right = p.in(ports::kRight);
  t0 = Clock::now();
  PerceptionResult rp;
  if (right && !right->empty()) perceiveTracked(*right, s_.right_tracked, pp, wp, s_.window[1], rp);
  p.out(ports::kRightPerception, std::move(rp));
  t_.perception_right_ms = right && !right->empty() ? msSince(t0) : 0.0;
}

// ------------------------------------------------------------------ tracking

TrackingStage::TrackingStage(BehaviorState& s, StageTimings& t)
    : Filter(std::string(stage::kTracking)), s_(s), t_(t) {
  params_.add(GraspParams::specs());
  params_.add(TrackingParams::specs());
  params_.add(BehaviorParams::specs());
}

std::vector<PortSpec> TrackingStage::inputs() const {
  return {PortSpec::of(ports::kLeftPerception, "objects of the left image")};
}

std::vector<PortSpec> TrackingStage::outputs() const {
  return {PortSpec::of(ports::kLeftGrasp, "grasp followed in the left image"),
          PortSpec::of(ports::kLeftTracking, "how the left grasp was tracked (for external tracking)"),
          PortSpec::of(ports::kSearch, "last grasp search (ranked list)"),
          PortSpec::of(ports::kSearchRan, "a search ran this frame")};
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
  if (tr.has_grasp) g.grasp = tr.grasp;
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
  const PerceptionResult& lp = *p.requireIn(ports::kLeftPerception);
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
  if (std::exchange(s_.reselect_grasp, false)) s_.tracker.reselectNext();  // found unfit at the target
  if (s_.reselections > 0) {  // waiting for a grasp that holds: every search prefers one
    ranker = [base = ranker, gp = lt.grasp, ep = s_.reselect_execution, tol = s_.reselect_tolerance_px](
                 GraspSearchResult& r, const ObjectDescription& o) {
      if (base) base(r, o);
      selectHoldingGrasp(r, o, gp, ep, tol);
    };
  }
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
  keepPointOrder(g, s_.previous_left_px, lp.selectedObject(), lt.grasp);
  p.out(ports::kLeftGrasp, g);
  p.out(ports::kLeftTracking, std::move(lt));
  p.out(ports::kSearch, s_.last_search);
  p.out(ports::kSearchRan, ran);
  t_.tracking_ms = msSince(t0);
}

// ------------------------------------------------------------------ external tracking

ExternalStage::ExternalStage(BehaviorState& s, StageTimings& t)
    : Filter(std::string(stage::kExternal)), s_(s), t_(t) {}

std::vector<PortSpec> ExternalStage::inputs() const {
  return {PortSpec::of(ports::kRightPerception, "objects of the right image"),
          PortSpec::of(ports::kLeftGrasp, "grasp of the left image"),
          PortSpec::of(ports::kLeftTracking, "how the left grasp was tracked"),
          PortSpec::of(ports::kCalibration, "pairs p1/p2 with the left image (epipolar rows)", true)};
}

std::vector<PortSpec> ExternalStage::outputs() const {
  return {PortSpec::of(ports::kRightGrasp, "the left grasp applied to the right object")};
}

void ExternalStage::process(Ports& p) {
  const auto t0 = Clock::now();
  const PerceptionResult& rp = *p.requireIn(ports::kRightPerception);
  const TrackedGrasp& lg = *p.requireIn(ports::kLeftGrasp);
  const LeftTracking& lt = *p.requireIn(ports::kLeftTracking);
  TrackedGrasp g;
  if (lt.alg52) {
    const ObjectDescription* obj = rp.selectedObject();
    if (!lg.valid) {
      g.status = "no grasp in the left image";
    } else if (!obj) {
      g.state = FollowStatus::Lost;
      g.status = "lost: no object in the right image (" + rp.message + ")";
    } else {
      const auto calib = p.in(ports::kCalibration);
      PairingCost pairing;
      if (calib && *calib && lt.tracking.stereo_consistent_translation)
        pairing = [&c = **calib, &lg](const cv::Point2d& r1, const cv::Point2d& r2) {
          const std::array<cv::Point2d, 2> l{lg.p1_px, lg.p2_px};
          return std::min(stereoPairingCost(c, l, {r1, r2}), stereoPairingCost(c, l, {r2, r1}));
        };
      const ExternalTrackingResult er =
          trackExternal(*lt.alg52, *obj, *makeTranslator(lt.tracking), lt.grasp, lt.tracking.grasp_tolerance,
                        lt.tracking.subsample_grasp_points, pairing);
      g.valid = er.has_grasp;
      g.new_grasp = lg.new_grasp;
      g.p1_px = er.grasp.p1_px;
      g.p2_px = er.grasp.p2_px;
      g.state = followStatus(er.status);
      g.status = std::string(gw::name(er.status)) + (er.has_grasp ? "" : ": " + er.message);
      if (er.has_grasp) g.grasp = er.grasp;
    }
  } else {
    g = followExternal(rp, lg, lt.relative);
  }
  const auto calib = p.in(ports::kCalibration);
  if (g.valid && calib && *calib && rightGraspSwapped(**calib, {lg.p1_px, lg.p2_px}, {g.p1_px, g.p2_px})) {
    std::swap(g.p1_px, g.p2_px);  // 180-deg symmetric shape: keep p1, p2 the stereo pairs
    regrasp(g, rp.selectedObject(), lt.grasp);
    g.status += " (p1/p2 swapped to pair with the left image)";
  }
  if (g.valid && calib && *calib && rp.selectedObject()) {
    std::array<cv::Point2d, 2> r{g.p1_px, g.p2_px};
    if (snapToEpipolarRows(**calib, {lg.p1_px, lg.p2_px}, *rp.selectedObject(), r) > 0) {
      g.p1_px = r[0], g.p2_px = r[1];
      regrasp(g, rp.selectedObject(), lt.grasp);
      g.status += " (on the epipolar rows)";
    }
  }
  s_.right_tracked = g.valid;
  p.out(ports::kRightGrasp, g);
  t_.external_ms = msSince(t0);
}

// ------------------------------------------------------------------ target

TargetStage::TargetStage(BehaviorState& s, StageTimings& t)
    : Filter(std::string(stage::kTarget)), s_(s), t_(t) {
  params_.add(TargetParams::specs());
}

std::vector<PortSpec> TargetStage::inputs() const {
  return {PortSpec::of(ports::kLeftGrasp, ""), PortSpec::of(ports::kRightGrasp, ""),
          PortSpec::of(ports::kLeftPerception, ""), PortSpec::of(ports::kRightPerception, ""),
          PortSpec::of(ports::kCalibration, "stereo calibration", true)};
}

std::vector<PortSpec> TargetStage::outputs() const { return {PortSpec::of(ports::kTarget, "target grasp")}; }

void TargetStage::process(Ports& p) {
  const auto t0 = Clock::now();
  s_.target.setParams(params_cache_.get(params_));
  auto calib = p.in(ports::kCalibration);
  const auto lg = p.requireIn(ports::kLeftGrasp), rg = p.requireIn(ports::kRightGrasp);
  const auto lp = p.requireIn(ports::kLeftPerception), rp = p.requireIn(ports::kRightPerception);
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
  p.out(ports::kTarget, r);
  t_.target_ms = msSince(t0);
}

// ------------------------------------------------------------------ control

ControlStage::ControlStage(BehaviorState& s, StageTimings& t)
    : Filter(std::string(stage::kControl)), s_(s), t_(t) {
  params_.add(ControlParams::specs());
  params_.add(ReadinessParams::specs());
  params_.add(ExecutionParams::specs());
}

void ControlStage::checkReadiness(ControlInput& in, const ControlParams& cp, const LeftTracking& lt,
                                  const PerceptionResult& lp, const TargetResult& tg) {
  const ObjectDescription* obj = lp.selectedObject();
  const ReadinessParams& rp = readiness_.get(params_);
  if (!rp.converge_on_hold || s_.reselections >= rp.max_reselections || !obj || !in.grasp_valid ||
      !lt.alg52 || s_.control.framesBelowThreshold() + 1 < cp.convergence_frames)
    return;
  const ExecutionParams& ep = execution_.get(params_);
  const GraspEvaluation& eval = lt.alg52->grasp.eval;
  if (!eval.stable()) {
    in.ready_note = "at the target, not converged: the tracked grasp fails " + eval.reasons();
  } else {
    const ExecutionResult x = closingAtTarget(*obj, tg, lt.grasp, ep, rp.polygon_tolerance_px);
    if (x.outcome == ExecutionOutcome::Holds) return;
    in.ready_note = notReadyNote(x);
  }
  in.grasp_ready = false;
  s_.reselect_execution = ep;
  s_.reselect_tolerance_px = rp.polygon_tolerance_px;
}

std::vector<PortSpec> ControlStage::inputs() const {
  return {PortSpec::of(ports::kLeftGrasp, ""),
          PortSpec::of(ports::kRightGrasp, ""),
          PortSpec::of(ports::kTarget, ""),
          PortSpec::of(ports::kCalibration, "", true),
          PortSpec::of(ports::kLeftPerception, "tracked object (full observability)"),
          PortSpec::of(ports::kRightPerception, "tracked object (full observability)"),
          PortSpec::of(ports::kLeftTracking, "translation in use (d.o.f. restriction)")};
}

std::vector<PortSpec> ControlStage::outputs() const {
  return {PortSpec::of(ports::kControl, "features, velocity screw, state and reason"),
          PortSpec::of(ports::kVelocityPort, "gripper velocity screw (e frame)")};
}

void ControlStage::process(Ports& p) {
  const auto t0 = Clock::now();
  s_.control.setParams(params_cache_.get(params_));
  auto calib = p.in(ports::kCalibration);
  const auto lg = p.requireIn(ports::kLeftGrasp), rg = p.requireIn(ports::kRightGrasp);
  const auto tg = p.requireIn(ports::kTarget);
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
    const LeftTracking& lt = *p.requireIn(ports::kLeftTracking);
    fillRestrictions(in, *p.requireIn(ports::kLeftPerception), *p.requireIn(ports::kRightPerception), lt);
    checkReadiness(in, s_.control.params(), lt, *p.requireIn(ports::kLeftPerception), *tg);
    s_.control.compute(in, controlCameras(**calib), o);
    s_.reselect_grasp = o.awaiting_grasp;
    s_.reselections += o.awaiting_grasp;
  }
  p.out(ports::kControl, o);
  p.out(ports::kVelocityPort, toScrew(o.velocity));
  t_.control_ms = msSince(t0);
}

}  // namespace gw

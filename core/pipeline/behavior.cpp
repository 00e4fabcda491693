#include "pipeline/behavior.hpp"

#include "pipeline/contour_representation.hpp"

namespace gw {

std::vector<PortSpec> HeadFrameSensor::outputs() const {
  return {PortSpec::of(ports::kLeft, "left image: gray, or BGR from a colour image file"),
          PortSpec::of(ports::kRight, "right gray image"),
          PortSpec::of(ports::kCalibration, "calibration of the head, if known")};
}

void HeadFrameSensor::process(Ports& p) {
  p.out(ports::kLeft, current_.left);
  p.out(ports::kRight, current_.right);
  p.out(ports::kCalibration, current_.calibration);
}

std::vector<PortSpec> RecorderActuator::inputs() const {
  return {PortSpec::of(ports::kLeftPerception, "", true), PortSpec::of(ports::kRightPerception, "", true),
          PortSpec::of(ports::kLeftGrasp, "", true),      PortSpec::of(ports::kRightGrasp, "", true),
          PortSpec::of(ports::kLeftTracking, "", true),   PortSpec::of(ports::kSearch, "", true),
          PortSpec::of(ports::kSearchRan, "", true),      PortSpec::of(ports::kTarget, "", true),
          PortSpec::of(ports::kControl, "", true)};
}

void RecorderActuator::process(Ports& p) {
  lp_ = p.in(ports::kLeftPerception);
  rp_ = p.in(ports::kRightPerception);
  lg_ = p.in(ports::kLeftGrasp);
  rg_ = p.in(ports::kRightGrasp);
  lt_ = p.in(ports::kLeftTracking);
  search_ = p.in(ports::kSearch);
  search_ran_ = p.in(ports::kSearchRan);
  target_ = p.in(ports::kTarget);
  control_ = p.in(ports::kControl);
}

void RecorderActuator::fill(FrameResult& r) const {
  if (lp_) r.left_perception = *lp_;
  if (rp_) r.right_perception = *rp_;
  if (search_) r.left_search = *search_;
  if (lt_) r.left_tracking = lt_->alg52;
  r.search_ran = search_ran_ && *search_ran_;
  const std::shared_ptr<const TrackedGrasp> g[2] = {lg_, rg_};
  for (int c = 0; c < 2; ++c)
    if (g[c])
      r.grasp[c] = ImageGrasp{g[c]->valid, g[c]->p1_px, g[c]->p2_px, g[c]->status, g[c]->grasp, g[c]->state};
  if (target_) {
    r.target = *target_;
    r.target_ran = true;
  }
  if (control_) {
    r.control = *control_;
    r.control_ran = true;
  }
}

std::unique_ptr<CompositeFilter> makeBehavior(BehaviorState& state, StageTimings& timings) {
  auto b = std::make_unique<CompositeFilter>(std::string(stage::kBehavior));
  b->addInput(PortSpec::of(ports::kLeft, "left image: gray, or BGR from a colour image file"));
  b->addInput(PortSpec::of(ports::kRight, "right gray image", true));
  b->addInput(PortSpec::of(ports::kCalibration, "stereo calibration", true));
  b->add(std::make_unique<PerceptionStage>(state, timings));
  b->add(std::make_unique<TrackingStage>(state, timings));
  b->add(std::make_unique<ExternalStage>(state, timings));
  b->add(std::make_unique<TargetStage>(state, timings));
  b->add(std::make_unique<ControlStage>(state, timings));
  b->addOutput(PortSpec::of(ports::kLeftPerception, ""));
  b->addOutput(PortSpec::of(ports::kRightPerception, ""));
  b->addOutput(PortSpec::of(ports::kLeftGrasp, ""));
  b->addOutput(PortSpec::of(ports::kRightGrasp, ""));
  b->addOutput(PortSpec::of(ports::kLeftTracking, ""));
  b->addOutput(PortSpec::of(ports::kSearch, ""));
  b->addOutput(PortSpec::of(ports::kSearchRan, ""));
  b->addOutput(PortSpec::of(ports::kTarget, ""));
  b->addOutput(PortSpec::of(ports::kControl, ""));
  b->addOutput(PortSpec::of(ports::kVelocityPort, ""));
  b->connect(external(ports::kLeft), at(stage::kPerception, ports::kLeft));
  b->connect(external(ports::kRight), at(stage::kPerception, ports::kRight));
  b->connect(at(stage::kPerception, ports::kLeftPerception), at(stage::kTracking, ports::kLeftPerception));
  b->connect(at(stage::kPerception, ports::kRightPerception), at(stage::kExternal, ports::kRightPerception));
  b->connect(at(stage::kTracking, ports::kLeftGrasp), at(stage::kExternal, ports::kLeftGrasp));
  b->connect(at(stage::kTracking, ports::kLeftTracking), at(stage::kExternal, ports::kLeftTracking));
  b->connect(at(stage::kTracking, ports::kLeftGrasp), at(stage::kTarget, ports::kLeftGrasp));
  b->connect(at(stage::kTracking, ports::kLeftGrasp), at(stage::kControl, ports::kLeftGrasp));
  b->connect(at(stage::kExternal, ports::kRightGrasp), at(stage::kTarget, ports::kRightGrasp));
  b->connect(at(stage::kExternal, ports::kRightGrasp), at(stage::kControl, ports::kRightGrasp));
  b->connect(at(stage::kPerception, ports::kLeftPerception), at(stage::kTarget, ports::kLeftPerception));
  b->connect(at(stage::kPerception, ports::kRightPerception), at(stage::kTarget, ports::kRightPerception));
  b->connect(at(stage::kPerception, ports::kLeftPerception), at(stage::kControl, ports::kLeftPerception));
  b->connect(at(stage::kPerception, ports::kRightPerception), at(stage::kControl, ports::kRightPerception));
  b->connect(at(stage::kTracking, ports::kLeftTracking), at(stage::kControl, ports::kLeftTracking));
  b->connect(external(ports::kCalibration), at(stage::kTarget, ports::kCalibration));
  b->connect(external(ports::kCalibration), at(stage::kExternal, ports::kCalibration));
  b->connect(external(ports::kCalibration), at(stage::kControl, ports::kCalibration));
  b->connect(at(stage::kTarget, ports::kTarget), at(stage::kControl, ports::kTarget));
  // External outputs (for the recorder and the robot).
  b->connect(at(stage::kPerception, ports::kLeftPerception), external(ports::kLeftPerception));
  b->connect(at(stage::kPerception, ports::kRightPerception), external(ports::kRightPerception));
  b->connect(at(stage::kTracking, ports::kLeftGrasp), external(ports::kLeftGrasp));
  b->connect(at(stage::kExternal, ports::kRightGrasp), external(ports::kRightGrasp));
  b->connect(at(stage::kTracking, ports::kLeftTracking), external(ports::kLeftTracking));
  b->connect(at(stage::kTracking, ports::kSearch), external(ports::kSearch));
  b->connect(at(stage::kTracking, ports::kSearchRan), external(ports::kSearchRan));
  b->connect(at(stage::kTarget, ports::kTarget), external(ports::kTarget));
  b->connect(at(stage::kControl, ports::kControl), external(ports::kControl));
  b->connect(at(stage::kControl, ports::kVelocityPort), external(ports::kVelocityPort));
  return b;
}

std::vector<ParamSpec> behaviorParameterSpecs() {
  std::vector<ParamSpec> s;
  for (const auto& v :
       {PerceptionParams::specs(), WindowParams::specs(), GraspParams::specs(), TrackingParams::specs(),
        BehaviorParams::specs(), TargetParams::specs(), ControlParams::specs(), ReadinessParams::specs(),
        ContourRepresentationParams::specs()})
    s.insert(s.end(), v.begin(), v.end());
  return s;
}

}  // namespace gw

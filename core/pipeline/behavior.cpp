#include "pipeline/behavior.hpp"

#include "pipeline/contour_representation.hpp"

namespace gw {

namespace {
using OptCalib = std::optional<StereoCalibration>;
}  // namespace

std::vector<PortSpec> HeadFrameSensor::outputs() const {
  return {PortSpec::of<cv::Mat>("left", "left image: gray, or BGR from a colour image file"),
          PortSpec::of<cv::Mat>("right", "right gray image"),
          PortSpec::of<OptCalib>("calibration", "calibration of the head, if known")};
}

void HeadFrameSensor::process(Ports& p) {
  p.out<cv::Mat>("left", current_.left);
  p.out<cv::Mat>("right", current_.right);
  p.out<OptCalib>("calibration", current_.calibration);
}

std::vector<PortSpec> RecorderActuator::inputs() const {
  return {PortSpec::of<PerceptionResult>("left_perception", "", true),
          PortSpec::of<PerceptionResult>("right_perception", "", true),
          PortSpec::of<TrackedGrasp>("left_grasp", "", true),
          PortSpec::of<TrackedGrasp>("right_grasp", "", true),
          PortSpec::of<LeftTracking>("left_tracking", "", true),
          PortSpec::of<GraspSearchResult>("search", "", true),
          PortSpec::of<bool>("search_ran", "", true),
          PortSpec::of<TargetResult>("target", "", true),
          PortSpec::of<ControlOutput>("control", "", true)};
}

void RecorderActuator::process(Ports& p) {
  lp_ = p.in<PerceptionResult>("left_perception");
  rp_ = p.in<PerceptionResult>("right_perception");
  lg_ = p.in<TrackedGrasp>("left_grasp");
  rg_ = p.in<TrackedGrasp>("right_grasp");
  lt_ = p.in<LeftTracking>("left_tracking");
  search_ = p.in<GraspSearchResult>("search");
  search_ran_ = p.in<bool>("search_ran");
  target_ = p.in<TargetResult>("target");
  control_ = p.in<ControlOutput>("control");
}

void RecorderActuator::fill(FrameResult& r) const {
  if (lp_) r.left_perception = *lp_;
  if (rp_) r.right_perception = *rp_;
  if (search_) r.left_search = *search_;
  if (lt_) r.left_tracking = lt_->alg52;
  r.search_ran = search_ran_ && *search_ran_;
  const std::shared_ptr<const TrackedGrasp> g[2] = {lg_, rg_};
  for (int c = 0; c < 2; ++c)
    if (g[c]) r.grasp[c] = ImageGrasp{g[c]->valid, g[c]->p1_px, g[c]->p2_px, g[c]->status};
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
  auto b = std::make_unique<CompositeFilter>("behavior");
  b->addInput(PortSpec::of<cv::Mat>("left", "left image: gray, or BGR from a colour image file"));
  b->addInput(PortSpec::of<cv::Mat>("right", "right gray image", true));
  b->addInput(PortSpec::of<OptCalib>("calibration", "stereo calibration", true));
  b->add(std::make_unique<PerceptionStage>(state, timings));
  b->add(std::make_unique<TrackingStage>(state, timings));
  b->add(std::make_unique<ExternalStage>(state, timings));
  b->add(std::make_unique<TargetStage>(state, timings));
  b->add(std::make_unique<ControlStage>(state, timings));
  b->addOutput(PortSpec::of<PerceptionResult>("left_perception", ""));
  b->addOutput(PortSpec::of<PerceptionResult>("right_perception", ""));
  b->addOutput(PortSpec::of<TrackedGrasp>("left_grasp", ""));
  b->addOutput(PortSpec::of<TrackedGrasp>("right_grasp", ""));
  b->addOutput(PortSpec::of<LeftTracking>("left_tracking", ""));
  b->addOutput(PortSpec::of<GraspSearchResult>("search", ""));
  b->addOutput(PortSpec::of<bool>("search_ran", ""));
  b->addOutput(PortSpec::of<TargetResult>("target", ""));
  b->addOutput(PortSpec::of<ControlOutput>("control", ""));
  b->addOutput(PortSpec::of<VelocityScrew>("velocity", ""));
  b->connect("left", "perception.left");
  b->connect("right", "perception.right");
  b->connect("perception.left_perception", "tracking.left_perception");
  b->connect("perception.right_perception", "external.right_perception");
  b->connect("tracking.left_grasp", "external.left_grasp");
  b->connect("tracking.left_tracking", "external.left_tracking");
  for (const char* in : {"left_grasp"}) {
    b->connect(std::string("tracking.") + in, std::string("target.") + in);
    b->connect(std::string("tracking.") + in, std::string("control.") + in);
  }
  b->connect("external.right_grasp", "target.right_grasp");
  b->connect("external.right_grasp", "control.right_grasp");
  b->connect("perception.left_perception", "target.left_perception");
  b->connect("perception.right_perception", "target.right_perception");
  b->connect("perception.left_perception", "control.left_perception");
  b->connect("perception.right_perception", "control.right_perception");
  b->connect("tracking.left_tracking", "control.left_tracking");
  b->connect("calibration", "target.calibration");
  b->connect("calibration", "external.calibration");
  b->connect("calibration", "control.calibration");
  b->connect("target.target", "control.target");
  // External outputs (for the recorder and the robot).
  b->connect("perception.left_perception", "left_perception");
  b->connect("perception.right_perception", "right_perception");
  b->connect("tracking.left_grasp", "left_grasp");
  b->connect("external.right_grasp", "right_grasp");
  b->connect("tracking.left_tracking", "left_tracking");
  b->connect("tracking.search", "search");
  b->connect("tracking.search_ran", "search_ran");
  b->connect("target.target", "target");
  b->connect("control.control", "control");
  b->connect("control.velocity", "velocity");
  return b;
}

std::vector<ParamSpec> behaviorParameterSpecs() {
  std::vector<ParamSpec> s;
  for (const auto& v : {PerceptionParams::specs(), WindowParams::specs(), GraspParams::specs(),
                        TrackingParams::specs(), BehaviorParams::specs(), TargetParams::specs(),
                        ControlParams::specs(), ContourRepresentationParams::specs()})
    s.insert(s.end(), v.begin(), v.end());
  return s;
}

}  // namespace gw

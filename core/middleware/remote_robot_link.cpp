#include "middleware/remote_robot_link.hpp"

#include <algorithm>
#include <cstdio>

#include "middleware/dds_frame_source.hpp"
#include "middleware/remote_robot.hpp"
#include "middleware/ros_names.hpp"

namespace gw::dds {

const char* toString(LinkState s) {
  switch (s) {
    case LinkState::Waiting:
      return "waiting";
    case LinkState::Connected:
      return "connected";
    case LinkState::Stale:
      return "stale";
    case LinkState::NoRobot:
      return "no robot";
    case LinkState::Refused:
      return "refused";
  }
  return "waiting";
}

/// What the link and the robot actuator in the engine's task share (the engine's thread).
class RemoteRobotLink::Gate {
 public:
  bool stopped = false;
  VelocityScrew last;
  long commands = 0;  ///< velocities written
};

namespace {

/// The task's "robot": forwards each velocity to the OutputProxy (<ns>/cmd_vel) until the
/// link stopped; then the robot gets only the zero velocity stopRobot() sent.
class GatedActuator : public Actuator {
 public:
  GatedActuator(std::unique_ptr<Actuator> proxy, std::shared_ptr<RemoteRobotLink::Gate> gate)
      : Actuator(std::string(kRobotActuatorName)), proxy_(std::move(proxy)), gate_(std::move(gate)) {}
  std::vector<PortSpec> inputs() const override { return proxy_->inputs(); }
  void process(Ports& ports) override {
    if (gate_->stopped) return;
    proxy_->process(ports);
    if (auto v = ports.in(kVelocityPort)) {
      gate_->last = *v;
      ++gate_->commands;
    }
  }
  void reset() override { proxy_->reset(); }

 private:
  std::unique_ptr<Actuator> proxy_;
  std::shared_ptr<RemoteRobotLink::Gate> gate_;
};

}  // namespace

RemoteRobotLink::RemoteRobotLink(Engine& engine, const StereoCalibration& calib,
                                 const RemoteRobotOptions& opt)
    : opt_(opt), start_s_(wallTimeS()), gate_(std::make_shared<Gate>()) {
  if (!(opt.stale_s > 0)) throw DdsError("the staleness time must be > 0 s");
  config_ = useLocalConfigUnlessSet();
  security_ = LinkSecurity::prepare(opt.security);  // enforce: InputError naming the file
  participant_ = std::make_shared<Participant>(opt.domain >= 0 ? opt.domain : rosDomainId(), security_);
  robot_ = std::make_unique<RemoteRobot>(participant_, opt.ns, opt.stale_s);
  const RobotTopics& t = robot_->topics();
  const double wait_s = opt.frame_wait_s >= 0 ? opt.frame_wait_s : std::max(opt.connect_s, 0.0);
  auto src = std::make_unique<DdsFrameSource>(participant_, t.left_image, t.right_image, wait_s);
  source_ = src.get();
  engine.setCalibration(calib);
  RemoteRobot* robot = robot_.get();
  DdsFrameSource* s = source_;
  std::shared_ptr<Gate> gate = gate_;
  engine.setRobotActuator([robot, s, gate]() -> std::unique_ptr<Actuator> {
    return std::make_unique<GatedActuator>(robot->makeActuator([s] { return s->lastStampS(); }), gate);
  });
  engine.setSource(std::move(src));
}

RemoteRobotLink::~RemoteRobotLink() = default;

bool RemoteRobotLink::heldByAnother(double now) {
  const std::string& holder = robot_->robotController();
  if (holder.empty() || holder == robot_->identity() || gate_->commands == 0) {
    other_holder_since_s_ = -1;
    return false;
  }
  if (other_holder_since_s_ < 0) other_holder_since_s_ = now;
  if (now - other_holder_since_s_ < opt_.refused_after_s) return false;
  reason_ = "refused: robot " + opt_.ns + " is commanded by " + holder + " (one controller at a time)";
  return true;
}

std::optional<std::string> RemoteRobotLink::check() {
  if (state_ == LinkState::Stale || state_ == LinkState::NoRobot || state_ == LinkState::Refused)
    return reason_;
  const double now = wallTimeS();
  const std::optional<std::string> why = robot_->poll(now);
  if (heldByAnother(now)) state_ = LinkState::Refused;
  if (state_ == LinkState::Refused) {
    // another controller holds the robot: stop below
  } else if (source_->framesPaired() > 0 || robot_->pose()) {  // connected: the state must stay fresh
    source_->setTimeout(opt_.stale_s);
    state_ = why ? LinkState::Stale : LinkState::Connected;
    if (why) reason_ = *why;
  } else if (opt_.connect_s > 0 && now - start_s_ > opt_.connect_s) {
    char buf[240];
    std::snprintf(buf, sizeof buf, "no robot: nothing on %s and no images within %.3g s",
                  robot_->topics().pose.c_str(), opt_.connect_s);
    state_ = LinkState::NoRobot;
    reason_ = buf;
  }
  if (state_ != LinkState::Stale && state_ != LinkState::NoRobot && state_ != LinkState::Refused)
    return std::nullopt;
  gate_->stopped = true;
  stopRobot();
  return reason_;
}

LinkStatus RemoteRobotLink::status() const {
  LinkStatus s;
  s.state = state_;
  s.reason = reason_;
  s.wMe = robot_->pose();
  if (robot_->lastPoseWallS() >= 0) s.state_age_s = wallTimeS() - robot_->lastPoseWallS();
  s.robot_state = robot_->robotState();
  if (!robot_->robotReason().empty()) s.robot_state += ": " + robot_->robotReason();
  s.last_command = gate_->last;
  s.frames = source_->framesPaired();
  return s;
}

void RemoteRobotLink::stopRobot() {
  robot_->stopRobot();
  gate_->last = VelocityScrew{};
}

std::string RemoteRobotLink::description() const {
  return "robot " + opt_.ns + " over DDS (domain " + std::to_string(participant_->domain()) + ", " + config_ +
         "; " + security_.description() + ")";
}

}  // namespace gw::dds

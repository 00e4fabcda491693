#include "middleware/remote_robot.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>

#include "middleware/port_codecs.hpp"
#include "middleware/port_proxies.hpp"

namespace gw::dds {

RemoteRobot::RemoteRobot(std::shared_ptr<Participant> p, const std::string& ns, double stale_s)
    : participant_(std::move(p)),
      topics_(RobotTopics::forNamespace(ns)),
      stale_s_(stale_s),
      pose_reader_(*participant_, &geometry_msgs_msg_dds__PoseStamped__desc, topics_.pose,
                   QosProfile::Commands),
      status_reader_(*participant_, &grasp_workbench_msgs_msg_dds__RobotStatus__desc, topics_.status,
                     QosProfile::Commands),
      stop_writer_(*participant_, &geometry_msgs_msg_dds__TwistStamped__desc, topics_.cmd_vel,
                   QosProfile::Commands),
      created_s_(wallTimeS()) {}

namespace {

/// The OutputProxy on <ns>/cmd_vel. Its first command waits (at most match_wait_s) for the
/// robot's subscriber to be matched: a command written before discovery completes is lost
/// (volatile QoS), and a lockstep robot waits for exactly that command.
class CommandWriter : public Actuator {
 public:
  CommandWriter(std::unique_ptr<OutputProxy> proxy, double match_wait_s)
      : Actuator(proxy->name()), proxy_(std::move(proxy)), match_wait_s_(match_wait_s) {}
  std::vector<PortSpec> inputs() const override { return proxy_->inputs(); }
  void process(Ports& ports) override {
    if (!waited_) {
      const auto t_end = std::chrono::steady_clock::now() + std::chrono::duration<double>(match_wait_s_);
      while (proxy_->matchedReaders(0) == 0 && std::chrono::steady_clock::now() < t_end)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      waited_ = true;
    }
    proxy_->process(ports);
  }
  void reset() override { proxy_->reset(); }

 private:
  std::unique_ptr<OutputProxy> proxy_;
  double match_wait_s_;
  bool waited_ = false;
};

}  // namespace

std::unique_ptr<Actuator> RemoteRobot::makeActuator(std::function<double()> stamp_s, double match_wait_s) {
  std::vector<RemotePort> ports{
      {PortSpec::of(kVelocityPort, "velocity screw in the end-effector frame (m/s, rad/s)", true),
       topics_.cmd_vel, "end_effector"}};
  auto answered = answered_wall_s_;
  auto noted = [answered, stamp_s = std::move(stamp_s)] {
    double none = -1;
    answered->compare_exchange_strong(none, wallTimeS());
    return stamp_s();
  };
  return std::make_unique<CommandWriter>(
      std::make_unique<OutputProxy>("robot", *participant_, std::move(ports), std::move(noted)),
      match_wait_s);
}

std::optional<std::string> RemoteRobot::poll(double now_s) {
  pose_reader_.take([&](const void* s, const dds_sample_info_t&) {
    const auto& m = *static_cast<const PoseStampedMsg*>(s);
    try {
      pose_ = fromMsg(m);
      pose_stamp_s_ = toSeconds(m.header.stamp);
      last_pose_wall_s_ = now_s;
      answered_wall_s_->store(-1);
    } catch (const DdsError&) {
      // a malformed pose counts as no pose
    }
  });
  status_reader_.take([&](const void* s, const dds_sample_info_t&) {
    const auto& m = *static_cast<const RobotStatusMsg*>(s);
    state_ = m.state ? m.state : "";
    reason_ = m.reason ? m.reason : "";
    controller_ = m.controller ? m.controller : "";
  });
  const double since =
      std::max(last_pose_wall_s_ < 0 ? created_s_ : last_pose_wall_s_, answered_wall_s_->load());
  const double age = now_s - since;
  if (age <= stale_s_) return std::nullopt;
  char buf[200];
  std::snprintf(buf, sizeof buf, "robot state stale: %s on %s for %.3f s (limit %.3f s)",
                last_pose_wall_s_ < 0 ? "no pose yet" : "no new pose", topics_.pose.c_str(), age, stale_s_);
  return std::string(buf);
}

void RemoteRobot::stopRobot() {
  auto h = toMsg(VelocityScrew{}, pose_stamp_s_, "end_effector");
  stop_writer_.write(&h.msg);
}

}  // namespace gw::dds

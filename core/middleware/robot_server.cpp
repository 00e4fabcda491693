#include "middleware/robot_server.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <ostream>
#include <thread>

#include "architecture/component.hpp"
#include "middleware/command_guard.hpp"
#include "middleware/command_lease.hpp"
#include "middleware/port_proxies.hpp"
#include "middleware/robot_topics.hpp"
#include "simulation/robot_actuator.hpp"
#include "simulation/simulated_world.hpp"

namespace gw::dds {
namespace {

/// The ports of grasp-robot's two tasks: the pose and images it publishes.
inline constexpr Port<Eigen::Isometry3d> kPosePort{"pose"};
inline constexpr Port<cv::Mat> kLeftImagePort{"left"};
inline constexpr Port<cv::Mat> kRightImagePort{"right"};

/// Kernel: the stereo head on the simulated robot. Each process() advances the world
/// (not before the first frame) and renders; outputs the images and the pose wMe.
class HeadSensor : public Sensor {
 public:
  HeadSensor(SimulatedWorld& w, bool camera) : Sensor("head"), world_(w), camera_(camera) {}
  std::vector<PortSpec> outputs() const override {
    std::vector<PortSpec> v{PortSpec::of(kPosePort, "end-effector pose wMe (m)")};
    if (camera_) {
      v.push_back(PortSpec::of(kLeftImagePort, "left gray image"));
      v.push_back(PortSpec::of(kRightImagePort, "right gray image"));
    }
    return v;
  }
  void process(Ports& p) override {
    std::optional<StereoFrame> f = camera_ ? world_.next() : std::nullopt;
    if (!camera_) {  // no rendering: advance like next() does
      if (started_) world_.advance(world_.scene().frame_interval_s);
      started_ = true;
    }
    time_s = world_.robot().time_s();
    p.out(kPosePort, world_.robot().pose());
    if (f) {
      p.out(kLeftImagePort, f->left);
      p.out(kRightImagePort, f->right);
    }
  }
  double time_s = 0;

 private:
  SimulatedWorld& world_;
  bool camera_;
  bool started_ = false;
};

std::vector<RemotePort> wrapperPorts(const RobotTopics& t, bool camera) {
  std::vector<RemotePort> v{{PortSpec::of(kPosePort, ""), t.pose, "world"}};
  if (camera) {
    v.push_back({PortSpec::of(kLeftImagePort, ""), t.left_image, "left_camera"});
    v.push_back({PortSpec::of(kRightImagePort, ""), t.right_image, "right_camera"});
  }
  return v;
}

}  // namespace

struct RobotServer::Impl {
  RobotServerOptions opt;
  RobotTopics topics;
  SimulatedWorld world;
  CommandGuard guard;
  Task in, out;
  InputProxy* link = nullptr;
  HeadSensor* head = nullptr;
  OutputProxy* wrapper = nullptr;
  Writer status;
  CommandLease lease;
  std::map<dds_instance_handle_t, Reader::WriterInfo> writers;  ///< the cmd_vel writers seen
  std::string last_said, last_refusal;

  Impl(const Participant& p, Scene scene, RobotServerOptions o)
      : opt(std::move(o)),
        topics(RobotTopics::forNamespace(opt.ns)),
        world(std::move(scene)),
        guard(world.robot(), world.robot().limits(), opt.watchdog_s),
        status(p, &grasp_workbench_msgs_msg_dds__RobotStatus__desc, topics.status, QosProfile::Commands) {
    world.setScriptEnabled(false);
    link = static_cast<InputProxy*>(&in.addSensor(std::make_unique<InputProxy>(
        "link", p, std::vector<RemotePort>{{PortSpec::of(kVelocityPort, ""), topics.cmd_vel, ""}})));
    in.addActuator(std::make_unique<RobotActuator>(guard));
    in.connect(at("link", kVelocityPort), at(kRobotActuatorName, kVelocityPort));
    link->setFilter(
        [this](std::size_t, const dds_sample_info_t& info) { return admit(info.publication_handle); });
    head = static_cast<HeadSensor*>(&out.addSensor(std::make_unique<HeadSensor>(world, opt.camera)));
    wrapper = static_cast<OutputProxy*>(&out.addActuator(std::make_unique<OutputProxy>(
        "wrapper", p, wrapperPorts(topics, opt.camera), [this] { return head->time_s; })));
    out.connect(at("head", kPosePort), at("wrapper", kPosePort));
    if (opt.camera)
      for (const Port<cv::Mat>& image : {kLeftImagePort, kRightImagePort})
        out.connect(at("head", image), at("wrapper", image));
  }

  /// The command lease (command_lease.hpp) for a command of writer `h`.
  bool admit(dds_instance_handle_t h) {
    auto it = writers.find(h);
    if (it == writers.end() || it->second.participant.empty())
      it = writers.insert_or_assign(h, link->reader(0).writerInfo(h)).first;
    return lease.admit(it->second.participant, it->second.identity);
  }

  /// After the commands were applied: the watchdog, then the holder's writer still matched.
  void checkController(std::ostream& log) {
    if (guard.checkWatchdog(wallTimeS())) {
      log << "robot: " << guard.reason() << std::endl;
      lease.release("watchdog");
    }
    if (lease.held()) {
      const auto matched = link->reader(0).matchedPublications();
      const bool present = std::any_of(matched.begin(), matched.end(), [&](dds_instance_handle_t h) {
        auto it = writers.find(h);
        return it != writers.end() && it->second.participant == lease.key();
      });
      if (!present) {
        guard.stopControllerLost("controller " + lease.holder() + " lost (its writer is gone): stopped");
        log << "robot: " << guard.reason() << std::endl;
        lease.release("controller lost");
      }
    }
    if (lease.refused() > 0 && lease.lastRefused() != last_refusal) {
      last_refusal = lease.lastRefused();
      log << "robot: refused commands from " << last_refusal << ": commanded by " << lease.holder()
          << " (one controller at a time)" << std::endl;
    }
  }

  /// Publishes the status and logs it when it changed.
  void report(std::ostream& log) {
    std::string state = toString(guard.state()), reason = guard.reason();
    if (guard.state() == GuardState::Commanded) {
      state = toString(world.robot().state());
      reason = world.robot().stateReason();
    }
    Holder<RobotStatusMsg> h;
    h.text1 = state;
    h.text2 = reason;
    h.frame_id = "world";
    h.msg.header = {toTime(head->time_s), h.frame_id.data()};
    h.msg.state = h.text1.data();
    h.msg.reason = h.text2.data();
    h.msg.commands_received = static_cast<uint32_t>(guard.received());
    h.msg.commands_refused = static_cast<uint32_t>(guard.refused() + lease.refused());
    std::string controller = lease.holder();
    h.msg.controller = controller.data();
    status.write(&h.msg);
    const std::string said =
        state + ": " + reason + (controller.empty() ? std::string() : " (commanded by " + controller + ")");
    if (said != last_said) log << "t = " << head->time_s << " s: " << said << std::endl;
    last_said = said;
  }

  /// Lockstep: waits for the next command in short slices (so `stop` is seen), at most
  /// lockstep_wait_s. Images are best effort (sensor QoS): one lost on a loaded machine would
  /// leave both sides waiting, so the frame is published again every resend_s meanwhile
  /// (same stamps; the controller drops a pair it already has, DdsFrameSource).
  bool waitForCommand(const std::atomic<bool>& stop) {
    using Clock = std::chrono::steady_clock;
    const auto t_end = Clock::now() + std::chrono::duration<double>(opt.lockstep_wait_s);
    const auto resend = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(0.25));
    auto t_resend = Clock::now() + resend;
    while (!stop && Clock::now() < t_end) {
      if (link->waitForData(0, 0.05)) return true;
      if (Clock::now() < t_resend) continue;
      wrapper->reset();  // forget what was sent: the next process() writes every port again
      Ports p = out.portsOf(*wrapper);
      wrapper->process(p);
      t_resend += resend;
    }
    return false;
  }

  void waitForPeer(const std::atomic<bool>& stop, std::ostream& log) {
    const auto t_end = std::chrono::steady_clock::now() + std::chrono::duration<double>(opt.wait_for_peer_s);
    const std::size_t ports = opt.camera ? 3 : 1;
    auto matched = [&] {
      for (std::size_t i = 0; i < ports; ++i)
        if (wrapper->matchedReaders(i) == 0) return false;
      return link->matchedWriters(0) > 0;  // and its cmd_vel, so that the first command is not lost
    };
    while (!stop && !matched() && std::chrono::steady_clock::now() < t_end)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    log << (matched() ? "controller matched on " : "no controller yet on ") << topics.pose << " and "
        << topics.cmd_vel << std::endl;
  }
};

RobotServer::RobotServer(const Participant& p, Scene scene, RobotServerOptions opt)
    : impl_(std::make_unique<Impl>(p, std::move(scene), std::move(opt))) {}

RobotServer::~RobotServer() = default;

long RobotServer::run(const std::atomic<bool>& stop, std::ostream& log) {
  Impl& m = *impl_;
  if (m.opt.lockstep) m.waitForPeer(stop, log);
  const auto dt = std::chrono::duration<double>(m.world.scene().frame_interval_s);
  auto next_tick = std::chrono::steady_clock::now();
  long k = 0;
  while (!stop && (m.opt.max_frames < 0 || k < m.opt.max_frames)) {
    if (k > 0 && m.opt.lockstep) {
      if (!m.waitForCommand(stop)) {
        if (stop) break;
        log << "lockstep: no command for frame " << k - 1 << " within " << m.opt.lockstep_wait_s << " s"
            << std::endl;
      }
    } else if (k > 0) {
      next_tick += std::chrono::duration_cast<std::chrono::steady_clock::duration>(dt);
      std::this_thread::sleep_until(next_tick);
    }
    m.in.step();  // the commands admitted by the lease -> the guarded robot
    m.checkController(log);
    m.out.step();  // advance, render, publish
    m.report(log);
    ++k;
  }
  m.guard.stop();
  return k;
}

}  // namespace gw::dds

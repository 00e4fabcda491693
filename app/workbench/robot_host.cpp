#include "robot_host.hpp"

#include <cmath>

#include "common/error.hpp"
#include "pipeline/engine.hpp"
#ifdef GW_HAVE_DDS
#include "middleware/remote_robot_link.hpp"
#include "simulation/scene.hpp"
#endif

namespace gw::app {

#ifdef GW_HAVE_DDS
struct RobotHost::Link {
  std::unique_ptr<dds::RemoteRobotLink> link;
};
#else
struct RobotHost::Link {};
#endif

#ifdef GW_HAVE_DDS
namespace {
dds::SecurityOptions securityOptions(const RobotChoice& c) {
  if (c.keystore.isEmpty()) return dds::securityFromEnvironment();  // ROS 2's ROS_SECURITY_* variables
  dds::SecurityOptions o;
  o.keystore = c.keystore.toStdString();
  o.enclave = c.enclave.toStdString();
  o.mode = c.permissive ? dds::SecurityMode::Permissive : dds::SecurityMode::Enforce;
  return o;
}
}  // namespace
#endif

QString checkRobotSecurity(const RobotChoice& c) {
#ifdef GW_HAVE_DDS
  return QString::fromStdString(dds::LinkSecurity::prepare(securityOptions(c)).description());
#else
  (void)c;
  return {};
#endif
}

RobotHost::RobotHost() = default;
RobotHost::~RobotHost() = default;

bool RobotHost::remote() const {
#ifdef GW_HAVE_DDS
  return link_ && link_->link;
#else
  return false;
#endif
}

void RobotHost::open(Engine& engine, const SourceSpec& spec) {
  stop_reported_ = false;
  const bool remote_scene = choice_.dds && spec.kind == SourceSpec::Kind::Scene;
  if (remote_scene && !ddsAvailable())
    throw InputError(spec.path.toStdString(), ddsUnavailableReason().toStdString());
  // The old link goes after the engine's task that uses it (its actuator, its source).
  std::unique_ptr<Link> old = std::move(link_);
  engine.setRobotActuator({});
  if (!remote_scene) {
    openSourceSpec(engine, spec);
    return;
  }
#ifdef GW_HAVE_DDS
  const Scene scene = loadScene(spec.path.toStdString());  // InputError naming the file
  dds::RemoteRobotOptions o;
  o.ns = choice_.ns.toStdString();
  o.stale_s = choice_.stale_s;
  o.connect_s = 0;        // the workbench waits for grasp-robot as long as the user wants
  o.frame_wait_s = 0.25;  // ... a step without images at most this long
  o.domain = choice_.domain;
  o.security = securityOptions(choice_);  // a keystore's enclave, else ROS_SECURITY_* (docs/security.md)
  auto link = std::make_unique<Link>();
  link->link = std::make_unique<dds::RemoteRobotLink>(engine, scene.calibration, o);
  link_ = std::move(link);
#endif
}

RobotLinkInfo RobotHost::poll(std::optional<QString>* stop_reason) {
  RobotLinkInfo info;
  if (!choice_.dds) return info;
  info.state = RobotLinkInfo::State::NotUsed;
#ifdef GW_HAVE_DDS
  if (!link_ || !link_->link) return info;
  dds::RemoteRobotLink& l = *link_->link;
  const std::optional<std::string> why = l.check();
  const dds::LinkStatus s = l.status();
  using S = RobotLinkInfo::State;
  switch (s.state) {
    case dds::LinkState::Waiting:
      info.state = S::Waiting;
      break;
    case dds::LinkState::Connected:
      info.state = S::Connected;
      break;
    case dds::LinkState::Stale:
    case dds::LinkState::Refused:  // another controller holds the robot: stopped, with the reason
      info.state = S::Stale;
      break;
    case dds::LinkState::NoRobot:
      info.state = S::NoRobot;
      break;
  }
  info.state_age_s = s.state_age_s;
  info.reason = QString::fromStdString(s.reason);
  if (s.wMe) {
    const Eigen::Isometry3d& p = *s.wMe;
    info.has_pose = true;
    info.pose_xyz_yaw = {p.translation().x(), p.translation().y(), p.translation().z(),
                         std::atan2(p.linear()(1, 0), p.linear()(0, 0)) * 180 / M_PI};
  }
  info.robot_state = QString::fromStdString(s.robot_state);
  for (int k = 0; k < 3; ++k) {
    info.last_command[k] = s.last_command.v_mps[k];
    info.last_command[3 + k] = s.last_command.w_radps[k];
  }
  info.frames = s.frames;
  info.description = QString::fromStdString(l.description());
  info.security = l.security().secured()
                      ? QStringLiteral("secured as %1").arg(QString::fromStdString(l.security().subject()))
                      : QStringLiteral("UNAUTHENTICATED");
  if (why && stop_reason && !stop_reported_) {
    stop_reported_ = true;
    *stop_reason = QString::fromStdString(*why);
  }
#else
  (void)stop_reason;
#endif
  return info;
}

}  // namespace gw::app

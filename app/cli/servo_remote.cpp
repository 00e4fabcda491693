#include "servo_remote.hpp"

#include <cmath>
#include <cstdio>

#include <CLI/CLI.hpp>

#include "command.hpp"

#ifdef GW_HAVE_DDS
#include "middleware/remote_robot_link.hpp"
#endif

namespace gw::cli {

void addSecurityOptions(CLI::App& app, RemoteOptions& opt) {
  app.add_option("--keystore", opt.keystore,
                 "DDS Security: keystore folder (grasp-cli keystore create); default ROS_SECURITY_KEYSTORE "
                 "when ROS_SECURITY_ENABLE=true, else unauthenticated")
      ->type_name("DIR");
  app.add_option("--enclave", opt.enclave,
                 "DDS Security: this node's enclave, e.g. /grasp_workbench/controller")
      ->type_name("PATH");
  app.add_option("--security", opt.security,
                 "enforce (default): refuse to start without valid credentials; permissive: run "
                 "unauthenticated when they are not valid")
      ->type_name("enforce|permissive");
}

std::string poseText(const Eigen::Isometry3d& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f m, yaw %.4f deg", p.translation().x(), p.translation().y(),
                p.translation().z(), std::atan2(p.linear()(1, 0), p.linear()(0, 0)) * 180 / M_PI);
  return buf;
}

#ifdef GW_HAVE_DDS
namespace {

dds::RemoteRobotOptions linkOptions(const RemoteOptions& opt) {
  dds::RemoteRobotOptions o;
  o.ns = opt.ns;
  o.stale_s = opt.stale_s;
  o.connect_s = opt.connect_s;  // the first images are awaited as long (frame_wait_s < 0)
  if (opt.keystore.empty()) {
    o.security = dds::securityFromEnvironment();
  } else {
    o.security.keystore = opt.keystore;
    o.security.enclave = opt.enclave;
    o.security.mode = dds::parseSecurityMode(opt.security);
  }
  return o;
}

/// The CLI's view of the shared link (core/middleware/remote_robot_link.hpp).
class DdsServo : public RemoteServo {
 public:
  DdsServo(Engine& engine, const Scene& scene, const RemoteOptions& opt)
      : link_(engine, scene.calibration, linkOptions(opt)) {}
  std::optional<std::string> check() override { return link_.check(); }
  void stopRobot() override { link_.stopRobot(); }
  std::string lastPose() override {
    link_.check();  // the pose of the last frame may still be in the reader
    const auto& wMe = link_.status().wMe;
    return wMe ? poseText(*wMe) : "unknown";
  }
  std::string description() const override { return link_.description(); }

 private:
  dds::RemoteRobotLink link_;
};

}  // namespace

std::unique_ptr<RemoteServo> connectRemoteRobot(Engine& engine, const Scene& scene,
                                                const RemoteOptions& opt) {
  return std::make_unique<DdsServo>(engine, scene, opt);
}
#else
std::unique_ptr<RemoteServo> connectRemoteRobot(Engine&, const Scene&, const RemoteOptions&) {
  throw UsageError("--robot dds: this grasp-cli was built without Cyclone DDS");
}
#endif

}  // namespace gw::cli

#include "servo_remote.hpp"

#include <cmath>
#include <cstdio>

#include "command.hpp"

#ifdef GW_HAVE_DDS
#include "middleware/dds_frame_source.hpp"
#include "middleware/remote_robot.hpp"
#include "middleware/ros_names.hpp"
#endif

namespace gw::cli {

std::string poseText(const Eigen::Isometry3d& p) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.6f %.6f %.6f m, yaw %.4f deg", p.translation().x(), p.translation().y(),
                p.translation().z(), std::atan2(p.linear()(1, 0), p.linear()(0, 0)) * 180 / M_PI);
  return buf;
}

#ifdef GW_HAVE_DDS
namespace {

class DdsServo : public RemoteServo {
 public:
  DdsServo(Engine& engine, const Scene& scene, const RemoteOptions& opt)
      : opt_(opt), start_s_(dds::wallTimeS()) {
    config_ = dds::useLocalConfigUnlessSet();
    participant_ = std::make_shared<dds::Participant>(dds::rosDomainId());
    robot_ = std::make_unique<dds::RemoteRobot>(participant_, opt.ns, opt.stale_s);
    const dds::RobotTopics& t = robot_->topics();
    auto src =
        std::make_unique<dds::DdsFrameSource>(participant_, t.left_image, t.right_image, opt.connect_s);
    source_ = src.get();
    engine.setCalibration(scene.calibration);
    dds::RemoteRobot* robot = robot_.get();
    dds::DdsFrameSource* s = source_;
    engine.setRobotActuator([robot, s] { return robot->makeActuator([s] { return s->lastStampS(); }); });
    engine.setSource(std::move(src));
  }

  std::optional<std::string> check() override {
    const double now = dds::wallTimeS();
    std::optional<std::string> why = robot_->poll(now);
    if (source_->framesPaired() > 0 || robot_->pose()) {  // connected: the state must stay fresh
      source_->setTimeout(opt_.stale_s);
      return why;
    }
    if (now - start_s_ > opt_.connect_s)
      return "no robot: nothing on " + robot_->topics().pose + " and no images within " +
             std::to_string(opt_.connect_s) + " s";
    return std::nullopt;
  }
  void stopRobot() override { robot_->stopRobot(); }
  std::string lastPose() override {
    robot_->poll(dds::wallTimeS());  // the pose of the last frame may still be in the reader
    return robot_->pose() ? poseText(*robot_->pose()) : "unknown";
  }
  std::string description() const override {
    return "robot " + opt_.ns + " over DDS (domain " + std::to_string(participant_->domain()) + ", " +
           config_ + ")";
  }

 private:
  RemoteOptions opt_;
  double start_s_;
  std::string config_;
  std::shared_ptr<dds::Participant> participant_;
  std::unique_ptr<dds::RemoteRobot> robot_;
  dds::DdsFrameSource* source_ = nullptr;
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

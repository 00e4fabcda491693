#include "simulation/simulated_world.hpp"

#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace gw {

SimulatedWorld::SimulatedWorld(Scene scene)
    : scene_(std::move(scene)),
      objects0_(scene_.objects),
      renderer_(std::make_unique<StereoRenderer>(scene_.calibration, scene_.render)),
      robot_(scene_.wMe0, scene_.robot),
      script_enabled_(!scene_.motion.empty()) {}

std::unique_ptr<SimulatedWorld> SimulatedWorld::fromFile(const std::string& path) {
  return std::make_unique<SimulatedWorld>(loadScene(path));
}

std::string SimulatedWorld::description() const {
  return "simulated scene " + (scene_.path.empty() ? scene_.name : scene_.path);
}

void SimulatedWorld::setRenderSettings(const RenderSettings& s) {
  scene_.render = s;
  renderer_ = std::make_unique<StereoRenderer>(scene_.calibration, scene_.render);
}

void SimulatedWorld::advance(double dt) {
  if (!(dt > 0)) return;
  if (!script_enabled_ || scene_.motion.empty()) {
    robot_.step(dt);
    return;
  }
  // Split the step at the script's segment boundaries.
  const MotionScript& m = scene_.motion;
  const double total = m.duration_s();
  double remaining = dt;
  while (remaining > 1e-12) {
    const double t = robot_.time_s();
    double local = (m.repeat && total > 0) ? std::fmod(t, total) : t;
    double boundary = 0, h = remaining;
    for (const auto& seg : m.segments) {
      boundary += seg.duration_s;
      if (local < boundary - 1e-12) {
        h = std::min(remaining, boundary - local);
        break;
      }
    }
    robot_.command(m.at(t + 1e-12));
    robot_.step(h);
    remaining -= h;
  }
}

StereoFrame SimulatedWorld::renderCurrent() const {
  StereoFrame f;
  f.index = std::max(0, index_ - 1);
  f.time_s = robot_.time_s();
  const Eigen::Isometry3d wMe = robot_.pose();
  f.left = renderer_->render(CameraSide::Left, scene_.objects, wMe, static_cast<std::uint64_t>(f.index));
  f.right = renderer_->render(CameraSide::Right, scene_.objects, wMe, static_cast<std::uint64_t>(f.index));
  f.left_name = "simulated left";
  f.right_name = "simulated right";
  f.wMe_truth = wMe;
  return f;
}

std::optional<StereoFrame> SimulatedWorld::next() {
  if (index_ > 0) advance(scene_.frame_interval_s);
  ++index_;
  return renderCurrent();
}

void SimulatedWorld::rewind() {
  robot_.reset(scene_.wMe0);
  scene_.objects = objects0_;
  index_ = 0;
}

void SimulatedWorld::placeObject(std::size_t i, const Placement& where) {
  if (i >= scene_.objects.size())
    throw ParameterError("placeObject: object " + std::to_string(i) + " of " +
                         std::to_string(scene_.objects.size()));
  if (!std::isfinite(where.x_m) || !std::isfinite(where.y_m) || !std::isfinite(where.yaw_rad))
    throw ParameterError("placeObject: the placement must be finite");
  PlanarObject& o = scene_.objects[i];
  o.x_m = where.x_m;
  o.y_m = where.y_m;
  o.yaw_rad = where.yaw_rad;
}

std::optional<std::vector<Ring2d>> SimulatedWorld::projectedObject(CameraSide side, std::size_t i) const {
  if (i >= scene_.objects.size()) return std::nullopt;
  return projectObject(scene_.objects[i], renderer_->cameraPose(side, robot_.pose()),
                       scene_.calibration.camera(side));
}

}  // namespace gw

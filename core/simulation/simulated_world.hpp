#pragma once
// The simulated world: a scene (objects, stereo head), a velocity-controlled
// robot carrying the head, and the renderer -- presented as a FrameSource (the
// stereo-head virtual sensor of fig. 3.5) plus a VelocityRobot (the robot
// actuator, 6.6). The default sensor and actuator of the workbench.
//
// Timing: frame k is rendered at time t_k = k dt (dt = scene.frame_interval_s)
// from the pose wMe(t_k). Each next() after the first first advances the robot
// by dt with the velocity commanded since the previous frame (closed loop: call
// robot().command() between frames), or, when the scene has a scripted motion
// and the script is enabled, with the script's screw (segment boundaries inside
// a step are honoured exactly).
#include <memory>
#include <string>

#include "architecture/frame_source.hpp"
#include "simulation/robot.hpp"
#include "simulation/scene.hpp"
#include "simulation/stereo_renderer.hpp"

namespace gw {

class SimulatedWorld : public FrameSource {
 public:
  explicit SimulatedWorld(Scene scene);
  /// loadScene(path) then the world. InputError naming the file and field.
  static std::unique_ptr<SimulatedWorld> fromFile(const std::string& path);

  std::string description() const override;
  bool isStereo() const override { return true; }
  int frameCount() const override { return -1; }
  std::optional<StereoFrame> next() override;
  /// Robot back to the initial pose, time 0, frame 0 (same noise as the first run).
  void rewind() override;
  std::optional<StereoCalibration> calibration() const override { return scene_.calibration; }

  /// The frame at the current pose and time, without advancing (index = next index - 1).
  StereoFrame renderCurrent() const;
  /// Advances the robot by dt_s (script or held command) without rendering.
  void advance(double dt_s);

  SimulatedRobot& robot() { return robot_; }
  const SimulatedRobot& robot() const { return robot_; }
  const Scene& scene() const { return scene_; }
  /// Replaces the render settings (GUI tuning); the next frame uses them.
  void setRenderSettings(const RenderSettings& s);
  const StereoRenderer& renderer() const { return *renderer_; }

  /// Scripted motion (scene "motion") drives the robot when enabled (default:
  /// enabled iff the scene has a script). A closed loop disables it.
  void setScriptEnabled(bool on) { script_enabled_ = on; }
  bool scriptEnabled() const { return script_enabled_; }

  /// Moves object `i` on its plane (the squeeze of a closing gripper,
  /// pipeline/loop_execution.hpp); rewind() puts every object back where the scene has it.
  /// ParameterError for an index out of range or a non-finite placement.
  void placeObject(std::size_t i, const Placement& where);

  /// Exact projection of object `i` in camera `side` at the current pose (ground truth).
  std::optional<std::vector<Ring2d>> projectedObject(CameraSide side, std::size_t i) const;
  int nextIndex() const { return index_; }

 private:
  Scene scene_;
  std::vector<PlanarObject> objects0_;  ///< the scene's objects as loaded (rewind)
  std::unique_ptr<StereoRenderer> renderer_;
  SimulatedRobot robot_;
  int index_ = 0;
  bool script_enabled_ = false;
};

}  // namespace gw

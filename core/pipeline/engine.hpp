#pragma once
// The Engine: runs the behavior of thesis fig. 3.6 on any FrameSource and, for a
// simulated scene, closes the loop of fig. 3.5 (stereo head -> behavior -> robot).
//
//   step():      acquire the next frame, run perception on both images, grasp
//                search/tracking on the left, external tracking on the right,
//                the target generator and the control law; on a simulated scene
//                the robot actuator then moves the gripper with the velocity screw
//                for one frame period.
//   reprocess(): re-run the CURRENT frame with the current parameters (tuning);
//                the behavior state (tracking, smoothing) is restored to what it
//                was before this frame first ran, and the robot does not move.
//
// Thread use: one Engine per thread; the GUI calls it from a worker thread and
// keeps the returned shared_ptr<const FrameResult> (immutable) for its history.
// Errors: bad files throw InputError; parameter problems ParameterError; the
// outcome of each frame (no object, lost tracking, stopped control) is in the
// FrameResult, never an exception.
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "architecture/component.hpp"
#include "architecture/frame_source.hpp"
#include "camera/camera_model.hpp"
#include "common/parameters.hpp"
#include "pipeline/frame_result.hpp"
#include "target/landmark.hpp"

namespace gw {

class Engine {
 public:
  Engine();  ///< all stage parameters registered, defaults
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  /// One merged set; groups "perception", "grasp", "tracking", "target", "control".
  ParameterSet& parameters();
  const ParameterSet& parameters() const;

  /// Any source: sim world, sequence, image, video, camera. Resets the behavior.
  void setSource(std::unique_ptr<FrameSource> src);
  /// The behavior on any source's frames with no robot commanded (grasp-cli track): a
  /// simulated world plays its own script (its robot and object move as the scene says),
  /// nothing is connected to the behavior's velocity. Resets the behavior.
  void observeSource(std::unique_ptr<FrameSource> src);
  /// A simulated world + robot from a scene file (closed loop). InputError on a bad file.
  void openScene(const std::string& scene_json);
  const FrameSource* source() const;

  /// Declares the robot remote (thesis 3.1.2, fig. 3.4): when the source is not a simulated
  /// world, the task gets the actuator `make()` returns (e.g. the DDS output proxy of a robot
  /// in another process, core/middleware/remote_robot.hpp), named "robot" with the input
  /// "velocity", connected to the behavior's "velocity" like the in-process robot. Applies to
  /// the next setSource(); an empty function: no robot (the default).
  void setRobotActuator(std::function<std::unique_ptr<Actuator>()> make);

  /// Calibration used by the target generator and the control law for non-simulated
  /// stereo sources (a scene brings its own). Without one, only perception and
  /// grasp search/tracking run.
  void setCalibration(const StereoCalibration& calib);
  const std::optional<StereoCalibration>& calibration() const;

  /// Landmark segment for the target generator (e.g. loadLandmark(calib file)); without
  /// one, the default landmark of the "target" parameters (landmark_depth_m ...) is used.
  void setLandmark(std::optional<LandmarkSegment> lm);
  const std::optional<LandmarkSegment>& landmark() const;

  std::shared_ptr<const FrameResult> step();        ///< nullptr when the source has no more frames
  std::shared_ptr<const FrameResult> reprocess();   ///< nullptr when no frame was acquired yet
  std::shared_ptr<const FrameResult> last() const;  ///< last result (nullptr before the first step)

  /// Keeps the images and the behavior state before each of the last `frames`
  /// frames (0 = none, the default) so that reprocessFrame() can re-run them.
  /// The images are shared with the FrameResults, so the extra memory is the state.
  void setKeptFrames(int frames);
  /// Re-runs an earlier frame with the current parameters, from the behavior state
  /// it had then (what-if tuning while stepping back). The live state, the robot and
  /// last() are left exactly as they were; the current frame gives reprocess().
  /// nullptr when the frame is not kept (older than setKeptFrames() frames, or never run).
  std::shared_ptr<const FrameResult> reprocessFrame(int frame_index);

  /// Called from the engine's thread after each GA generation while the contour
  /// representation is the GA polygon (contour index, history so far); false cancels the GA.
  void setContourProgress(ContourGaProgress progress);

  void reset();           ///< rewind the source, clear tracking state
  bool finished() const;  ///< end of a finite source / converged / stopped for good

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gw

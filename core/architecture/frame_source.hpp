#pragma once
// The output interface shared by every image source (thesis 4.1:
// "two gray images acquired simultaneously + calibration data"). The simulated
// stereo head, stereo/mono image-sequence folders, video files and live cameras
// all implement FrameSource, so the behavior runs unchanged on any of them.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "camera/camera_model.hpp"

namespace gw {

/// One acquisition. Images are 8-bit gray (converted by the source if needed).
struct StereoFrame {
  int index = 0;      ///< frame number from 0
  double time_s = 0;  ///< acquisition time since the start of the source
  cv::Mat left;       ///< CV_8UC1, never empty when the frame is usable
  cv::Mat right;      ///< CV_8UC1, empty for a mono source
  /// CV_8UC3 BGR when a mono source read a colour file (SingleImageSource, MonoSequenceSource),
  /// else empty. The
  /// perception then runs on it (its colour segmentation, as `grasp-cli search` does); `left`
  /// stays the gray image the viewers and the stereo path use.
  cv::Mat left_colour;
  std::string left_name;  ///< file name / "camera 0" / "simulated", for messages
  std::string right_name;
  /// Problems with this frame (unreadable file, size mismatch...). A frame with
  /// errors and an empty `left` must be skipped by the behavior; the sequence goes on.
  std::vector<std::string> errors;
  /// Ground-truth end-effector pose wMe at acquisition (simulated scenes, and
  /// sequences rendered by `grasp-cli render` that carry a poses.csv).
  std::optional<Eigen::Isometry3d> wMe_truth;

  bool usable() const { return !left.empty(); }
  bool stereo() const { return !right.empty(); }
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// Human-readable description ("simulated scene samples/scenes/wrench.json").
  virtual std::string description() const = 0;
  /// True if frames carry a right image.
  virtual bool isStereo() const = 0;
  /// Number of frames, or -1 when unknown/unbounded (cameras, simulation).
  virtual int frameCount() const = 0;
  /// Acquires the next frame; std::nullopt at the end of a finite source.
  virtual std::optional<StereoFrame> next() = 0;
  /// Random access for finite sources (stepping back in the GUI); default: unsupported.
  virtual bool seekable() const { return false; }
  virtual std::optional<StereoFrame> frame(int /*index*/) { return std::nullopt; }
  /// Restarts from frame 0.
  virtual void rewind() = 0;
  /// Calibration data of the head (thesis 4.1), when the source knows
  /// it (simulated scenes, folders with a calibration file); std::nullopt otherwise.
  virtual std::optional<StereoCalibration> calibration() const { return std::nullopt; }
};

}  // namespace gw

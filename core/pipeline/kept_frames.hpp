#pragma once
// The frame history the workbench steps back through (Engine::setKeptFrames and
// Engine::reprocessFrame): for each of the last N frames, its images and everything the
// behavior had before the frame ran, so that re-running it from there gives what the frame
// would have given with the current parameters.
#include <Eigen/Geometry>
#include <deque>
#include <optional>
#include <vector>

#include "architecture/frame_source.hpp"
#include "pipeline/behavior_stages.hpp"
#include "target/landmark.hpp"

namespace gw {

/// One kept frame: its images and the engine's state before it ran.
struct KeptFrame {
  StereoFrame frame;
  BehaviorState before;                              ///< the behavior's state
  std::optional<Eigen::Isometry3d> wMe_star_before;  ///< the simulation's desired pose
  std::optional<LandmarkSegment> landmark_before;    ///< the landmark `before` was given
};

/// The last capacity() frames, oldest first; the oldest is dropped when a frame is kept over
/// the capacity. A frame kept again under the same index (a source that repeats an index,
/// e.g. a single image) replaces the earlier one and becomes the newest.
class KeptFrames {
 public:
  /// Keeps at most `frames` frames (negative: 0, nothing kept); drops the oldest over it.
  void setCapacity(int frames);
  int capacity() const { return capacity_; }
  std::size_t size() const { return frames_.size(); }
  bool empty() const { return frames_.empty(); }

  /// Keeps `k` (nothing when the capacity is 0).
  void keep(KeptFrame k);
  /// The frame of index `frame_index`; nullptr when it is not kept (dropped or never kept).
  const KeptFrame* find(int frame_index) const;
  /// The indices kept, oldest first.
  std::vector<int> indices() const;
  void clear() { frames_.clear(); }

 private:
  void dropOverCapacity();
  std::deque<KeptFrame> frames_;
  int capacity_ = 0;
};

}  // namespace gw

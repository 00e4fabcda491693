#pragma once
// The kept history of processed frames (the workbench steps back through it and
// re-runs earlier frames with new parameters). Bounded by a frame count and a
// byte budget: after each add() the oldest frames are dropped while the history
// holds more than `max_frames` frames or more than `budget_bytes` bytes (the
// newest frame is always kept). Each entry remembers the parameter revision it
// was computed with, so a frame computed with older parameters is "stale".
#include <cstddef>
#include <deque>
#include <memory>

#include "pipeline/frame_result.hpp"

namespace gw {

using FramePtr = std::shared_ptr<const FrameResult>;

/// Approximate memory held by one result, bytes: sizeof(FrameResult) + the gray
/// images and the binarized masks (rows*cols*elemSize) + 12 bytes per histogram bin
/// + the contour points (16 bytes each) and their reference indices (4 bytes each)
/// of both perceptions + the curvature samples (8 bytes each) + sizeof(Grasp) per
/// candidate of the left search.
std::size_t estimateFrameBytes(const FrameResult& f);

class FrameHistory {
 public:
  /// Sets the bounds (max_frames is at least 1); they apply from the next add().
  void setBudget(std::size_t budget_bytes, int max_frames);
  std::size_t budgetBytes() const { return budget_bytes_; }
  int maxFrames() const { return max_frames_; }

  /// Adds a result computed with parameter revision `revision`. A re-run
  /// (f->reprocessed) replaces the kept entry of the same frame_index (the newest one
  /// with that index); otherwise the result is appended. Then trims the oldest
  /// entries. Returns the position of `f` after trimming (0 when nothing is older).
  int add(const FramePtr& f, int revision);
  void clear();

  int size() const { return static_cast<int>(frames_.size()); }
  bool empty() const { return frames_.empty(); }
  const FramePtr& at(int i) const { return frames_.at(static_cast<std::size_t>(i)); }
  const FramePtr& back() const { return frames_.back(); }
  const FramePtr& front() const { return frames_.front(); }
  const std::deque<FramePtr>& frames() const { return frames_; }
  /// Position of the entry with this frame index, -1 when not kept.
  int find(int frame_index) const;
  int revisionAt(int i) const { return revisions_.at(static_cast<std::size_t>(i)); }
  /// Sum of estimateFrameBytes() over the kept entries.
  std::size_t bytes() const { return bytes_; }

 private:
  void trim(int& shown);
  std::deque<FramePtr> frames_;
  std::deque<int> revisions_;
  std::size_t bytes_ = 0;
  std::size_t budget_bytes_ = 512u << 20;
  int max_frames_ = 500;
};

}  // namespace gw

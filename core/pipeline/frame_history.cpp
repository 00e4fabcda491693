#include "pipeline/frame_history.hpp"

#include <algorithm>

namespace gw {
namespace {

std::size_t matBytes(const cv::Mat& m) { return m.empty() ? 0 : m.total() * m.elemSize(); }

std::size_t perceptionBytes(const PerceptionResult& p) {
  std::size_t n = matBytes(p.binarization.mask) + p.binarization.histogram.size() * 12;
  // The floor model's images (a 1024 x 1024 view: 4 MB of distance, 12 MB of floor surface).
  const FloorSegmentationResult& fs = p.segmentation.floor;
  n += matBytes(fs.mask) + matBytes(fs.model.distance) + matBytes(fs.model.floor_lab) +
       matBytes(fs.model.shadow) + matBytes(fs.model.lab);
  n += p.walls.top_outline_px.size() * sizeof(cv::Point2d);
  for (const auto& o : p.objects)
    for (const auto& c : o.contours)
      n += c.points.size() * sizeof(cv::Point2d) + c.reference.size() * sizeof(int);
  return n;
}

}  // namespace

std::size_t estimateFrameBytes(const FrameResult& f) {
  std::size_t n =
      sizeof(FrameResult) + matBytes(f.left_gray) + matBytes(f.right_gray) + matBytes(f.left_colour);
  n += perceptionBytes(f.left_perception) + perceptionBytes(f.right_perception);
  for (const auto& c : f.left_search.curvature_deg) n += c.size() * sizeof(double);
  n += f.left_search.grasps.size() * sizeof(Grasp);
  return n;
}

void FrameHistory::setBudget(std::size_t budget_bytes, int max_frames) {
  budget_bytes_ = budget_bytes;
  max_frames_ = std::max(1, max_frames);
}

int FrameHistory::add(const FramePtr& f, int revision) {
  int shown = -1;
  if (f->reprocessed)
    for (int i = size() - 1; i >= 0; --i)
      if (frames_[static_cast<std::size_t>(i)]->frame_index == f->frame_index) {
        shown = i;
        break;
      }
  if (shown >= 0) {
    bytes_ -= estimateFrameBytes(*frames_[static_cast<std::size_t>(shown)]);
    frames_[static_cast<std::size_t>(shown)] = f;
    revisions_[static_cast<std::size_t>(shown)] = revision;
  } else {
    frames_.push_back(f);
    revisions_.push_back(revision);
    shown = size() - 1;
  }
  bytes_ += estimateFrameBytes(*f);
  trim(shown);
  return std::max(shown, 0);
}

void FrameHistory::trim(int& shown) {
  while (frames_.size() > 1 && (size() > max_frames_ || bytes_ > budget_bytes_)) {
    bytes_ -= estimateFrameBytes(*frames_.front());
    frames_.pop_front();
    revisions_.pop_front();
    --shown;
  }
}

void FrameHistory::clear() {
  frames_.clear();
  revisions_.clear();
  bytes_ = 0;
}

int FrameHistory::find(int frame_index) const {
  for (int i = 0; i < size(); ++i)
    if (frames_[static_cast<std::size_t>(i)]->frame_index == frame_index) return i;
  return -1;
}

}  // namespace gw

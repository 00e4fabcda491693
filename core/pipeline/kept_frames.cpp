#include "pipeline/kept_frames.hpp"

#include <algorithm>

namespace gw {

void KeptFrames::setCapacity(int frames) {
  capacity_ = std::max(0, frames);
  dropOverCapacity();
}

void KeptFrames::keep(KeptFrame k) {
  if (capacity_ == 0) return;
  const int index = k.frame.index;
  frames_.erase(std::remove_if(frames_.begin(), frames_.end(),
                               [index](const KeptFrame& f) { return f.frame.index == index; }),
                frames_.end());
  frames_.push_back(std::move(k));
  dropOverCapacity();
}

const KeptFrame* KeptFrames::find(int frame_index) const {
  const auto it = std::find_if(frames_.begin(), frames_.end(),
                               [frame_index](const KeptFrame& f) { return f.frame.index == frame_index; });
  return it == frames_.end() ? nullptr : &*it;
}

std::vector<int> KeptFrames::indices() const {
  std::vector<int> v;
  v.reserve(frames_.size());
  for (const KeptFrame& f : frames_) v.push_back(f.frame.index);
  return v;
}

void KeptFrames::dropOverCapacity() {
  while (static_cast<int>(frames_.size()) > capacity_) frames_.pop_front();
}

}  // namespace gw

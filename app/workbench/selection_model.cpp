#include "selection_model.hpp"

#include "playback_controller.hpp"

namespace gw::app {

SelectionModel::SelectionModel(const PlaybackController* playback, QObject* parent)
    : QObject(parent), playback_(playback) {}

int SelectionModel::selectedGraspIndex() const {
  return selected_on_ == playback_->shownFrameSerial() ? selected_grasp_ : -1;
}

void SelectionModel::setHighlightedPoint(int contour, int index) {
  if (contour == hl_contour_ && index == hl_index_) return;
  hl_contour_ = contour;
  hl_index_ = index;
  emit highlightChanged(contour, index);
}

void SelectionModel::setSelectedGraspIndex(int index) {
  if (index == selectedGraspIndex()) return;
  selected_grasp_ = index;
  selected_on_ = playback_->shownFrameSerial();
  emit selectedGraspChanged(index);
}

}  // namespace gw::app

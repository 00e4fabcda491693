#pragma once
// The workbench's view state (not saved with the parameters, not undoable): the
// cross-highlighted contour point and the grasp the user selected in the shown frame.
// The selection belongs to the frame it was made on: it reads -1 (the search's own
// selection) once another frame is shown, because it records the playback's shown-frame
// serial, not because a frameChanged() receiver reset it first.
#include <QObject>
#include <cstdint>

namespace gw::app {

class PlaybackController;

class SelectionModel : public QObject {
  Q_OBJECT
 public:
  explicit SelectionModel(const PlaybackController* playback, QObject* parent = nullptr);

  int highlightContour() const { return hl_contour_; }
  int highlightIndex() const { return hl_index_; }
  /// The grasp selected on the shown frame; -1 = the search's own selection (nothing
  /// selected, or selected on a frame no longer shown).
  int selectedGraspIndex() const;

 public slots:
  void setHighlightedPoint(int contour, int index);
  void setSelectedGraspIndex(int index);

 signals:
  void highlightChanged(int contour, int index);
  void selectedGraspChanged(int index);

 private:
  const PlaybackController* playback_;
  int hl_contour_ = -1, hl_index_ = -1;
  int selected_grasp_ = -1;
  std::uint64_t selected_on_ = 0;  ///< PlaybackController::shownFrameSerial() of the selection
};

}  // namespace gw::app

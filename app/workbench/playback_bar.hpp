#pragma once
// The playback tool bar: restart, step back, run/pause, step forward and loop
// (the Playback menu's actions), the frame to jump to, the history slider (one
// step per kept frame), speed and frame rate, undo and redo.
#include <QToolBar>

#include "session.hpp"

class QSlider;
class QSpinBox;

namespace gw::app {

struct PlaybackActions {
  QAction* restart = nullptr;
  QAction* back = nullptr;
  QAction* play = nullptr;
  QAction* forward = nullptr;
  QAction* loop = nullptr;
  QAction* undo = nullptr;
  QAction* redo = nullptr;
};

class PlaybackBar : public QToolBar {
  Q_OBJECT
 public:
  PlaybackBar(Session* session, const PlaybackActions& actions, QWidget* parent = nullptr);

 private:
  void addFrameControls();
  void addRateControls();
  void showFrame(const FramePtr& f);

  Session* session_;
  QSpinBox* frame_box_ = nullptr;
  QSlider* frame_slider_ = nullptr;
};

}  // namespace gw::app

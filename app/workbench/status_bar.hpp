#pragma once
// The workbench's status bar: the shown frame (index / length, kept frames, re-run,
// stale parameters), the stage timings, the tracking and control status, the robot
// (in-process, or DDS with its connection state: connected / waiting / stale), a
// progress bar with Cancel for long runs, and errors for 8 s.
#include <QStatusBar>

#include "session.hpp"

class QLabel;
class QProgressBar;
class QToolButton;

namespace gw::app {

class WorkbenchStatusBar : public QStatusBar {
  Q_OBJECT
 public:
  explicit WorkbenchStatusBar(Session* session, QWidget* parent = nullptr);
  /// "frame label | timings | tracking" (tests).
  QString text() const;
  /// statusText() of the robot choice and its connection state (robot_choice.hpp).
  QString robotText() const;

 private:
  void showFrame(const FramePtr& f);
  void showProgress(int done, int total);
  void showRobot();

  Session* session_;
  QLabel* frame_label_ = nullptr;
  QLabel* timing_label_ = nullptr;
  QLabel* tracking_label_ = nullptr;
  QLabel* robot_label_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QToolButton* cancel_ = nullptr;
};

}  // namespace gw::app

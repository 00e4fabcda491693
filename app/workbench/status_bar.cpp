#include "status_bar.hpp"

#include "pipeline/loop_execution.hpp"

#include <QLabel>
#include <QProgressBar>
#include <QToolButton>

namespace gw::app {

WorkbenchStatusBar::WorkbenchStatusBar(Session* session, QWidget* parent)
    : QStatusBar(parent), session_(session) {
  setObjectName("statusBar");
  frame_label_ = new QLabel(tr("no frame"), this);
  timing_label_ = new QLabel(this);
  tracking_label_ = new QLabel(this);
  robot_label_ = new QLabel(this);
  robot_label_->setObjectName("robotStatus");
  // Long texts are cut, never widen the window (it must fit a 1366 px screen).
  for (QLabel* l : {timing_label_, tracking_label_})
    l->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  progress_ = new QProgressBar(this);
  progress_->setMaximumWidth(180);
  progress_->setVisible(false);
  cancel_ = new QToolButton(this);
  cancel_->setText(tr("Cancel"));
  cancel_->setVisible(false);
  PlaybackController* playback = session_->playback();
  connect(cancel_, &QToolButton::clicked, playback, &PlaybackController::cancelWork);
  addPermanentWidget(robot_label_);
  addPermanentWidget(tracking_label_);
  addPermanentWidget(timing_label_);
  addPermanentWidget(frame_label_);
  addPermanentWidget(progress_);
  addPermanentWidget(cancel_);
  connect(playback, &PlaybackController::progress, this, &WorkbenchStatusBar::showProgress);
  connect(playback, &PlaybackController::frameChanged, this, &WorkbenchStatusBar::showFrame);
  connect(session_, &Session::robotChoiceChanged, this, &WorkbenchStatusBar::showRobot);
  connect(session_, &Session::robotStatusChanged, this, &WorkbenchStatusBar::showRobot);
  showRobot();
  connect(session_, &Session::logMessage, this, [this](LogLevel l, const QString& m) {
    if (l == LogLevel::Error) showMessage(m, 8000);
  });
}

void WorkbenchStatusBar::showProgress(int done, int total) {
  progress_->setVisible(total != 0);
  cancel_->setVisible(total != 0);
  if (total > 0) {
    progress_->setRange(0, total);
    progress_->setValue(done);
    progress_->setFormat(tr("frame %v / %m"));
  } else if (total < 0) {  // unknown length: a busy bar
    progress_->setRange(0, 0);
    progress_->setFormat(tr("%1 frames").arg(done));
  }
}

void WorkbenchStatusBar::showFrame(const FramePtr& f) {
  if (!f) {
    frame_label_->setText(tr("no frame"));
    timing_label_->clear();
    tracking_label_->clear();
    return;
  }
  const PlaybackController* playback = session_->playback();
  const int total = session_->sourceFrameCount();
  frame_label_->setText(
      tr("frame %1%2 · %3 kept%4")
          .arg(f->frame_index)
          .arg(total > 0 ? QStringLiteral(" / %1").arg(total) : QString())
          .arg(playback->historySize())
          .arg(f->reprocessed ? tr(" · re-run") : QString()) +
      (playback->currentFrameStale() ? tr(" · earlier parameters (F5 re-runs)") : QString()));
  const StageTimings& t = f->timings;
  timing_label_->setText(
      tr("source %1 · perception %2 + %3 · grasp %4 · control %5 · total %6 ms")
          .arg(t.source_ms, 0, 'f', 1)
          .arg(t.perception_left_ms, 0, 'f', 1)
          .arg(t.perception_right_ms, 0, 'f', 1)
          .arg(t.tracking_ms, 0, 'f', 1)
          .arg(t.control_ms, 0, 'f', 1)
          .arg(t.total_ms, 0, 'f', 1) +
      (f->left_perception.working_scale < 1
           ? tr(" · perceived at scale %1").arg(f->left_perception.working_scale, 0, 'f', 3)
           : QString()));
  const ImageGrasp& g = f->grasp[0];
  QString track = g.status.empty() ? tr("no grasp") : QString::fromStdString(g.status);
  if (f->control_ran) track += QStringLiteral(" · ") + QString::fromStdString(f->control.reason_text);
  const bool warn = f->control_ran && !f->control.dof_warning.empty();  // 6 d.o.f. on a 4-d.o.f. translation
  if (warn) track += tr(" · WARNING: %1").arg(QString::fromStdString(f->control.dof_warning));
  if (f->execution)  // the grasp closed at convergence (servo_execute)
    track += tr(" · grasp %1").arg(QString::fromStdString(executionSummary(*f->execution)));
  tracking_label_->setText(track);
  tracking_label_->setStyleSheet(g.valid && !warn ? QString() : QStringLiteral("color: #b00000"));
}

void WorkbenchStatusBar::showRobot() {
  const RobotLinkInfo& info = session_->robotStatus();
  robot_label_->setText(statusText(session_->robotChoice(), info));
  QString tip = info.description;
  if (info.stopped() && !info.reason.isEmpty()) tip += (tip.isEmpty() ? "" : "\n") + info.reason;
  if (!info.robot_state.isEmpty()) tip += tr("\nrobot says: %1").arg(info.robot_state);
  robot_label_->setToolTip(tip);
  const bool bad = info.stopped() || info.state == RobotLinkInfo::State::NotUsed;
  robot_label_->setStyleSheet(bad ? QStringLiteral("color: #b00000") : QString());
}

QString WorkbenchStatusBar::robotText() const { return robot_label_->text(); }

QString WorkbenchStatusBar::text() const {
  return frame_label_->text() + " | " + timing_label_->text() + " | " + tracking_label_->text();
}

}  // namespace gw::app

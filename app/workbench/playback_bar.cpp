#include "playback_bar.hpp"

#include <QComboBox>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>

namespace gw::app {

PlaybackBar::PlaybackBar(Session* session, const PlaybackActions& a, QWidget* parent)
    : QToolBar(tr("Playback"), parent), session_(session) {
  setObjectName("playbackToolbar");
  addAction(a.restart);
  addAction(a.back);
  addAction(a.play);
  addAction(a.forward);
  addAction(a.loop);
  addSeparator();
  addFrameControls();
  addSeparator();
  addRateControls();
  addSeparator();
  addAction(a.undo);
  addAction(a.redo);
  connect(session_->playback(), &PlaybackController::frameChanged, this, &PlaybackBar::showFrame);
}

void PlaybackBar::addFrameControls() {
  PlaybackController* playback = session_->playback();
  addWidget(new QLabel(tr(" frame "), this));
  frame_box_ = new QSpinBox(this);
  frame_box_->setRange(0, 1000000);
  frame_box_->setKeyboardTracking(false);
  frame_box_->setToolTip(tr("Jump to a frame (kept frames show exactly what was computed then)"));
  addWidget(frame_box_);
  connect(frame_box_, &QSpinBox::valueChanged, playback, [playback](int v) {
    const FramePtr f = playback->currentFrame();
    if (!f || f->frame_index != v) playback->jumpToFrame(v);
  });
  frame_slider_ = new QSlider(Qt::Horizontal, this);
  frame_slider_->setMinimumWidth(160);
  frame_slider_->setToolTip(tr("History of processed frames"));
  addWidget(frame_slider_);
  connect(frame_slider_, &QSlider::valueChanged, playback, &PlaybackController::jumpToHistoryIndex);
  connect(playback, &PlaybackController::historyChanged, this, [this, playback] {
    QSignalBlocker b(frame_slider_);
    frame_slider_->setRange(0, std::max(0, playback->historySize() - 1));
  });
}

void PlaybackBar::addRateControls() {
  PlaybackController* playback = session_->playback();
  addWidget(new QLabel(tr(" speed "), this));
  auto* speed = new QComboBox(this);
  for (double s : {0.25, 0.5, 1.0, 2.0, 4.0}) speed->addItem(QStringLiteral("%1x").arg(s), s);
  speed->setCurrentIndex(2);
  connect(speed, &QComboBox::activated, playback,
          [playback, speed](int i) { playback->setSpeed(speed->itemData(i).toDouble()); });
  addWidget(speed);
  addWidget(new QLabel(tr(" fps "), this));
  auto* fps = new QSpinBox(this);
  fps->setRange(1, 120);
  fps->setValue(static_cast<int>(playback->fps()));
  connect(fps, &QSpinBox::valueChanged, playback, [playback](int v) { playback->setFps(v); });
  addWidget(fps);
}

void PlaybackBar::showFrame(const FramePtr& f) {
  if (!f) return;
  QSignalBlocker b1(frame_box_), b2(frame_slider_);
  frame_box_->setValue(f->frame_index);
  frame_slider_->setValue(session_->playback()->currentHistoryIndex());
}

}  // namespace gw::app

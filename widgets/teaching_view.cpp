#include "widgets/teaching_view.hpp"

#include <QMouseEvent>
#include <cmath>

namespace gw::widgets {

namespace {
constexpr double kGrabRadiusScreenPx = 12;
}

TeachingView::TeachingView(QWidget* parent) : ImageView(parent) { setMouseTracking(true); }

void TeachingView::setHandles(QPointF p1_px, QPointF p2_px, bool shown) {
  handles_[0] = p1_px;
  handles_[1] = p2_px;
  shown_ = shown;
}

void TeachingView::focusOn(QRectF rect_px) {
  focus_ = rect_px;
  applyFocus();
}

void TeachingView::applyFocus() {
  if (focus_.isEmpty() || width() <= 0 || height() <= 0) return;
  const QRectF r = focus_.adjusted(-0.25 * focus_.width() - 10, -0.25 * focus_.height() - 10,
                                   0.25 * focus_.width() + 10, 0.25 * focus_.height() + 10);
  const double z = std::min(width() / r.width(), height() / r.height());
  setView(z, QPointF(width() / 2.0, height() / 2.0) - r.center() * z);
}

void TeachingView::resizeEvent(QResizeEvent* e) {
  ImageView::resizeEvent(e);
  applyFocus();
}

void TeachingView::setDrawMode(bool on) {
  draw_mode_ = on;
  setCursor(on ? Qt::CrossCursor : Qt::ArrowCursor);
}

void TeachingView::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton && draw_mode_) {
    emit vertexAdded(toImage(e->position()));
    return;
  }
  if (e->button() == Qt::LeftButton && shown_) {
    int best = -1;
    double bd = kGrabRadiusScreenPx;
    for (int i = 0; i < 2; ++i) {
      const QPointF s = handles_[i] * zoom() + offset();
      const double d = std::hypot(s.x() - e->position().x(), s.y() - e->position().y());
      if (d <= bd) bd = d, best = i;
    }
    if (best >= 0) {
      dragged_ = best;
      setCursor(Qt::ClosedHandCursor);
      return;
    }
  }
  ImageView::mousePressEvent(e);
}

void TeachingView::mouseMoveEvent(QMouseEvent* e) {
  if (dragged_ >= 0) {
    emit pointDragged(dragged_, toImage(e->position()));
    return;
  }
  ImageView::mouseMoveEvent(e);
}

void TeachingView::mouseReleaseEvent(QMouseEvent* e) {
  if (dragged_ >= 0) {
    const int h = dragged_;
    dragged_ = -1;
    unsetCursor();
    emit dragFinished(h);
    return;
  }
  if (draw_mode_) return;
  ImageView::mouseReleaseEvent(e);
}

void TeachingView::mouseDoubleClickEvent(QMouseEvent* e) {
  if (draw_mode_) {
    emit polygonFinished();
    return;
  }
  focus_ = QRectF();  // double click: the whole image, as ImageView
  ImageView::mouseDoubleClickEvent(e);
}

}  // namespace gw::widgets

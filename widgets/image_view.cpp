#include "widgets/image_view.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <cmath>

namespace gw::widgets {

ImageView::ImageView(QWidget* parent) : QWidget(parent) {
  setMouseTracking(true);
  setMinimumSize(160, 120);
  setFocusPolicy(Qt::ClickFocus);
  for (const LayerInfo& l : standardLayers()) visible_[QString::fromLatin1(l.id)] = l.default_visible;
  QPalette pal = palette();
  pal.setColor(QPalette::Window, QColor(48, 48, 52));
  setPalette(pal);
  setAutoFillBackground(true);
}

void ImageView::setImage(const QImage& image) {
  const bool size_changed = image.size() != image_.size();
  // Once per frame here instead of on every paint: the raster engine converts any
  // other format (e.g. the camera's Grayscale8) before scaling it.
  image_ = image.isNull() || image.format() == QImage::Format_RGB32 ||
                   image.format() == QImage::Format_ARGB32_Premultiplied
               ? image
               : image.convertToFormat(image.hasAlphaChannel() ? QImage::Format_ARGB32_Premultiplied
                                                               : QImage::Format_RGB32);
  if (size_changed && fit_) fitToWindow();
  update();
}

void ImageView::setLayers(std::vector<OverlayLayer> layers) {
  layers_ = std::move(layers);
  update();
}

void ImageView::setLayerVisible(const QString& id, bool visible) {
  visible_[id] = visible;
  update();
}

bool ImageView::layerVisible(const QString& id) const {
  auto it = visible_.find(id);
  return it == visible_.end() ? true : it->second;
}

void ImageView::setHighlight(std::optional<QPointF> p_px) {
  highlight_ = p_px;
  update();
}

void ImageView::setView(double zoom, QPointF offset) {
  zoom_ = std::clamp(zoom, 0.02, 64.0);
  offset_ = offset;
  fit_ = false;
  update();
  emit viewChanged();
}

void ImageView::fitToWindow() {
  fit_ = true;
  if (image_.isNull() || width() <= 0 || height() <= 0) return;
  zoom_ = std::min(width() / double(image_.width()), height() / double(image_.height()));
  offset_ = QPointF((width() - image_.width() * zoom_) / 2, (height() - image_.height() * zoom_) / 2);
  update();
  emit viewChanged();
}

void ImageView::zoomBy(double factor, QPointF anchor) {
  const QPointF img = toImage(anchor);
  const double z = std::clamp(zoom_ * factor, 0.02, 64.0);
  setView(z, anchor - img * z);
}

void ImageView::resizeEvent(QResizeEvent*) {
  if (fit_) fitToWindow();
}

void ImageView::wheelEvent(QWheelEvent* e) {
  const double steps = e->angleDelta().y() / 120.0;
  zoomBy(std::pow(1.25, steps), e->position());
  e->accept();
}

void ImageView::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton || e->button() == Qt::MiddleButton) {
    dragging_ = true;
    drag_start_ = press_pos_ = e->position();
    offset_start_ = offset_;
  }
}

void ImageView::mouseMoveEvent(QMouseEvent* e) {
  if (dragging_ && (e->position() - press_pos_).manhattanLength() > 3) {
    setView(zoom_, offset_start_ + (e->position() - drag_start_));
    setCursor(Qt::ClosedHandCursor);
  }
  const QPointF p = toImage(e->position());
  int value = -1;
  const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
  if (!image_.isNull() && x >= 0 && y >= 0 && x < image_.width() && y < image_.height())
    value = qGray(image_.pixel(x, y));
  emit pixelHovered(p, value);
}

void ImageView::mouseReleaseEvent(QMouseEvent* e) {
  if (dragging_ && (e->position() - press_pos_).manhattanLength() <= 3 && e->button() == Qt::LeftButton)
    emit clicked(toImage(e->position()));
  dragging_ = false;
  unsetCursor();
}

void ImageView::mouseDoubleClickEvent(QMouseEvent*) { fitToWindow(); }

namespace {
QPen cosmetic(const OverlayShape& s) {
  QPen pen(s.color, s.width_px);
  pen.setCosmetic(true);
  if (s.dashed) pen.setStyle(Qt::DashLine);
  return pen;
}

/// The vertices of a long polyline that lie at least min_px (screen) from the previous
/// kept one, plus the last: the stroke of a contour of ~1000 one-pixel steps costs far
/// more than the picture gains at fit-to-window zoom (the shape moves < min_px / 2).
const QVector<QPointF>& decimated(const QVector<QPointF>& pts, const QTransform& t, double min_px,
                                  QVector<QPointF>& buf) {
  if (pts.size() < 64 || min_px <= 0) return pts;
  const double sx = std::hypot(t.m11(), t.m12()), sy = std::hypot(t.m21(), t.m22());
  const double d2 = min_px * min_px;
  buf.clear();
  buf.reserve(pts.size());
  buf.push_back(pts.front());
  QPointF last = pts.front();
  for (qsizetype i = 1; i + 1 < pts.size(); ++i) {
    const double dx = (pts[i].x() - last.x()) * sx, dy = (pts[i].y() - last.y()) * sy;
    if (dx * dx + dy * dy >= d2) buf.push_back(last = pts[i]);
  }
  buf.push_back(pts.back());
  return buf;
}

/// Text in screen pixels at the mapped anchor + offset, one line per '\n', on
/// its background box, shifted to stay inside `bounds` (screen pixels).
void drawText(QPainter& p, const OverlayShape& s, QRectF bounds) {
  p.save();
  const QPointF at = p.transform().map(s.points.front()) + s.text_offset_px;
  p.resetTransform();
  const QFontMetricsF fm(p.font());
  const QStringList lines = s.text.split(QLatin1Char('\n'));
  double w = 0;
  for (const QString& l : lines) w = std::max(w, fm.horizontalAdvance(l));
  QRectF box(at.x() - 2, at.y() - fm.ascent() - 1, w + 4,
             fm.height() * static_cast<double>(lines.size()) + 2);
  if (!bounds.isEmpty()) {
    if (box.right() > bounds.right()) box.moveRight(bounds.right());
    if (box.left() < bounds.left()) box.moveLeft(bounds.left());
    if (box.bottom() > bounds.bottom()) box.moveBottom(bounds.bottom());
    if (box.top() < bounds.top()) box.moveTop(bounds.top());
  }
  if (s.fill.alpha() > 0) p.fillRect(box, s.fill);
  p.setPen(s.color);
  double y = box.top() + 1 + fm.ascent();
  for (const QString& l : lines) {
    p.drawText(QPointF(box.left() + 2, y), l);
    y += fm.height();
  }
  p.restore();
}
}  // namespace

void ImageView::drawLayers(QPainter& p, double zoom, QRectF bounds, double min_step_px) const {
  QVector<QPointF> buf;
  for (const OverlayLayer& layer : layers_) {
    if (!layerVisible(layer.id)) continue;
    for (const OverlayShape& s : layer.shapes) {
      switch (s.kind) {
        case OverlayShape::Kind::Image:
          if (!s.image.isNull()) p.drawImage(s.rect, s.image);
          break;
        case OverlayShape::Kind::Polyline: {
          p.setPen(cosmetic(s));
          p.setBrush(Qt::NoBrush);
          const QVector<QPointF>& pts = decimated(s.points, p.transform(), min_step_px, buf);
          p.drawPolyline(pts.constData(), static_cast<int>(pts.size()));
          break;
        }
        case OverlayShape::Kind::Polygon: {
          p.setPen(cosmetic(s));
          p.setBrush(s.fill);
          const QVector<QPointF>& pts = decimated(s.points, p.transform(), min_step_px, buf);
          p.drawPolygon(pts.constData(), static_cast<int>(pts.size()));
          break;
        }
        case OverlayShape::Kind::Segments:
          p.setPen(cosmetic(s));
          for (qsizetype i = 0; i + 1 < s.points.size(); i += 2) p.drawLine(s.points[i], s.points[i + 1]);
          break;
        case OverlayShape::Kind::Rect:
          p.setPen(cosmetic(s));
          p.setBrush(s.fill);
          p.drawRect(s.rect);
          break;
        case OverlayShape::Kind::Points: {
          p.setPen(cosmetic(s));
          if (s.hollow)
            p.setBrush(Qt::NoBrush);
          else
            p.setBrush(s.fill == Qt::transparent ? QBrush(s.color) : QBrush(s.fill));
          const double r = s.radius_px / zoom;
          for (const QPointF& q : s.points) {
            switch (s.marker) {
              case OverlayShape::Marker::Circle:
                p.drawEllipse(q, r, r);
                break;
              case OverlayShape::Marker::Square:
                p.drawRect(QRectF(q.x() - r, q.y() - r, 2 * r, 2 * r));
                break;
              case OverlayShape::Marker::Diamond: {
                const QPointF d[4] = {q + QPointF(0, -r), q + QPointF(r, 0), q + QPointF(0, r),
                                      q + QPointF(-r, 0)};
                p.drawPolygon(d, 4);
                break;
              }
            }
          }
          break;
        }
        case OverlayShape::Kind::Text:
          if (!s.points.isEmpty() && !s.text.isEmpty()) drawText(p, s, bounds);
          break;
      }
    }
  }
}

void ImageView::setPlaceholderText(const QString& text) {
  if (text == placeholder_) return;
  placeholder_ = text;
  if (image_.isNull()) update();
}

void ImageView::paintEvent(QPaintEvent*) {
  QPainter p(this);
  if (image_.isNull()) {
    p.setPen(QColor(200, 200, 200));
    p.drawText(rect(), Qt::AlignCenter, placeholder_.isEmpty() ? tr("no image") : placeholder_);
    return;
  }
  p.translate(offset_);
  p.scale(zoom_, zoom_);
  p.setRenderHint(QPainter::SmoothPixmapTransform, zoom_ < 1.0);
  p.drawImage(QPointF(0, 0), image_);
  p.setRenderHint(QPainter::Antialiasing, true);
  drawLayers(p, zoom_, QRectF(offset_, QSizeF(image_.size()) * zoom_).intersected(QRectF(rect())), 1.5);
  if (highlight_) {
    QPen pen(QColor(255, 0, 255), 2.5);
    pen.setCosmetic(true);
    p.setPen(pen);
    p.setBrush(Qt::NoBrush);
    const double r = 7.0 / zoom_;
    p.drawEllipse(*highlight_, r, r);
    p.drawLine(*highlight_ - QPointF(2 * r, 0), *highlight_ - QPointF(r, 0));
    p.drawLine(*highlight_ + QPointF(2 * r, 0), *highlight_ + QPointF(r, 0));
  }
}

QImage ImageView::renderComposite() const {
  if (image_.isNull()) return {};
  QImage out = image_.convertToFormat(QImage::Format_ARGB32);
  QPainter p(&out);
  p.setRenderHint(QPainter::Antialiasing, true);
  drawLayers(p, 1.0, QRectF(out.rect()), 0.0);  // exports keep every vertex
  return out;
}

}  // namespace gw::widgets

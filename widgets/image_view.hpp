#pragma once
// The image canvas: an 8-bit image with overlay layers, zoom (wheel, around
// the cursor), pan (drag), fit (double click) and a pixel readout signal.
// Layers are drawn in image coordinates with cosmetic pens, so lines keep
// their width at any zoom. Visibility is per layer id.
#include <QImage>
#include <QWidget>
#include <map>
#include <optional>

#include "widgets/overlay.hpp"

namespace gw::widgets {

class ImageView : public QWidget {
  Q_OBJECT
 public:
  explicit ImageView(QWidget* parent = nullptr);

  void setImage(const QImage& image);  ///< keeps zoom/pan when the size is unchanged
  const QImage& image() const { return image_; }
  /// Text shown while there is no image ("no image" by default).
  void setPlaceholderText(const QString& text);
  void setLayers(std::vector<OverlayLayer> layers);
  const std::vector<OverlayLayer>& layers() const { return layers_; }
  void setLayerVisible(const QString& id, bool visible);
  bool layerVisible(const QString& id) const;
  /// A marker drawn on top (cross-highlighting from the curvature plot).
  void setHighlight(std::optional<QPointF> p_px);

  /// zoom = screen pixels per image pixel; offset = screen position of image (0, 0).
  double zoom() const { return zoom_; }
  QPointF offset() const { return offset_; }
  void setView(double zoom, QPointF offset);
  bool fitting() const { return fit_; }
  void fitToWindow();
  void zoomBy(double factor, QPointF screen_anchor);

  QPointF toImage(QPointF screen) const { return (screen - offset_) / zoom_; }
  /// The image with the visible layers drawn at image resolution (export to PNG).
  QImage renderComposite() const;

 signals:
  void pixelHovered(QPointF p_px, int value);  ///< value -1 outside the image
  void clicked(QPointF p_px);
  void viewChanged();

 protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;

 private:
  /// text_bounds: screen rect texts are kept in; polylines of 64+ vertices drop vertices
  /// closer than min_step_px (screen) to the previous one (0: keep all).
  void drawLayers(QPainter& p, double zoom, QRectF text_bounds, double min_step_px) const;
  QImage image_;
  QString placeholder_;
  std::vector<OverlayLayer> layers_;
  std::map<QString, bool> visible_;
  std::optional<QPointF> highlight_;
  double zoom_ = 1.0;
  QPointF offset_;
  bool fit_ = true;
  bool dragging_ = false;
  QPointF drag_start_, press_pos_;
  QPointF offset_start_;
};

}  // namespace gw::widgets

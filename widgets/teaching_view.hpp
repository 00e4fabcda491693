#pragma once
// The teaching-mode canvas: an ImageView whose two grasp handles can be
// dragged with the left mouse button (pointDragged with the cursor in image
// pixels; the owner snaps it to the contour), and which, in draw mode, turns
// clicks into polygon vertices (vertexAdded) and a double click into the end
// of the polygon (polygonFinished). Elsewhere it pans and zooms as ImageView.
#include "widgets/image_view.hpp"

namespace gw::widgets {

class TeachingView : public ImageView {
  Q_OBJECT
 public:
  explicit TeachingView(QWidget* parent = nullptr);
  /// Handle positions (image px) for hit testing; hidden when `shown` is false.
  void setHandles(QPointF p1_px, QPointF p2_px, bool shown);
  void setDrawMode(bool on);
  bool drawMode() const { return draw_mode_; }
  /// Shows `rect_px` (image px) centred with a margin; kept on resize until the next call.
  void focusOn(QRectF rect_px);
  /// -1 while no handle is dragged, else 0 or 1.
  int draggedHandle() const { return dragged_; }

 signals:
  void pointDragged(int handle, QPointF p_px);
  void dragFinished(int handle);
  void vertexAdded(QPointF p_px);
  void polygonFinished();

 protected:
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;
  void mouseReleaseEvent(QMouseEvent* e) override;
  void mouseDoubleClickEvent(QMouseEvent* e) override;
  void resizeEvent(QResizeEvent* e) override;

 private:
  void applyFocus();
  QPointF handles_[2];
  QRectF focus_;
  bool shown_ = false, draw_mode_ = false;
  int dragged_ = -1;
};

}  // namespace gw::widgets

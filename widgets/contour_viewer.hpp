#pragma once
// The contour viewer of the design card: the selected object's contours alone
// (external and holes) on a plain canvas, zoomable (ImageView: wheel, drag,
// double click fits), in image or object-centred coordinates (origin at the
// centroid, axes as the image's), with the m-sampled points and their indices,
// the outward normals, the grasp regions and the contour representation on
// top. Hovering a contour point shows its position, location coordinates
// (C, P) and RRP coordinates (C, Ref, Interp) of thesis 4.5.
#include <QWidget>
#include <memory>

#include "pipeline/frame_result.hpp"
#include "widgets/image_view.hpp"

class QLabel;

namespace gw::widgets {

class ContourViewer : public QWidget {
  Q_OBJECT
 public:
  enum class Coordinates { Image, Object };
  explicit ContourViewer(QWidget* parent = nullptr);

  void setFrame(std::shared_ptr<const FrameResult> f);
  void setCoordinates(Coordinates c);
  Coordinates coordinates() const { return coords_; }
  ImageView* view() const { return view_; }
  /// The readout of the last hovered point ("" when none is near).
  QString hoverText() const;
  /// What hovering image position p_px (image coordinates) shows; used by the mouse readout.
  void hoverImagePoint(QPointF p_px);
  /// Canvas (view) position of image position p_px.
  QPointF toCanvas(QPointF p_px) const { return p_px - origin_; }

 signals:
  void pointHovered(int contour, int index);  ///< -1, -1 when none is near

 private:
  void rebuild();
  std::shared_ptr<const FrameResult> frame_;
  Coordinates coords_ = Coordinates::Image;
  ImageView* view_;
  QLabel* readout_;
  QPointF origin_;  ///< image position of canvas (0, 0)
  cv::Rect last_box_;
};

}  // namespace gw::widgets

#include "widgets/contour_viewer.hpp"

#include <QLabel>
#include <QVBoxLayout>
#include <cmath>

#include "widgets/contour_overlays.hpp"
#include "widgets/frame_overlays.hpp"

namespace gw::widgets {
namespace {
constexpr int kMarginPx = 20;
}

ContourViewer::ContourViewer(QWidget* parent)
    : QWidget(parent), view_(new ImageView(this)), readout_(new QLabel(this)) {
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(0, 0, 0, 0);
  lay->addWidget(view_, 1);
  lay->addWidget(readout_);
  readout_->setObjectName("contour_readout");
  readout_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  view_->setPlaceholderText(tr("no selected object"));
  connect(view_, &ImageView::pixelHovered, this, [this](QPointF p, int) { hoverImagePoint(p + origin_); });
}

void ContourViewer::setFrame(std::shared_ptr<const FrameResult> f) {
  frame_ = std::move(f);
  rebuild();
}

void ContourViewer::setCoordinates(Coordinates c) {
  if (c == coords_) return;
  coords_ = c;
  last_box_ = {};
  rebuild();
}

QString ContourViewer::hoverText() const { return readout_->text(); }

void ContourViewer::rebuild() {
  const ObjectDescription* obj = frame_ ? frame_->left_perception.selectedObject() : nullptr;
  if (!obj || obj->empty()) {
    view_->setImage({});
    view_->setLayers({});
    return;
  }
  const cv::Rect box = obj->bounding_box;
  const int w = box.width + 2 * kMarginPx, h = box.height + 2 * kMarginPx;
  const cv::Point2d c = obj->moments.centroid_px;
  origin_ = coords_ == Coordinates::Image ? QPointF(box.x - kMarginPx, box.y - kMarginPx)
                                          : QPointF(c.x - w / 2.0, c.y - h / 2.0);
  if (box.size() != last_box_.size()) {
    QImage canvas(w, h, QImage::Format_Grayscale8);
    canvas.fill(245);
    view_->setImage(canvas);
    last_box_ = box;
  }
  std::vector<OverlayLayer> layers;
  addObjectContourLayers(layers, *obj, 5, 8.0);
  OverlayOptions opt;  // the main viewer's regions and selected grasp, nothing else
  opt.visible = [](const QString& id) { return id == "regions" || id == "selected"; };
  for (auto& L : buildOverlays(*frame_, opt)) layers.push_back(std::move(L));
  addContourRepresentationLayers(layers, frame_->contour, *obj, [](const QString&) { return true; });
  translateLayers(layers, origin_);
  view_->setLayers(std::move(layers));
}

void ContourViewer::hoverImagePoint(QPointF p) {
  const ObjectDescription* obj = frame_ ? frame_->left_perception.selectedObject() : nullptr;
  const double radius = 8.0 / std::max(0.05, view_->zoom());
  int best_c = -1, best_i = -1;
  double best = radius * radius;
  for (std::size_t ci = 0; obj && ci < obj->contours.size(); ++ci)
    for (std::size_t i = 0; i < obj->contours[ci].points.size(); ++i) {
      const cv::Point2d& q = obj->contours[ci].points[i];
      const double d = (q.x - p.x()) * (q.x - p.x()) + (q.y - p.y()) * (q.y - p.y());
      if (d < best) best = d, best_c = static_cast<int>(ci), best_i = static_cast<int>(i);
    }
  if (best_c < 0) {
    readout_->clear();
    emit pointHovered(-1, -1);
    return;
  }
  const LocationCoord loc{best_c, best_i};
  const cv::Point2d q = obj->point(loc);
  const RrpCoord rrp = obj->toRrp(loc);
  const cv::Point2d o = q - obj->moments.centroid_px;
  readout_->setText(tr("(u, v) = (%1, %2) px · object-centred (%3, %4) px · location (C %5, P %6) · "
                       "RRP (C %7, Ref %8, Interp %9)")
                        .arg(q.x, 0, 'f', 1)
                        .arg(q.y, 0, 'f', 1)
                        .arg(o.x, 0, 'f', 1)
                        .arg(o.y, 0, 'f', 1)
                        .arg(loc.contour)
                        .arg(loc.point)
                        .arg(rrp.contour)
                        .arg(rrp.ref)
                        .arg(rrp.interp));
  emit pointHovered(best_c, best_i);
}

}  // namespace gw::widgets

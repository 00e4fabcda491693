#include "widgets/segmentation_overlays.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "widgets/overlay_build.hpp"

namespace gw::widgets {

namespace {

OverlayShape imageShape(QImage image) {
  OverlayShape s = makeShape(OverlayShape::Kind::Image, Qt::transparent);
  s.rect = QRectF(0, 0, image.width(), image.height());
  s.image = std::move(image);
  return s;
}

}  // namespace

QRgb distanceColour(double ratio) {
  if (!(ratio >= 0.25)) return qRgba(0, 0, 0, 0);
  if (ratio < 1.0) {  // blue -> cyan, fading in
    const double a = (ratio - 0.25) / 0.75;
    return qPremultiply(qRgba(0, static_cast<int>(255 * a), 255, static_cast<int>(60 + 80 * a)));
  }
  const double b = std::min(1.0, (ratio - 1.0) / 2.0);  // yellow at t -> red at 3 t
  return qPremultiply(qRgba(255, static_cast<int>(255 * (1 - b)), 0, 170));
}

void addBackgroundShapes(OverlayLayer& layer, const PerceptionResult& per) {
  const BorderModelResult& bm = per.segmentation.border_model;
  if (bm.background.empty()) return;
  cv::Mat3f bgr;
  if (bm.colour) {
    cv::cvtColor(bm.background, bgr, cv::COLOR_Lab2BGR);  // float L*a*b* -> BGR in [0, 1]
  } else {
    cv::Mat1f l;
    cv::extractChannel(bm.background, l, 0);
    cv::merge(std::vector<cv::Mat>{l, l, l}, bgr);
    bgr /= 100.0;
  }
  QImage img(bgr.cols, bgr.rows, QImage::Format_ARGB32);
  for (int r = 0; r < bgr.rows; ++r) {
    auto* out = reinterpret_cast<QRgb*>(img.scanLine(r));
    for (int c = 0; c < bgr.cols; ++c) {
      const cv::Vec3f& p = bgr(r, c);
      const auto ch = [](float v) { return std::clamp(static_cast<int>(v * 255.0f + 0.5f), 0, 255); };
      out[c] = qRgb(ch(p[2]), ch(p[1]), ch(p[0]));
    }
  }
  layer.shapes.push_back(imageShape(std::move(img)));
}

void addDistanceShapes(OverlayLayer& layer, const PerceptionResult& per) {
  const BorderModelResult& bm = per.segmentation.border_model;
  if (bm.distance.empty() || bm.threshold_sigma <= 0) return;
  QImage img(bm.distance.cols, bm.distance.rows, QImage::Format_ARGB32_Premultiplied);
  const double inv_t = 1.0 / bm.threshold_sigma;
  for (int r = 0; r < bm.distance.rows; ++r) {
    const float* d = bm.distance.ptr<float>(r);
    auto* out = reinterpret_cast<QRgb*>(img.scanLine(r));
    for (int c = 0; c < bm.distance.cols; ++c) out[c] = distanceColour(d[c] * inv_t);
  }
  layer.shapes.push_back(imageShape(std::move(img)));
  OverlayShape t = makeShape(OverlayShape::Kind::Text, Qt::white);
  t.points = {QPointF(4, 14)};
  t.fill = QColor(0, 0, 0, 150);
  t.text = QStringLiteral("distance D / t (t = %1 sigma): cyan < t, yellow t, red >= 3 t")
               .arg(bm.threshold_sigma, 0, 'f', 1);
  layer.shapes.push_back(std::move(t));
}

void addWallShapes(OverlayLayer& layer, const PerceptionResult& per) {
  const ObjectWallsResult& w = per.walls;
  if (!w.applied || w.top_outline_px.empty()) return;
  OverlayShape top = makeShape(OverlayShape::Kind::Points, QColor(255, 255, 255), 1.0);
  top.radius_px = 1.5;
  OverlayShape base = makeShape(OverlayShape::Kind::Points, QColor(255, 80, 200), 1.0);
  base.radius_px = 1.5;
  OverlayShape offsets = makeShape(OverlayShape::Kind::Segments, QColor(255, 80, 200, 200), 1.0);
  for (std::size_t i = 0; i < w.top_outline_px.size(); ++i) {
    const cv::Point2d& p = w.top_outline_px[i];
    const cv::Point2d b = p + wallOffsetAt(w, p);
    top.points << toQt(p);
    base.points << toQt(b);
    if (i % 4 == 0) offsets.points << toQt(p) << toQt(b);
  }
  layer.shapes.push_back(std::move(offsets));
  layer.shapes.push_back(std::move(top));
  layer.shapes.push_back(std::move(base));
  OverlayShape t = makeShape(OverlayShape::Kind::Text, Qt::white);
  t.points = {QPointF(w.roi_px.x, w.roi_px.y)};  // above the object, off its grasps
  t.fill = QColor(0, 0, 0, 150);
  t.text = QStringLiteral("walls: top face (white) -> base (magenta)\noffset (%1, %2) px, k %3, %4 px added")
               .arg(w.offset_px.x, 0, 'f', 0)
               .arg(w.offset_px.y, 0, 'f', 0)
               .arg(w.convergence, 0, 'f', 3)
               .arg(w.added_px);
  layer.shapes.push_back(std::move(t));
}

}  // namespace gw::widgets

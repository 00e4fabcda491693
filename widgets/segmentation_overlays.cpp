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

void addFloorShapes(OverlayLayer& layer, const PerceptionResult& per) {
  const FloorModel& m = per.segmentation.floor.model;
  if (m.floor_lab.empty()) return;
  cv::Mat3f bgr;
  if (m.colour) {
    cv::cvtColor(m.floor_lab, bgr, cv::COLOR_Lab2BGR);  // float L*a*b* -> BGR in [0, 1]
  } else {
    cv::Mat1f l;
    cv::extractChannel(m.floor_lab, l, 0);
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
  const FloorSegmentationResult& fs = per.segmentation.floor;
  const cv::Mat1f& d = fs.model.distance;
  if (d.empty() || fs.threshold_sigma <= 0) return;
  QImage img(d.cols, d.rows, QImage::Format_ARGB32_Premultiplied);
  const double inv_t = 1.0 / fs.threshold_sigma;
  for (int r = 0; r < d.rows; ++r) {
    const float* row = d.ptr<float>(r);
    auto* out = reinterpret_cast<QRgb*>(img.scanLine(r));
    for (int c = 0; c < d.cols; ++c) out[c] = distanceColour(row[c] * inv_t);
  }
  layer.shapes.push_back(imageShape(std::move(img)));
  OverlayShape t = makeShape(OverlayShape::Kind::Text, Qt::white);
  t.points = {QPointF(4, 14)};
  t.fill = QColor(0, 0, 0, 150);
  t.text =
      QStringLiteral("distance from floor or shadow D / t (t = %1 sigma): cyan < t, yellow t, red >= 3 t")
          .arg(fs.threshold_sigma, 0, 'f', 1);
  layer.shapes.push_back(std::move(t));
}

namespace {

/// A tint image: `colour` where `on` is set (and `off`, when given, is not), transparent elsewhere.
QImage tintImage(const cv::Mat1b& on, const cv::Mat1b& off, QRgb colour) {
  QImage img(on.cols, on.rows, QImage::Format_ARGB32_Premultiplied);
  const QRgb c = qPremultiply(colour);
  for (int r = 0; r < on.rows; ++r) {
    auto* out = reinterpret_cast<QRgb*>(img.scanLine(r));
    for (int u = 0; u < on.cols; ++u) out[u] = on(r, u) && (off.empty() || !off(r, u)) ? c : 0u;
  }
  return img;
}

}  // namespace

void addShadowShapes(OverlayLayer& layer, const PerceptionResult& per) {
  const FloorSegmentationResult& fs = per.segmentation.floor;
  if (fs.model.shadow.empty()) return;
  layer.shapes.push_back(imageShape(tintImage(fs.model.shadow, fs.mask, qRgba(40, 90, 255, 150))));
}

void addObjectLabelShapes(OverlayLayer& layer, const PerceptionResult& per) {
  const FloorSegmentationResult& fs = per.segmentation.floor;
  if (fs.mask.empty()) return;
  layer.shapes.push_back(imageShape(tintImage(fs.mask, cv::Mat1b(), qRgba(255, 140, 0, 140))));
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

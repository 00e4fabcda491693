#include "widgets/benchmark_overlays.hpp"

namespace gw::widgets {

QVector<QPointF> rectangleCorners(const GraspRectangle& r, double across_px) {
  cv::Point2f c[4];
  r.rotated(across_px).points(c);
  QVector<QPointF> out;
  for (const cv::Point2f& p : c) out << QPointF(p.x, p.y);
  return out;
}

namespace {
void addRectangle(OverlayLayer& L, const GraspRectangle& r, double across_px, const QColor& colour,
                  double width_px) {
  OverlayShape outline;
  outline.kind = OverlayShape::Kind::Polygon;
  outline.color = colour;
  outline.width_px = width_px;
  outline.points = rectangleCorners(r, across_px);
  OverlayShape jaws;  // corners 0-1 and 2-3: the two jaws
  jaws.kind = OverlayShape::Kind::Segments;
  jaws.color = colour;
  jaws.width_px = width_px + 1.5;
  jaws.points = {outline.points[0], outline.points[1], outline.points[2], outline.points[3]};
  L.shapes.push_back(std::move(outline));
  L.shapes.push_back(std::move(jaws));
}
}  // namespace

OverlayLayer groundTruthLayer(const std::vector<GraspRectangle>& truths,
                              const std::vector<GraspRectangle>& predictions, double across_ratio) {
  OverlayLayer L{QStringLiteral("ground_truth"), QStringLiteral("Ground-truth grasps (benchmark view)"), {}};
  for (const GraspRectangle& t : truths) addRectangle(L, t, t.jaw_px, QColor(0, 200, 0), 1.0);
  for (std::size_t i = predictions.size(); i-- > 0;) {
    const GraspRectangle& p = predictions[i];
    addRectangle(L, p, p.opening_px * across_ratio, i == 0 ? QColor(255, 30, 30) : QColor(255, 165, 0),
                 i == 0 ? 2.0 : 1.0);
  }
  if (!predictions.empty()) {
    OverlayShape label;
    label.kind = OverlayShape::Kind::Text;
    label.color = QColor(255, 30, 30);
    label.fill = QColor(0, 0, 0, 150);
    label.text = QStringLiteral("#1");
    label.points = {QPointF(predictions[0].center_px.x, predictions[0].center_px.y)};
    L.shapes.push_back(std::move(label));
  }
  return L;
}

}  // namespace gw::widgets

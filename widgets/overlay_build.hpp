#pragma once
// Small builders shared by the overlay builders (contour, frame, target, teaching, wizard).
#include <QColor>
#include <QPointF>
#include <opencv2/core.hpp>

#include "widgets/overlay.hpp"

namespace gw::widgets {

/// An image point as a Qt point: same frame (image px, v down), same units.
inline QPointF toQt(const cv::Point2d& p) { return {p.x, p.y}; }

/// An empty shape of `kind`, drawn in `color`, `width_px` wide (screen px).
inline OverlayShape makeShape(OverlayShape::Kind kind, QColor color, double width_px = 1.5) {
  OverlayShape s;
  s.kind = kind;
  s.color = color;
  s.width_px = width_px;
  return s;
}

}  // namespace gw::widgets

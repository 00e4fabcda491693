#pragma once
// Plain drawing primitives for the image viewer's overlay layers, in image
// pixel coordinates (u right, v down; pixel centres at integer + 0.5 are NOT
// assumed: a point (u, v) is drawn at u, v of the image's top-left corner).
// Builders (frame_overlays.hpp) turn result structs into layers; the viewer
// only draws them, so it never depends on the algorithms.
#include <QColor>
#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <QVector>
#include <vector>

namespace gw::widgets {

struct OverlayShape {
  enum class Kind { Polyline, Polygon, Points, Segments, Rect, Text, Image };
  enum class Marker { Circle, Square, Diamond };  ///< Points marker
  Kind kind = Kind::Polyline;
  Marker marker = Marker::Circle;
  QVector<QPointF> points;  ///< Polyline/Polygon vertices, Points, Segments as pairs, Text anchor
  QColor color = Qt::green;
  QColor fill = Qt::transparent;  ///< Polygon / Rect / Points fill; Text: background box
  bool hollow =
      false;  ///< Points: outline only (else filled with `fill`, or `color` when fill is transparent)
  double width_px = 1.5;   ///< screen pixels (cosmetic pen)
  double radius_px = 2.5;  ///< Points marker radius in screen pixels
  bool dashed = false;
  QRectF rect;                    ///< Rect, Image target rectangle
  QString text;                   ///< Text ('\n' separates lines); kept inside the view
  QPointF text_offset_px{4, -4};  ///< Text: screen offset of the first baseline from the anchor
  QImage image;                   ///< Image (e.g. the binarized mask with alpha), drawn into `rect`
};

struct OverlayLayer {
  QString id;     ///< stable key (saved in sessions): "mask", "contours_external", ...
  QString title;  ///< menu text
  std::vector<OverlayShape> shapes;
};

/// The layers every image viewer offers, in drawing order, with their default visibility.
struct LayerInfo {
  const char* id;
  const char* title;
  bool default_visible;
};
const std::vector<LayerInfo>& standardLayers();

/// Layer ids of older session files and the current ids they stand for
/// (applied when a saved state has the old id but not the new one).
struct LegacyLayerId {
  const char* old_id;
  const char* id;
};
const std::vector<LegacyLayerId>& legacyLayerIds();

}  // namespace gw::widgets

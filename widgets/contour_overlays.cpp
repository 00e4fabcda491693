#include "widgets/contour_overlays.hpp"

#include <cmath>

#include "widgets/overlay_build.hpp"

namespace gw::widgets {
namespace {

void addPolygon(OverlayLayer& L, const PolygonApprox& a, const Contour& c) {
  OverlayShape edges = makeShape(OverlayShape::Kind::Polygon, QColor(255, 0, 200), 2.0);
  OverlayShape vertices = makeShape(OverlayShape::Kind::Points, QColor(255, 0, 200), 1.0);
  vertices.marker = OverlayShape::Marker::Square;
  vertices.radius_px = 3.0;
  for (int i : a.vertices)
    if (i >= 0 && i < static_cast<int>(c.points.size())) {
      edges.points << toQt(c.points[static_cast<std::size_t>(i)]);
      vertices.points << edges.points.back();
    }
  L.shapes.push_back(std::move(edges));
  L.shapes.push_back(std::move(vertices));
}

void addSpline(std::vector<OverlayLayer>& out, const BSplineFitResult& f,
               const std::function<bool(const QString&)>& visible) {
  auto layer = [&](const char* id) -> OverlayLayer* {
    if (!visible(QString::fromLatin1(id))) return nullptr;
    for (auto& L : out)
      if (L.id == QLatin1String(id)) return &L;
    out.push_back(OverlayLayer{QString::fromLatin1(id), QString(), {}});
    return &out.back();
  };
  if (OverlayLayer* L = layer("spline_curve")) {
    OverlayShape s = makeShape(OverlayShape::Kind::Polygon, QColor(0, 200, 255), 2.0);
    for (const auto& p : f.spline.polyline(1.0)) s.points << toQt(p);
    L->shapes.push_back(std::move(s));
  }
  if (OverlayLayer* L = layer("spline_control")) {
    OverlayShape poly = makeShape(OverlayShape::Kind::Polygon, QColor(40, 90, 255), 1.0);
    poly.dashed = true;
    OverlayShape pts = makeShape(OverlayShape::Kind::Points, QColor(40, 90, 255), 1.0);
    pts.marker = OverlayShape::Marker::Diamond;
    pts.radius_px = 4.0;
    for (const auto& p : f.spline.control) poly.points << toQt(p), pts.points << toQt(p);
    L->shapes.push_back(std::move(poly));
    L->shapes.push_back(std::move(pts));
  }
  if (OverlayLayer* L = layer("spline_breaks")) {
    OverlayShape s = makeShape(OverlayShape::Kind::Points, QColor(255, 120, 0), 1.5);
    s.hollow = true;
    s.radius_px = 5.0;
    for (const auto& p : f.break_locations) s.points << toQt(p);
    L->shapes.push_back(std::move(s));
  }
}

}  // namespace

void addContourRepresentationLayers(std::vector<OverlayLayer>& out, const ContourRepresentationResult& r,
                                    const ObjectDescription& obj,
                                    const std::function<bool(const QString&)>& visible) {
  OverlayLayer polygon{QStringLiteral("polygon"), QString(), {}};
  for (const ContourShape& s : r.contours) {
    if (s.contour < 0 || s.contour >= static_cast<int>(obj.contours.size())) continue;
    if (s.polygon && visible(polygon.id))
      addPolygon(polygon, *s.polygon, obj.contours[static_cast<std::size_t>(s.contour)]);
    if (s.spline) addSpline(out, *s.spline, visible);
  }
  if (!polygon.shapes.empty()) out.push_back(std::move(polygon));
}

void addObjectContourLayers(std::vector<OverlayLayer>& out, const ObjectDescription& obj, int label_every,
                            double normal_length_px) {
  OverlayLayer contours{QStringLiteral("object_contours"), QString(), {}};
  OverlayLayer samples{QStringLiteral("sample_indices"), QString(), {}};
  OverlayLayer normals{QStringLiteral("normals"), QString(), {}};
  OverlayShape dots = makeShape(OverlayShape::Kind::Points, QColor(20, 20, 20), 0.5);
  dots.radius_px = 2.0;
  OverlayShape segs = makeShape(OverlayShape::Kind::Segments, QColor(120, 60, 200), 1.0);
  for (std::size_t ci = 0; ci < obj.contours.size(); ++ci) {
    const Contour& c = obj.contours[ci];
    OverlayShape line =
        makeShape(OverlayShape::Kind::Polygon, c.external ? QColor(0, 170, 70) : QColor(230, 120, 0), 1.5);
    for (const auto& p : c.points) line.points << toQt(p);
    contours.shapes.push_back(std::move(line));
    const int n = static_cast<int>(c.points.size());
    for (std::size_t k = 0; k < c.reference.size(); ++k) {
      const int i = c.reference[k];
      if (i < 0 || i >= n) continue;
      const cv::Point2d p = c.points[static_cast<std::size_t>(i)];
      dots.points << toQt(p);
      const cv::Point2d t = c.points[static_cast<std::size_t>((i + 1) % n)] -
                            c.points[static_cast<std::size_t>((i + n - 1) % n)];
      const double len = std::hypot(t.x, t.y);
      if (len > 1e-9) segs.points << toQt(p) << toQt(p + cv::Point2d(t.y, -t.x) * (normal_length_px / len));
      if (label_every > 0 && static_cast<int>(k) % label_every == 0) {
        OverlayShape label = makeShape(OverlayShape::Kind::Text, QColor(20, 20, 20), 1.0);
        label.points = {toQt(p)};
        label.text = QString::number(k);
        samples.shapes.push_back(std::move(label));
      }
    }
  }
  samples.shapes.insert(samples.shapes.begin(), std::move(dots));
  normals.shapes.push_back(std::move(segs));
  out.push_back(std::move(contours));
  out.push_back(std::move(normals));
  out.push_back(std::move(samples));
}

void translateLayers(std::vector<OverlayLayer>& layers, QPointF origin_px) {
  for (auto& L : layers)
    for (auto& s : L.shapes) {
      for (auto& p : s.points) p -= origin_px;
      s.rect.translate(-origin_px);
    }
}

}  // namespace gw::widgets

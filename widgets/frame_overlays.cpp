#include "widgets/frame_overlays.hpp"

#include <cmath>

#include "widgets/contour_overlays.hpp"
#include "widgets/overlay_build.hpp"
#include "widgets/segmentation_overlays.hpp"
#include "widgets/target_overlays.hpp"

namespace gw::widgets {

namespace {

const PerceptionResult& perceptionOf(const FrameResult& f, int side) {
  return side == 0 ? f.left_perception : f.right_perception;
}

QImage convertMask(const cv::Mat1b& mask) {
  QImage img(mask.cols, mask.rows, QImage::Format_ARGB32_Premultiplied);
  const QRgb on = qPremultiply(qRgba(30, 144, 255, 110)), off = qRgba(0, 0, 0, 0);
  for (int r = 0; r < mask.rows; ++r) {
    const uchar* m = mask.ptr<uchar>(r);
    auto* out = reinterpret_cast<QRgb*>(img.scanLine(r));
    for (int c = 0; c < mask.cols; ++c) out[c] = m[c] ? on : off;
  }
  return img;
}

/// The mask as a translucent image, cached: the frame results are immutable and the
/// cache keeps a reference to each mask buffer, so the same buffer means the same
/// mask (the perception's buffer pool reuses only unreferenced buffers). Re-drawing
/// a kept frame (layer toggles, selection, stepping through the history) reuses it.
QImage maskImage(const cv::Mat1b& mask) {
  struct Entry {
    cv::Mat mask;
    QImage image;
  };
  thread_local std::deque<Entry> cache;  // one per image side and a little history
  for (const Entry& e : cache)
    if (e.mask.data == mask.data && e.mask.size() == mask.size() && e.mask.step == mask.step) return e.image;
  cache.push_front({mask, convertMask(mask)});
  if (cache.size() > 4) cache.pop_back();
  return cache.front().image;
}

QVector<QPointF> contourPolyline(const Contour& c) {
  QVector<QPointF> pts;
  pts.reserve(static_cast<qsizetype>(c.points.size()) + 1);
  for (const auto& p : c.points) pts.push_back(toQt(p));
  if (!c.points.empty()) pts.push_back(toQt(c.points.front()));
  return pts;
}

void addGrasp(OverlayLayer& layer, const Grasp& g, QColor c, double w) {
  OverlayShape s = makeShape(OverlayShape::Kind::Segments, c, w);
  s.points = {toQt(g.p1_px), toQt(g.p2_px)};
  layer.shapes.push_back(std::move(s));
}

/// The selected grasp with its outward normals and the friction cones of the fingers.
void addSelected(OverlayLayer& layer, const Grasp& g, double cone_deg) {
  addGrasp(layer, g, QColor(255, 40, 40), 3.0);
  const double len = std::max(12.0, cv::norm(g.p2_px - g.p1_px) * 0.18);
  OverlayShape normals = makeShape(OverlayShape::Kind::Segments, QColor(255, 220, 0), 2.0);
  OverlayShape cones = makeShape(OverlayShape::Kind::Segments, QColor(255, 140, 0), 1.2);
  cones.dashed = true;
  const double a = cone_deg * CV_PI / 180.0;
  for (auto [p, n] : {std::pair{g.p1_px, g.n1}, std::pair{g.p2_px, g.n2}}) {
    normals.points << toQt(p) << toQt(p + n * len);
    // Friction cone around the outward normal, half angle = beta threshold.
    for (double s : {-a, a}) {
      const cv::Point2d d(n.x * std::cos(s) - n.y * std::sin(s), n.x * std::sin(s) + n.y * std::cos(s));
      cones.points << toQt(p) << toQt(p + d * len * 1.2);
    }
  }
  layer.shapes.push_back(std::move(normals));
  layer.shapes.push_back(std::move(cones));
  OverlayShape pts = makeShape(OverlayShape::Kind::Points, QColor(255, 40, 40), 1.0);
  pts.points = {toQt(g.p1_px), toQt(g.p2_px)};
  pts.radius_px = 4.5;
  pts.fill = Qt::white;
  layer.shapes.push_back(std::move(pts));
  OverlayShape t1 = makeShape(OverlayShape::Kind::Text, Qt::white);
  t1.points = {toQt(g.p1_px)};
  t1.text = "p1";
  OverlayShape t2 = t1;
  t2.points = {toQt(g.p2_px)};
  t2.text = QStringLiteral("p2  Q=%1").arg(g.eval.quality, 0, 'f', 2);
  layer.shapes.push_back(std::move(t1));
  layer.shapes.push_back(std::move(t2));
}

bool searchMatchesContours(const FrameResult& f, const ObjectDescription& obj) {
  if (f.search_ran) return true;
  const auto& curv = f.left_search.curvature_deg;
  if (curv.size() != obj.contours.size()) return false;
  for (std::size_t c = 0; c < curv.size(); ++c)
    if (!curv[c].empty() && curv[c].size() != obj.contours[c].points.size()) return false;
  return true;
}

void addMaskShapes(OverlayLayer& L, const PerceptionResult& per) {
  if (per.binarization.mask.empty()) return;
  OverlayShape s = makeShape(OverlayShape::Kind::Image, Qt::transparent);
  s.image = maskImage(per.binarization.mask);
  // A tracking-window frame's mask covers the window only.
  const cv::Point origin =
      per.region.region == PerceptionRegion::Window ? per.region.window_px.tl() : cv::Point();
  s.rect = QRectF(origin.x, origin.y, per.binarization.mask.cols, per.binarization.mask.rows);
  L.shapes.push_back(std::move(s));
}

/// External (or internal) contours of every object; the selected object's in colour.
void addContourShapes(OverlayLayer& L, const PerceptionResult& per, bool external) {
  for (std::size_t o = 0; o < per.objects.size(); ++o) {
    const bool sel = static_cast<int>(o) == per.selected;
    for (const Contour& c : per.objects[o].contours) {
      if (c.external != external) continue;
      OverlayShape s =
          makeShape(OverlayShape::Kind::Polyline,
                    sel ? (external ? QColor(0, 230, 90) : QColor(255, 150, 0)) : QColor(150, 150, 150, 170),
                    sel ? 2.0 : 1.0);
      s.points = contourPolyline(c);
      L.shapes.push_back(std::move(s));
    }
  }
}

/// The m-sampled (reference) points of the selected object.
void addSampleShapes(OverlayLayer& L, const ObjectDescription& obj) {
  OverlayShape s = makeShape(OverlayShape::Kind::Points, QColor(255, 255, 255), 0.5);
  s.radius_px = 1.8;
  for (const Contour& c : obj.contours)
    for (int i : c.reference)
      if (i >= 0 && i < static_cast<int>(c.points.size()))
        s.points << toQt(c.points[static_cast<std::size_t>(i)]);
  L.shapes.push_back(std::move(s));
}

/// Centroid and the inertia axes (half lengths 2 sqrt(lambda / area)).
void addCentroidShapes(OverlayLayer& L, const ObjectDescription& obj) {
  const ShapeMoments& m = obj.moments;
  const double area = std::max(1.0, m.area_px2);
  const double lmax = std::max(m.inertia_min, m.inertia_max), lmin = std::min(m.inertia_min, m.inertia_max);
  const double a = 2.0 * std::sqrt(std::max(0.0, lmax) / area),
               b = 2.0 * std::sqrt(std::max(0.0, lmin) / area);
  const cv::Point2d e(std::cos(m.theta_min_rad), std::sin(m.theta_min_rad)), n(-e.y, e.x);
  OverlayShape axes = makeShape(OverlayShape::Kind::Segments, QColor(0, 220, 255), 1.5);
  axes.points << toQt(m.centroid_px - e * a) << toQt(m.centroid_px + e * a) << toQt(m.centroid_px - n * b)
              << toQt(m.centroid_px + n * b);
  axes.dashed = true;
  L.shapes.push_back(std::move(axes));
  OverlayShape c = makeShape(OverlayShape::Kind::Points, QColor(0, 220, 255), 1.0);
  c.points = {toQt(m.centroid_px)};
  c.radius_px = 4;
  L.shapes.push_back(std::move(c));
}

void addRegionShapes(OverlayLayer& L, const GraspSearchResult& gs, const ObjectDescription& obj) {
  for (const GraspRegion& r : gs.regions) {
    if (r.contour < 0 || r.contour >= static_cast<int>(obj.contours.size())) continue;
    const auto& pts = obj.contours[static_cast<std::size_t>(r.contour)].points;
    const int n = static_cast<int>(pts.size());
    if (n == 0) continue;
    OverlayShape s = makeShape(OverlayShape::Kind::Polyline, QColor(255, 230, 0, 220), 4.0);
    for (int i = r.first, k = 0; k <= n; i = (i + 1) % n, ++k) {
      s.points << toQt(pts[static_cast<std::size_t>(std::clamp(i, 0, n - 1))]);
      if (i == r.last) break;
    }
    L.shapes.push_back(std::move(s));
  }
}

/// Compatible region pairs, centre to centre: squeezing and expanding in two colours.
void addPairShapes(OverlayLayer& L, const FrameResult& f, const GraspSearchResult& gs) {
  OverlayShape sq = makeShape(OverlayShape::Kind::Segments, QColor(200, 120, 255, 200), 1.0);
  OverlayShape ex = sq;
  ex.color = QColor(255, 120, 200, 200);
  sq.dashed = ex.dashed = true;
  for (const CompatiblePair& p : gs.pairs) {
    if (p.region1 < 0 || p.region2 < 0 || p.region1 >= static_cast<int>(gs.regions.size()) ||
        p.region2 >= static_cast<int>(gs.regions.size()))
      continue;
    const GraspRegion& a = gs.regions[static_cast<std::size_t>(p.region1)];
    const GraspRegion& b = gs.regions[static_cast<std::size_t>(p.region2)];
    const auto pa = contourPoint(f, 0, a.contour, a.center), pb = contourPoint(f, 0, b.contour, b.center);
    if (!pa || !pb) continue;
    (p.type == GraspType::Squeezing ? sq : ex).points << *pa << *pb;
  }
  L.shapes.push_back(std::move(sq));
  L.shapes.push_back(std::move(ex));
}

void addCandidateShapes(OverlayLayer& L, const GraspSearchResult& gs) {
  for (std::size_t i = 0; i < gs.grasps.size() && i < 300; ++i) {
    const Grasp& g = gs.grasps[i];
    addGrasp(L, g, g.eval.stable() ? QColor(120, 255, 120, 150) : QColor(255, 90, 90, 90), 1.0);
  }
}

void addSelectedShapes(OverlayLayer& L, const FrameResult& f, const OverlayOptions& opt) {
  const GraspSearchResult& gs = f.left_search;
  // Without a search this frame, left_search is the last search's copy (its grasp lies
  // where the object was then): show the grasp the tracker applies to this frame's object.
  const bool tracked =
      !f.search_ran && opt.selected_grasp < 0 && f.left_tracking && f.left_tracking->has_grasp;
  const int idx = opt.selected_grasp >= 0 ? opt.selected_grasp : gs.selected;
  if (tracked)
    addSelected(L, f.left_tracking->grasp, opt.cone_half_angle_deg);
  else if (idx >= 0 && idx < static_cast<int>(gs.grasps.size()))
    addSelected(L, gs.grasps[static_cast<std::size_t>(idx)], opt.cone_half_angle_deg);
}

/// The finger tips at the grasp points of this image (and, right image, the grasp segment).
void addFingerShapes(OverlayLayer& L, const FrameResult& f, const OverlayOptions& opt) {
  const bool left = opt.side == 0;
  const ImageGrasp& g = f.grasp[static_cast<std::size_t>(left ? 0 : 1)];
  if (!g.valid) return;
  const cv::Point2d d = g.p2_px - g.p1_px;
  const double len = cv::norm(d);
  if (len > 1e-9) {
    const cv::Point2d u = d / len, n(-u.y, u.x);
    const double hw = opt.finger_width_px / 2.0, depth = std::max(6.0, opt.finger_width_px);
    // Each finger tip: a rectangle of the finger width, outside the grasp segment.
    for (auto [p, dir] : {std::pair{g.p1_px, -u}, std::pair{g.p2_px, u}}) {
      OverlayShape s = makeShape(OverlayShape::Kind::Polygon, QColor(255, 255, 255), 1.2);
      s.fill = QColor(255, 255, 255, 70);
      s.points << toQt(p + n * hw) << toQt(p + n * hw + dir * depth) << toQt(p - n * hw + dir * depth)
               << toQt(p - n * hw);
      L.shapes.push_back(std::move(s));
    }
  }
  if (!left) {
    OverlayShape s = makeShape(OverlayShape::Kind::Segments, QColor(255, 40, 40), 2.5);
    s.points = {toQt(g.p1_px), toQt(g.p2_px)};
    L.shapes.push_back(std::move(s));
  }
}

}  // namespace

std::vector<OverlayLayer> buildOverlays(const FrameResult& f, const OverlayOptions& opt) {
  std::vector<OverlayLayer> out;
  const PerceptionResult& per = perceptionOf(f, opt.side);
  const ObjectDescription* obj = per.selectedObject();
  auto layer = [&](const char* id) -> OverlayLayer* {
    if (!opt.visible(QString::fromLatin1(id))) return nullptr;
    out.push_back(OverlayLayer{QString::fromLatin1(id), QString(), {}});
    return &out.back();
  };
  // Perception: floor model (floor, distance, shadow, object), mask, walls, contours, m-sampled points,
  // centroid and inertia axes.
  if (OverlayLayer* L = layer("floor")) addFloorShapes(*L, per);
  if (OverlayLayer* L = layer("distance")) addDistanceShapes(*L, per);
  if (OverlayLayer* L = layer("shadow")) addShadowShapes(*L, per);
  if (OverlayLayer* L = layer("object")) addObjectLabelShapes(*L, per);
  if (OverlayLayer* L = layer("mask")) addMaskShapes(*L, per);
  if (OverlayLayer* L = layer("walls")) addWallShapes(*L, per);
  for (bool external : {true, false})
    if (OverlayLayer* L = layer(external ? "contours_external" : "contours_internal"))
      addContourShapes(*L, per, external);
  if (OverlayLayer* L = layer("samples"); L && obj) addSampleShapes(*L, *obj);
  if (OverlayLayer* L = layer("centroid"); L && obj) addCentroidShapes(*L, *obj);
  if (opt.side == 0 && obj) addContourRepresentationLayers(out, f.contour, *obj, opt.visible);

  const bool left = opt.side == 0;
  const GraspSearchResult& gs = f.left_search;
  // Regions, pairs and candidates index the contour the search ran on. Without a search
  // this frame left_search is the last search's copy: drawn only while the contour is
  // still the one it indexes (a still scene), not on a moved object.
  if (left && obj && searchMatchesContours(f, *obj)) {
    if (OverlayLayer* L = layer("regions")) addRegionShapes(*L, gs, *obj);
    if (OverlayLayer* L = layer("pairs")) addPairShapes(*L, f, gs);
    if (OverlayLayer* L = layer("candidates")) addCandidateShapes(*L, gs);
  }
  // Tracking, landmark and target; the selected grasp; finger tips; target grasp points.
  if (OverlayLayer* L = layer("tracking_window")) addTrackingWindowShapes(*L, f, opt.side);
  if (OverlayLayer* L = layer("landmark")) addLandmarkShapes(*L, f, opt.side);
  if (OverlayLayer* L = layer("target_box")) addTargetBoxShapes(*L, f, opt.side);
  if (left && obj)
    if (OverlayLayer* L = layer("selected")) addSelectedShapes(*L, f, opt);
  if (OverlayLayer* L = layer("fingers")) addFingerShapes(*L, f, opt);
  if (OverlayLayer* L = layer("target_grasp")) addTargetGraspShapes(*L, f, opt.side);
  return out;
}

OverlayLayer trajectoryLayer(const std::deque<std::shared_ptr<const FrameResult>>& frames, int current,
                             int side) {
  OverlayLayer L{QStringLiteral("trajectory"), QString(), {}};
  OverlayShape p1 = makeShape(OverlayShape::Kind::Polyline, graspPointColor(0), 1.5);
  OverlayShape p2 = makeShape(OverlayShape::Kind::Polyline, graspPointColor(1), 1.5);
  // Target points p1*, p2* of each computed target (they change only with a new grasp).
  OverlayShape targets = makeShape(OverlayShape::Kind::Points, QColor(255, 255, 255, 200), 1.0);
  targets.marker = OverlayShape::Marker::Square;
  targets.hollow = true;
  targets.radius_px = 3.0;
  const std::size_t s = static_cast<std::size_t>(side);
  const int n = std::min(current + 1, static_cast<int>(frames.size()));
  for (int i = 0; i < n; ++i) {
    const auto& f = frames[static_cast<std::size_t>(i)];
    if (!f) continue;
    if (targetShown(*f)) {
      const auto& t = f->target.target_px[s];
      const bool finite = std::isfinite(t[0].x + t[0].y + t[1].x + t[1].y);
      const qsizetype k = targets.points.size();
      if (finite && (k < 2 || targets.points[k - 2] != toQt(t[0]) || targets.points[k - 1] != toQt(t[1])))
        targets.points << toQt(t[0]) << toQt(t[1]);
    }
    const ImageGrasp& g = f->grasp[s];
    if (!g.valid) continue;
    p1.points << toQt(g.p1_px);
    p2.points << toQt(g.p2_px);
  }
  if (p1.points.size() >= 2) {
    L.shapes.push_back(std::move(p1));
    L.shapes.push_back(std::move(p2));
  }
  if (!targets.points.isEmpty()) L.shapes.push_back(std::move(targets));
  return L;
}

std::optional<QPointF> contourPoint(const FrameResult& f, int side, int contour, int index) {
  const ObjectDescription* obj = perceptionOf(f, side).selectedObject();
  if (!obj || contour < 0 || contour >= static_cast<int>(obj->contours.size())) return std::nullopt;
  const auto& pts = obj->contours[static_cast<std::size_t>(contour)].points;
  if (index < 0 || index >= static_cast<int>(pts.size())) return std::nullopt;
  return toQt(pts[static_cast<std::size_t>(index)]);
}

std::pair<int, int> nearestContourPoint(const FrameResult& f, int side, QPointF p, double max_dist_px) {
  const ObjectDescription* obj = perceptionOf(f, side).selectedObject();
  std::pair<int, int> best{-1, -1};
  if (!obj) return best;
  double best_d2 = max_dist_px * max_dist_px;
  for (std::size_t c = 0; c < obj->contours.size(); ++c) {
    const auto& pts = obj->contours[c].points;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const double dx = pts[i].x - p.x(), dy = pts[i].y - p.y(), d2 = dx * dx + dy * dy;
      if (d2 < best_d2) {
        best_d2 = d2;
        best = {static_cast<int>(c), static_cast<int>(i)};
      }
    }
  }
  return best;
}

}  // namespace gw::widgets

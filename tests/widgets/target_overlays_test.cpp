// Known answers for the target, landmark and tracking-window overlays and the
// trajectory plot's target markers, on FrameResults of the Engine running the
// default simulated scene (the target generator runs there from the first grasp).
#include <gtest/gtest.h>
#include <qcustomplot.h>

#include "pipeline/engine.hpp"
#include "support/test_support.hpp"
#include "widgets/frame_overlays.hpp"
#include "widgets/image_panel.hpp"
#include "widgets/image_view.hpp"
#include "widgets/servo_plots.hpp"
#include "widgets/target_overlays.hpp"

using namespace gw;
using widgets::OverlayLayer;
using widgets::OverlayShape;

namespace {

const widgets::FrameHistory& defaultSceneFrames() {
  static const widgets::FrameHistory frames = [] {
    Engine e;
    e.openScene(test::sourceDir() + "/samples/scenes/default.json");
    widgets::FrameHistory h;
    for (int i = 0; i < 6; ++i)
      if (auto r = e.step()) h.push_back(r);
    return h;
  }();
  return frames;
}

const FrameResult& frameWithTarget() {
  for (auto it = defaultSceneFrames().rbegin(); it != defaultSceneFrames().rend(); ++it)
    if ((*it)->target_ran && (*it)->target.valid()) return **it;
  ADD_FAILURE() << "no frame of the default scene has a target";
  static const FrameResult empty;
  return empty;
}

/// The first frame on which the target generator computed a valid target.
const FrameResult& frameComputingTarget() {
  for (const auto& f : defaultSceneFrames())
    if (f->target_ran && f->target.valid() && f->target.computed_this_frame) return *f;
  ADD_FAILURE() << "the target is never computed";
  static const FrameResult empty;
  return empty;
}

const OverlayLayer* find(const std::vector<OverlayLayer>& layers, const char* id) {
  for (const OverlayLayer& l : layers)
    if (l.id == id) return &l;
  return nullptr;
}

std::vector<OverlayLayer> build(const FrameResult& f, int side) {
  widgets::OverlayOptions opt;
  opt.side = side;
  return widgets::buildOverlays(f, opt);
}

void expectPoint(QPointF a, const cv::Point2d& b, const char* what) {
  EXPECT_NEAR(a.x(), b.x, 1e-9) << what;
  EXPECT_NEAR(a.y(), b.y, 1e-9) << what;
}

}  // namespace

TEST(TargetOverlays, LandmarkSegmentAndFreeSpaceArrowBothSides) {
  const FrameResult& f = frameWithTarget();
  for (int side = 0; side < 2; ++side) {
    SCOPED_TRACE(side);
    const auto layers = build(f, side);
    const OverlayLayer* L = find(layers, "landmark");
    ASSERT_NE(L, nullptr);
    ASSERT_GE(L->shapes.size(), 3u);
    const auto& lm = f.target.landmark_px[static_cast<std::size_t>(side)];
    const OverlayShape& seg = L->shapes[0];
    EXPECT_EQ(seg.kind, OverlayShape::Kind::Segments);
    ASSERT_EQ(seg.points.size(), 2);
    expectPoint(seg.points[0], lm[0], "p_ln1");
    expectPoint(seg.points[1], lm[1], "p_ln2");
    // The arrow starts at the segment centre, is normal to it and points to the target side.
    const OverlayShape& arrow = L->shapes[2];
    ASSERT_GE(arrow.points.size(), 2);
    const cv::Point2d c = 0.5 * (lm[0] + lm[1]), d = lm[1] - lm[0];
    expectPoint(arrow.points[0], c, "arrow base");
    const cv::Point2d a(arrow.points[1].x() - c.x, arrow.points[1].y() - c.y);
    EXPECT_NEAR(a.dot(d) / (cv::norm(a) * cv::norm(d)), 0.0, 1e-9);
    const auto& t = f.target.target_px[static_cast<std::size_t>(side)];
    EXPECT_GT(a.dot(0.5 * (t[0] + t[1]) - c), 0.0);
    bool labelled = false;
    for (const OverlayShape& s : L->shapes)
      labelled |= s.kind == OverlayShape::Kind::Text && s.text == "landmark";
    EXPECT_TRUE(labelled);
  }
}

TEST(TargetOverlays, TargetGraspPointsAndErrorLinesBothSides) {
  const FrameResult& f = frameWithTarget();
  for (int side = 0; side < 2; ++side) {
    SCOPED_TRACE(side);
    const auto layers = build(f, side);
    const OverlayLayer* L = find(layers, "target_grasp");
    ASSERT_NE(L, nullptr);
    ASSERT_FALSE(L->shapes.empty());
    const auto& t = f.target.target_px[static_cast<std::size_t>(side)];
    const OverlayShape& pts = L->shapes[0];
    EXPECT_EQ(pts.kind, OverlayShape::Kind::Points);
    EXPECT_EQ(pts.marker, OverlayShape::Marker::Square);
    ASSERT_EQ(pts.points.size(), 2);
    expectPoint(pts.points[0], t[0], "p1*");
    expectPoint(pts.points[1], t[1], "p2*");
    // Current -> target lines in the colour of each grasp point.
    const ImageGrasp& g = f.grasp[static_cast<std::size_t>(side)];
    ASSERT_TRUE(g.valid);
    int found = 0;
    for (const OverlayShape& s : L->shapes) {
      if (s.kind != OverlayShape::Kind::Segments || s.points.size() != 2) continue;
      for (int i = 0; i < 2; ++i) {
        const cv::Point2d& cur = i == 0 ? g.p1_px : g.p2_px;
        if (std::abs(s.points[0].x() - cur.x) < 1e-9 && std::abs(s.points[0].y() - cur.y) < 1e-9 &&
            std::abs(s.points[1].x() - t[static_cast<std::size_t>(i)].x) < 1e-9 &&
            std::abs(s.points[1].y() - t[static_cast<std::size_t>(i)].y) < 1e-9) {
          EXPECT_EQ(s.color, widgets::graspPointColor(i));
          ++found;
        }
      }
    }
    EXPECT_EQ(found, 2);
  }
}

TEST(TargetOverlays, TargetBoxAndCurrentBoxBothSides) {
  const FrameResult& f = frameComputingTarget();
  for (int side = 0; side < 2; ++side) {
    SCOPED_TRACE(side);
    const auto layers = build(f, side);
    const OverlayLayer* L = find(layers, "target_box");
    ASSERT_NE(L, nullptr);
    ASSERT_GE(L->shapes.size(), 2u);
    const OverlayShape& box = L->shapes[0];
    const OverlayShape& cur = L->shapes[1];
    EXPECT_EQ(box.kind, OverlayShape::Kind::Polygon);
    EXPECT_FALSE(box.dashed);
    EXPECT_TRUE(cur.dashed);
    ASSERT_EQ(box.points.size(), 4);
    ASSERT_EQ(cur.points.size(), 4);
    for (int k = 0; k < 4; ++k) {
      expectPoint(box.points[k],
                  f.target.target_box_px[static_cast<std::size_t>(side)][static_cast<std::size_t>(k)],
                  "p_bb*");
      expectPoint(cur.points[k],
                  f.target.current_box_px[static_cast<std::size_t>(side)][static_cast<std::size_t>(k)],
                  "box");
    }
  }
}

TEST(TargetOverlays, CurrentBoxOfLaterFramesIsTheGeneratorsConstructionOnThatFrame) {
  // On the frame it ran, the generator's box is drawn; recomputing it from the same
  // contour and grasp (as done for later frames) gives the same corners.
  FrameResult f = frameComputingTarget();
  ASSERT_TRUE(f.target.computed_this_frame);
  f.target.computed_this_frame = false;
  for (int side = 0; side < 2; ++side) {
    SCOPED_TRACE(side);
    const auto layers = build(f, side);
    const OverlayShape& cur = find(layers, "target_box")->shapes.at(1);
    ASSERT_TRUE(cur.dashed);
    ASSERT_EQ(cur.points.size(), 4);
    for (int k = 0; k < 4; ++k) {
      const cv::Point2d& e =
          f.target.current_box_px[static_cast<std::size_t>(side)][static_cast<std::size_t>(k)];
      EXPECT_NEAR(cur.points[k].x(), e.x, 1e-6);
      EXPECT_NEAR(cur.points[k].y(), e.y, 1e-6);
    }
  }
  // A later frame: the box follows the object (encloses this frame's contour).
  const FrameResult& later = frameWithTarget();
  if (later.target.computed_this_frame) GTEST_SKIP() << "target recomputed on every frame";
  const auto layers = build(later, 0);
  const OverlayShape& cur = find(layers, "target_box")->shapes.at(1);
  ASSERT_EQ(cur.points.size(), 4);
  // Convex box: every contour point on the inner side of all four edges (1e-6 px tolerance).
  const auto cross = [](QPointF a, QPointF b, QPointF p) {
    return (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
  };
  const double orient = cross(cur.points[0], cur.points[1], cur.points[2]) > 0 ? 1.0 : -1.0;
  for (const cv::Point2d& p : later.left_perception.selectedObject()->external().points)
    for (int k = 0; k < 4; ++k) {
      const QPointF a = cur.points[k], b = cur.points[(k + 1) % 4];
      EXPECT_GE(orient * cross(a, b, QPointF(p.x, p.y)) / std::hypot(b.x() - a.x(), b.y() - a.y()), -1e-6);
    }
}

TEST(TargetOverlays, InfeasibleTargetIsDrawnInTheWarningColourWithItsReason) {
  FrameResult f = frameWithTarget();
  const auto feasible = build(f, 0);
  f.target.status = TargetStatus::Infeasible;
  f.target.message =
      "grasp-size test: grasp 120 mm longer than the landmark 90 mm; observability test: corner 2";
  const auto layers = build(f, 0);
  const OverlayLayer* L = find(layers, "target_box");
  const OverlayLayer* ok = find(feasible, "target_box");
  ASSERT_TRUE(L && ok && !L->shapes.empty() && !ok->shapes.empty());
  EXPECT_NE(L->shapes[0].color, ok->shapes[0].color);
  EXPECT_GT(L->shapes[0].color.red(), 200);  // orange
  const OverlayShape* reason = nullptr;
  for (const OverlayShape& s : L->shapes)
    if (s.kind == OverlayShape::Kind::Text) reason = &s;
  ASSERT_NE(reason, nullptr);
  EXPECT_TRUE(reason->text.contains("infeasible"));
  EXPECT_TRUE(reason->text.contains("grasp-size test: grasp 120 mm"));
  EXPECT_TRUE(reason->text.contains("\nobservability test"));  // one line per test
  EXPECT_EQ(reason->color, L->shapes[0].color);
}

TEST(TargetOverlays, NoTargetNoTargetShapesButTheLandmark) {
  FrameResult f = frameWithTarget();
  f.target.status = TargetStatus::NoGrasp;
  const auto layers = build(f, 1);
  ASSERT_NE(find(layers, "target_grasp"), nullptr);
  EXPECT_TRUE(find(layers, "target_grasp")->shapes.empty());
  EXPECT_TRUE(find(layers, "target_box")->shapes.empty());
  EXPECT_FALSE(find(layers, "landmark")->shapes.empty());
  f.target.status = TargetStatus::NoLandmark;
  EXPECT_TRUE(find(build(f, 1), "landmark")->shapes.empty());
  f.target_ran = false;
  f.target.status = TargetStatus::Ok;
  EXPECT_TRUE(find(build(f, 1), "target_box")->shapes.empty());
}

TEST(TargetOverlays, NonFinitePointsAreSkipped) {
  FrameResult f = frameWithTarget();
  f.target.target_box_px[0][2] = cv::Point2d(NAN, NAN);
  f.target.target_px[0][1] = cv::Point2d(NAN, 3);
  const auto layers = build(f, 0);
  for (const char* id : {"target_grasp", "target_box"})
    for (const OverlayShape& s : find(layers, id)->shapes)
      for (const QPointF& p : s.points) EXPECT_TRUE(std::isfinite(p.x()) && std::isfinite(p.y())) << id;
}

TEST(TargetOverlays, TrackingWindowOneSegmentPerEntryAppliedEmphasised) {
  FrameResult f = frameWithTarget();
  ASSERT_TRUE(f.left_tracking.has_value());
  // Make a window of three entries with distinct positions; entry 7 applied.
  TrackingResult& t = *f.left_tracking;
  t.window.clear();
  for (int i = 0; i < 3; ++i) {
    WindowSummary w;
    w.id = 5 + i;
    w.origin_frame = i;
    w.last_frame = 10 + i;
    w.last_failed = i;
    w.p1_px = {100.0 + i, 200.0};
    w.p2_px = {150.0 + i, 210.0 + i};
    t.window.push_back(w);
  }
  t.window_entry_id = 7;
  const OverlayLayer* L = nullptr;
  const auto layers = build(f, 0);
  L = find(layers, "tracking_window");
  ASSERT_NE(L, nullptr);
  std::vector<const OverlayShape*> segs;
  std::vector<QString> texts;
  for (const OverlayShape& s : L->shapes) {
    if (s.kind == OverlayShape::Kind::Segments) segs.push_back(&s);
    if (s.kind == OverlayShape::Kind::Text) texts.push_back(s.text);
  }
  ASSERT_EQ(segs.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    expectPoint(segs[static_cast<std::size_t>(i)]->points[0], t.window[static_cast<std::size_t>(i)].p1_px,
                "p1");
    expectPoint(segs[static_cast<std::size_t>(i)]->points[1], t.window[static_cast<std::size_t>(i)].p2_px,
                "p2");
  }
  EXPECT_GT(segs[2]->width_px, segs[0]->width_px);
  EXPECT_GT(segs[2]->width_px, segs[1]->width_px);
  ASSERT_EQ(texts.size(), 3u);
  EXPECT_TRUE(texts[0].startsWith("#5") && texts[0].contains("0 failed"));
  EXPECT_TRUE(texts[2].startsWith("#7") && texts[2].contains("applied") && texts[2].contains("2 failed"));
  // The right image has no tracking window.
  EXPECT_TRUE(find(build(f, 1), "tracking_window")->shapes.empty());
}

TEST(TargetOverlays, RealTrackingWindowOfTheEngine) {
  const FrameResult& f = frameWithTarget();
  ASSERT_TRUE(f.left_tracking.has_value());
  ASSERT_FALSE(f.left_tracking->window.empty());
  const auto layers = build(f, 0);
  int segs = 0;
  for (const OverlayShape& s : find(layers, "tracking_window")->shapes)
    segs += s.kind == OverlayShape::Kind::Segments;
  EXPECT_EQ(segs, static_cast<int>(f.left_tracking->window.size()));
}

TEST(TargetOverlays, HiddenLayersAreNotBuilt) {
  const FrameResult& f = frameWithTarget();
  widgets::OverlayOptions opt;
  opt.visible = [](const QString& id) { return id != "target_box" && id != "landmark"; };
  const auto layers = widgets::buildOverlays(f, opt);
  EXPECT_EQ(find(layers, "target_box"), nullptr);
  EXPECT_EQ(find(layers, "landmark"), nullptr);
  EXPECT_NE(find(layers, "target_grasp"), nullptr);
  EXPECT_NE(find(layers, "tracking_window"), nullptr);
}

TEST(TargetOverlays, LandmarkIsPaintedOnTheImage) {
  const FrameResult& f = frameWithTarget();
  widgets::ImageView view;
  QImage img(f.left_gray.cols, f.left_gray.rows, QImage::Format_Grayscale8);
  img.fill(0);
  view.setImage(img);
  view.setLayers(build(f, 0));
  const QImage out = view.renderComposite();
  const auto& lm = f.target.landmark_px[0];
  // A quarter along the segment (the centre carries the arrow, the ends the markers).
  const cv::Point2d p = 0.75 * lm[0] + 0.25 * lm[1];
  const QColor c = out.pixelColor(static_cast<int>(p.x), static_cast<int>(p.y));
  EXPECT_GT(c.red(), 150);
  EXPECT_LT(c.green(), 140);
  EXPECT_GT(c.blue(), 150);
}

TEST(TargetOverlays, LegacyLayerIdsOfOldSessionsStillApply) {
  widgets::ImagePanel panel("left");
  EXPECT_TRUE(panel.view()->layerVisible("target_box"));
  panel.restoreState({{"layers", {{"target", false}, {"tracking", true}}}});
  EXPECT_FALSE(panel.view()->layerVisible("target_grasp"));
  EXPECT_FALSE(panel.view()->layerVisible("target_box"));
  EXPECT_TRUE(panel.view()->layerVisible("tracking_window"));
  // New ids win over the legacy ones when both are saved.
  panel.restoreState({{"layers", {{"target", false}, {"target_box", true}}}});
  EXPECT_TRUE(panel.view()->layerVisible("target_box"));
}

TEST(TrajectoryPlot, TargetMarkersOfEachImage) {
  const auto& h = defaultSceneFrames();
  widgets::TrajectoryPlot plot;
  plot.setHistory(h, static_cast<int>(h.size()) - 1);
  const FrameResult& f = frameWithTarget();
  for (int side = 0; side < 2; ++side) {
    SCOPED_TRACE(side);
    for (int k = 0; k < 2; ++k) {
      QCPCurve* g = plot.targetCurve(side, k);
      ASSERT_NE(g, nullptr);
      ASSERT_GE(g->dataCount(), 1);
      // The last marker is the current target (it changes only with a new target).
      const auto last = g->data()->at(g->dataCount() - 1);
      EXPECT_NEAR(last->key,
                  f.target.target_px[static_cast<std::size_t>(side)][static_cast<std::size_t>(k)].x, 1e-9);
      EXPECT_NEAR(last->value,
                  f.target.target_px[static_cast<std::size_t>(side)][static_cast<std::size_t>(k)].y, 1e-9);
    }
  }
  // Same target on every frame -> one marker per point, not one per frame.
  int targets = 0;
  cv::Point2d prev(NAN, NAN);
  for (const auto& fr : h)
    if (fr->target_ran && fr->target.valid() && fr->target.target_px[0][0] != prev) {
      prev = fr->target.target_px[0][0];
      ++targets;
    }
  EXPECT_EQ(plot.targetCurve(0, 0)->dataCount(), targets);
}

TEST(TrajectoryLayer, ShowsTheTargetPoints) {
  const auto& h = defaultSceneFrames();
  const FrameResult& f = frameWithTarget();
  for (int side = 0; side < 2; ++side) {
    const OverlayLayer L = widgets::trajectoryLayer(h, static_cast<int>(h.size()) - 1, side);
    const OverlayShape* markers = nullptr;
    for (const OverlayShape& s : L.shapes)
      if (s.kind == OverlayShape::Kind::Points && s.marker == OverlayShape::Marker::Square) markers = &s;
    ASSERT_NE(markers, nullptr) << side;
    ASSERT_GE(markers->points.size(), 2);
    expectPoint(markers->points[markers->points.size() - 2],
                f.target.target_px[static_cast<std::size_t>(side)][0], "p1*");
    expectPoint(markers->points[markers->points.size() - 1],
                f.target.target_px[static_cast<std::size_t>(side)][1], "p2*");
  }
}

TEST(FrameOverlays, SelectedGraspIsTheTrackedOneWhenNoSearchRan) {
  const FrameResult* searched = nullptr;
  const FrameResult* tracked = nullptr;
  for (const auto& f : defaultSceneFrames()) {
    if (f->search_ran && !searched) searched = f.get();
    if (!f->search_ran && f->left_tracking && f->left_tracking->has_grasp) tracked = f.get();
  }
  ASSERT_TRUE(searched && tracked);
  auto firstSegment = [](const FrameResult& f, int selected) {
    widgets::OverlayOptions opt;
    opt.selected_grasp = selected;
    const auto layers = widgets::buildOverlays(f, opt);
    const OverlayLayer* L = find(layers, "selected");
    EXPECT_TRUE(L && !L->shapes.empty());
    return L && !L->shapes.empty() ? L->shapes.front().points : QVector<QPointF>{};
  };
  const Grasp& s = searched->left_search.grasps.at(static_cast<std::size_t>(searched->left_search.selected));
  auto seg = firstSegment(*searched, -1);
  ASSERT_EQ(seg.size(), 2);
  expectPoint(seg[0], s.p1_px, "searched p1");
  expectPoint(seg[1], s.p2_px, "searched p2");
  // Tracking frame: the tracker's grasp on this frame's object, not the old search's.
  seg = firstSegment(*tracked, -1);
  ASSERT_EQ(seg.size(), 2);
  expectPoint(seg[0], tracked->left_tracking->grasp.p1_px, "tracked p1");
  expectPoint(seg[1], tracked->left_tracking->grasp.p2_px, "tracked p2");
  // A grasp the user picked in the table is shown as it is.
  seg = firstSegment(*tracked, 0);
  ASSERT_EQ(seg.size(), 2);
  expectPoint(seg[0], tracked->left_search.grasps.at(0).p1_px, "picked p1");
}

TEST(FrameOverlays, SearchLayersOnlyOnTheContourTheSearchIndexes) {
  FrameResult f;
  ObjectDescription obj;
  Contour c;
  for (int i = 0; i < 40; ++i) c.points.push_back({10.0 + i, 20.0 + (i % 2)});
  obj.contours.push_back(c);
  f.left_perception.objects.push_back(obj);
  f.left_perception.selected = 0;
  f.left_search.curvature_deg = {std::vector<double>(40, 170.0)};
  GraspRegion r;
  r.first = 3;
  r.last = 8;
  f.left_search.regions = {r};
  auto regions = [](const FrameResult& fr) {
    widgets::OverlayOptions opt;
    opt.visible = [](const QString& id) { return id == "regions"; };
    const auto layers = widgets::buildOverlays(fr, opt);
    const OverlayLayer* L = find(layers, "regions");
    return L ? static_cast<int>(L->shapes.size()) : -1;
  };
  f.search_ran = true;
  EXPECT_EQ(regions(f), 1);
  f.search_ran = false;  // a copy of the search, same contour (still scene)
  EXPECT_EQ(regions(f), 1);
  f.left_perception.objects[0].contours[0].points.pop_back();  // the object moved: another contour
  EXPECT_EQ(regions(f), -1);
}

// The segmentation layers (widgets/segmentation_overlays.hpp) read plain PerceptionResult
// fields: known answers on hand-made results.
#include <gtest/gtest.h>

#include "widgets/frame_overlays.hpp"
#include "widgets/segmentation_overlays.hpp"

using namespace gw;

namespace {

const widgets::OverlayLayer* findLayer(const std::vector<widgets::OverlayLayer>& layers, const char* id) {
  for (const auto& l : layers)
    if (l.id == id) return &l;
  return nullptr;
}

}  // namespace

TEST(SegmentationOverlays, DistanceColoursFollowTheThreshold) {
  EXPECT_EQ(qAlpha(widgets::distanceColour(0.1)), 0);  // floor: transparent
  const QRgb half = widgets::distanceColour(0.5);
  EXPECT_GT(qAlpha(half), 0);
  EXPECT_EQ(qRed(half), 0);  // blue-cyan below t
  const QRgb at_t = qUnpremultiply(widgets::distanceColour(1.0));
  EXPECT_EQ(qRed(at_t), 255);
  EXPECT_GT(qGreen(at_t), 250);  // yellow at t
  const QRgb far = qUnpremultiply(widgets::distanceColour(3.0));
  EXPECT_EQ(qRed(far), 255);
  EXPECT_LT(qGreen(far), 5);  // red at 3 t
}

TEST(SegmentationOverlays, BorderModelImagesShowTheModelAndTheDistance) {
  PerceptionResult per;
  BorderModelResult& bm = per.segmentation.border_model;
  bm.colour = true;
  bm.background = cv::Mat3f(20, 30, cv::Vec3f(50.f, 0.f, 0.f));  // L* 50, neutral: sRGB ~119
  bm.threshold_sigma = 4;
  bm.distance = cv::Mat1f::zeros(20, 30);
  bm.distance(cv::Rect(10, 5, 5, 5)).setTo(12.f);  // 3 t
  widgets::OverlayLayer bg, dist;
  widgets::addBackgroundShapes(bg, per);
  widgets::addDistanceShapes(dist, per);
  ASSERT_FALSE(bg.shapes.empty());
  const QColor c = bg.shapes.front().image.pixelColor(3, 3);
  EXPECT_NEAR(c.red(), 119, 3);
  EXPECT_EQ(c.red(), c.green());
  ASSERT_FALSE(dist.shapes.empty());
  const QImage& d = dist.shapes.front().image;
  EXPECT_EQ(qAlpha(d.pixel(2, 2)), 0);
  EXPECT_EQ(QColor(qUnpremultiply(d.pixel(12, 7))).red(), 255);
  EXPECT_TRUE(dist.shapes.back().text.contains("t = 4.0 sigma")) << dist.shapes.back().text.toStdString();

  widgets::OverlayLayer none;  // the threshold path leaves the border model empty
  widgets::addDistanceShapes(none, PerceptionResult{});
  widgets::addBackgroundShapes(none, PerceptionResult{});
  EXPECT_TRUE(none.shapes.empty());
}

TEST(SegmentationOverlays, WallsLayerJoinsEachTopPointToItsBase) {
  FrameResult f;
  ObjectWallsResult& w = f.left_perception.walls;
  w.searched = w.applied = true;
  w.centre_px = {50, 50};
  w.offset_px = {0, 10};
  w.convergence = -0.1;  // b(p) = p + (0, 10) - 0.1 (p - centre)
  w.added_px = 321;
  w.top_outline_px = {{50, 50}, {60, 50}};
  const auto layers = widgets::buildOverlays(f, widgets::OverlayOptions{});
  const widgets::OverlayLayer* L = findLayer(layers, "walls");
  ASSERT_NE(L, nullptr);
  ASSERT_EQ(L->shapes.size(), 4u);  // offsets, top points, base points, label
  const auto& base = L->shapes[2].points;
  ASSERT_EQ(base.size(), 2);
  EXPECT_EQ(base[0], QPointF(50, 60));
  EXPECT_EQ(base[1], QPointF(59, 60));
  EXPECT_TRUE(L->shapes[3].text.contains("321 px added"));

  w.applied = false;  // searched, none found: nothing drawn
  const widgets::OverlayLayer* none =
      findLayer(widgets::buildOverlays(f, widgets::OverlayOptions{}), "walls");
  ASSERT_NE(none, nullptr);
  EXPECT_TRUE(none->shapes.empty());
}

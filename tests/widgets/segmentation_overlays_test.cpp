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

TEST(SegmentationOverlays, FloorModelLayersShowTheFloorTheDistanceTheShadowAndTheObject) {
  PerceptionResult per;
  FloorSegmentationResult& fs = per.segmentation.floor;
  fs.model.colour = true;
  fs.model.floor_lab = cv::Mat3f(20, 30, cv::Vec3f(50.f, 0.f, 0.f));  // L* 50, neutral: sRGB ~119
  fs.threshold_sigma = 4;
  fs.model.distance = cv::Mat1f::zeros(20, 30);
  fs.model.distance(cv::Rect(10, 5, 5, 5)).setTo(12.f);  // 3 t
  fs.model.shadow = cv::Mat1b::zeros(20, 30);
  fs.model.shadow(cv::Rect(0, 10, 30, 10)).setTo(255);
  fs.mask = cv::Mat1b::zeros(20, 30);
  fs.mask(cv::Rect(10, 5, 5, 10)).setTo(255);  // overlaps the shadow's rows 10-14
  widgets::OverlayLayer floor, dist, shadow, object;
  widgets::addFloorShapes(floor, per);
  widgets::addDistanceShapes(dist, per);
  widgets::addShadowShapes(shadow, per);
  widgets::addObjectLabelShapes(object, per);
  ASSERT_FALSE(floor.shapes.empty());
  const QColor c = floor.shapes.front().image.pixelColor(3, 3);
  EXPECT_NEAR(c.red(), 119, 3);
  EXPECT_EQ(c.red(), c.green());
  ASSERT_FALSE(dist.shapes.empty());
  const QImage& d = dist.shapes.front().image;
  EXPECT_EQ(qAlpha(d.pixel(2, 2)), 0);
  EXPECT_EQ(QColor(qUnpremultiply(d.pixel(12, 7))).red(), 255);
  EXPECT_TRUE(dist.shapes.back().text.contains("t = 4.0 sigma")) << dist.shapes.back().text.toStdString();
  ASSERT_EQ(shadow.shapes.size(), 1u);
  const QImage& sh = shadow.shapes.front().image;
  EXPECT_GT(qAlpha(sh.pixel(2, 12)), 0);   // shadow
  EXPECT_EQ(qAlpha(sh.pixel(12, 12)), 0);  // object over the shadow: not drawn as shadow
  EXPECT_EQ(qAlpha(sh.pixel(2, 2)), 0);    // floor
  ASSERT_EQ(object.shapes.size(), 1u);
  EXPECT_GT(qAlpha(object.shapes.front().image.pixel(12, 12)), 0);
  EXPECT_EQ(qAlpha(object.shapes.front().image.pixel(2, 12)), 0);

  widgets::OverlayLayer none;  // the threshold path leaves the floor model empty
  widgets::addDistanceShapes(none, PerceptionResult{});
  widgets::addFloorShapes(none, PerceptionResult{});
  widgets::addShadowShapes(none, PerceptionResult{});
  widgets::addObjectLabelShapes(none, PerceptionResult{});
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

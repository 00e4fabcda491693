// On-screen painting of the image view: decimated long polylines still pass through
// their vertices, the mask image is converted once per mask buffer.
#include <gtest/gtest.h>

#include "widgets/frame_overlays.hpp"
#include "widgets/image_view.hpp"

using namespace gw;

TEST(ImageView, LongPolylinePaintedOnScreenAlongItsVertices) {
  widgets::ImageView view;
  view.resize(400, 300);
  QImage img(400, 300, QImage::Format_Grayscale8);
  img.fill(0);
  view.setImage(img);
  view.setView(1.0, QPointF(0, 0));
  widgets::OverlayShape s;
  s.kind = widgets::OverlayShape::Kind::Polyline;
  s.color = Qt::red;
  s.width_px = 2.0;
  // A staircase of 1-px steps (like a pixel-border contour): 300 vertices.
  for (int i = 0; i < 150; ++i) s.points << QPointF(50 + i, 100 + i) << QPointF(51 + i, 100 + i);
  view.setLayers({widgets::OverlayLayer{"contours_external", "c", {s}}});
  const QImage shot = view.grab().toImage();
  int red = 0;
  for (int i = 0; i < 150; i += 10) {
    const QColor c = shot.pixelColor(50 + i, 100 + i);
    red += c.red() > 120 && c.green() < 80;
  }
  EXPECT_EQ(red, 15);
  EXPECT_LT(qRed(shot.pixel(120, 40)), 10);  // nothing far from the line
}

TEST(FrameOverlays, MaskImageConvertedOncePerMaskBuffer) {
  FrameResult f;
  f.left_perception.binarization.mask = cv::Mat1b(30, 40, uchar(0));
  f.left_perception.binarization.mask(cv::Rect(5, 5, 10, 10)) = 255;
  widgets::OverlayOptions opt;
  opt.visible = [](const QString& id) { return id == "mask"; };
  const auto a = widgets::buildOverlays(f, opt), b = widgets::buildOverlays(f, opt);
  ASSERT_EQ(a.size(), 1u);
  ASSERT_EQ(a[0].shapes.size(), 1u);
  EXPECT_EQ(a[0].shapes[0].image.cacheKey(), b[0].shapes[0].image.cacheKey());
  EXPECT_GT(qAlpha(a[0].shapes[0].image.pixel(7, 7)), 0);
  EXPECT_EQ(qAlpha(a[0].shapes[0].image.pixel(20, 20)), 0);
  // Another mask (another buffer): converted anew.
  FrameResult g = f;
  g.left_perception.binarization.mask = cv::Mat1b(30, 40, uchar(255));
  const auto c = widgets::buildOverlays(g, opt);
  EXPECT_NE(c[0].shapes[0].image.cacheKey(), a[0].shapes[0].image.cacheKey());
  EXPECT_GT(qAlpha(c[0].shapes[0].image.pixel(20, 20)), 0);
}

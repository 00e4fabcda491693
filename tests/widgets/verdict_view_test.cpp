// The teaching verdict (widgets/teaching_overlays.hpp verdictOf, widgets/verdict_view.hpp):
// on a drawn 120 x 40 rectangle a grasp across its middle holds every criterion and one from a
// long side to a corner fails some; the rows follow the core's checks one to one, the
// text carries the core's quality, and the painted widget shows green and red where they are.
#include <gtest/gtest.h>

#include <QImage>

#include "grasp/pair_inspection.hpp"
#include "perception/perception.hpp"
#include "support/test_support.hpp"
#include "widgets/teaching_overlays.hpp"
#include "widgets/verdict_view.hpp"

using namespace gw;

namespace {

/// The object perception finds in a drawn 120 x 40 rectangle.
ObjectDescription rectangle() {
  const PerceptionResult per =
      perceive(test::drawPolygon({160, 80}, {{20, 20}, {140, 20}, {140, 60}, {20, 60}}, 220, 30));
  EXPECT_NE(per.selectedObject(), nullptr);
  return per.selectedObject() ? *per.selectedObject() : ObjectDescription{};
}

/// Point of the contour nearest to p.
LocationCoord at(const ObjectDescription& o, cv::Point2d p) { return nearestContourPoint(o, p); }

int countColour(const QImage& img, QColor c) {
  int n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      const QColor q = img.pixelColor(x, y);
      n += std::abs(q.red() - c.red()) < 40 && std::abs(q.green() - c.green()) < 40 &&
           std::abs(q.blue() - c.blue()) < 40;
    }
  return n;
}

QImage paint(widgets::VerdictView& v) {
  v.resize(360, 320);
  QImage img(v.size(), QImage::Format_RGB32);
  img.fill(Qt::white);
  v.render(&img);
  return img;
}

}  // namespace

TEST(Verdict, RowsFollowTheCoreChecksAndTheTextHasItsQuality) {
  const ObjectDescription obj = rectangle();
  const GraspParams prm;
  for (const auto& [a, b] : {std::pair{cv::Point2d(80, 20), cv::Point2d(80, 60)},
                             std::pair{cv::Point2d(50, 20), cv::Point2d(140, 60)}}) {
    const PairInspection in = inspectPair(obj, at(obj, a), at(obj, b), prm);
    SCOPED_TRACE(in.eval.reasons());
    const widgets::Verdict v = widgets::verdictOf(in, prm);
    ASSERT_EQ(v.rows.size(), in.eval.checks.size());
    for (std::size_t i = 0; i < v.rows.size(); ++i) {
      EXPECT_EQ(v.rows[i].ok, !in.eval.checks[i].failed);
      EXPECT_EQ(v.rows[i].criterion, QString(name(in.eval.checks[i].criterion)));
      EXPECT_EQ(v.rows[i].threshold, QString::number(in.eval.checks[i].threshold, 'f', 1));
    }
    const QString text = v.plainText();
    EXPECT_TRUE(text.contains(QString::number(in.eval.quality, 'f', 3))) << text.toStdString();
    EXPECT_TRUE(text.contains(in.eval.stable() ? "stable" : "unstable")) << text.toStdString();
  }
}

TEST(Verdict, PaintedGreenForAStableGraspAndRedWhereACriterionFails) {
  const ObjectDescription obj = rectangle();
  const GraspParams prm;
  widgets::VerdictView view;
  const PairInspection good = inspectPair(obj, at(obj, {80, 20}), at(obj, {80, 60}), prm);
  ASSERT_TRUE(good.eval.stable());
  view.setVerdict(widgets::verdictOf(good, prm));
  const QImage ok = paint(view);
  EXPECT_GT(countColour(ok, QColor(32, 160, 64)), 50);
  EXPECT_EQ(countColour(ok, QColor(224, 48, 48)), 0);
  const PairInspection bad = inspectPair(obj, at(obj, {50, 20}), at(obj, {140, 60}), prm);
  ASSERT_FALSE(bad.eval.stable());
  view.setVerdict(widgets::verdictOf(bad, prm));
  EXPECT_GT(countColour(paint(view), QColor(224, 48, 48)), 50);
  EXPECT_EQ(view.toPlainText(), widgets::verdictOf(bad, prm).plainText());
}

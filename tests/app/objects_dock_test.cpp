// The Objects dock offscreen on a colour image with two whole objects and a larger one cut by
// the image border (the scene of ObjectGrasps.EveryObjectHasItsGraspAndTheCutOneIsNotSelected):
// one row per object with its grasp, the selected one marked and whole, the cut one marked and
// not eligible, the rows those of the core (graspEveryObject), the column layout saved.
#include <gtest/gtest.h>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "objects_dock.hpp"
#include "workbench_fixture.hpp"

using namespace gw;
using namespace gw::app;
using gw::test::Workbench;

namespace {

QString threeObjects() {
  cv::Mat3b img(300, 400, cv::Vec3b(180, 182, 186));
  cv::rectangle(img, cv::Rect(0, 100, 90, 120), cv::Scalar(245, 245, 245), cv::FILLED);  // cut by the border
  cv::rectangle(img, cv::Rect(150, 60, 70, 40), cv::Scalar(245, 245, 245), cv::FILLED);
  cv::circle(img, cv::Point(300, 200), 30, cv::Scalar(40, 40, 40), cv::FILLED);
  const std::string path = gw::test::tempDir() + "/three_objects.png";
  EXPECT_TRUE(cv::imwrite(path, img));
  return QString::fromStdString(path);
}

}  // namespace

TEST(ObjectsDock, EveryObjectHasARowWithItsGraspTheSelectedAndTheCutOnesMarked) {
  Workbench b;
  b.open(threeObjects());
  ObjectsDock* d = b.window.objectsDock();
  ASSERT_NE(d, nullptr);
  d->refresh();
  const FramePtr f = b.session.playback()->currentFrame();
  ASSERT_TRUE(f);
  ASSERT_EQ(f->left_perception.objects.size(), 3u) << f->left_perception.message;
  ASSERT_EQ(d->table()->rowCount(), 3);
  ASSERT_EQ(d->rows().size(), 3u);
  int selected = 0, cut = 0;
  for (int i = 0; i < 3; ++i) {
    const ObjectGrasp& r = d->rows()[static_cast<std::size_t>(i)];
    SCOPED_TRACE(i);
    EXPECT_TRUE(r.has_grasp) << r.message;
    const QStringList want = ObjectsDock::rowCells(r);
    for (int c = 0; c < want.size(); ++c)
      EXPECT_EQ(d->table()->item(i, c)->text(), want[c]) << "column " << c;
    EXPECT_EQ(d->table()->item(i, 1)->text(), r.selected ? "★" : "");
    EXPECT_EQ(d->table()->item(i, 2)->text(), r.touches_border ? "cut" : "whole");
    if (r.selected) {
      ++selected;
      EXPECT_FALSE(r.touches_border);
      ASSERT_FALSE(f->left_search.grasps.empty());
      EXPECT_EQ(r.grasp.p1_px, f->left_search.grasps.front().p1_px);  // the frame's own search
    }
    if (r.touches_border) {
      ++cut;
      EXPECT_EQ(d->table()->item(i, 3)->text(), "no");
    }
  }
  EXPECT_EQ(selected, 1);
  EXPECT_EQ(cut, 1);
  EXPECT_EQ(d->summaryLabel()->text(), "3 objects · 1 cut by the image border · 3 with a grasp");
  EXPECT_TRUE(b.errors.isEmpty()) << b.errors.join("\n").toStdString();
}

TEST(ObjectsDock, ColumnLayoutRoundTripsThroughASessionFile) {
  Workbench b;
  b.open(threeObjects());
  ObjectsDock* d = b.window.objectsDock();
  d->table()->horizontalHeader()->moveSection(10, 0);  // the status first
  const QString path = QString::fromStdString(gw::test::tempDir() + "/objects.gwsession");
  ASSERT_TRUE(b.window.actions()->saveSession(path));
  Workbench b2;
  ASSERT_TRUE(b2.window.actions()->loadSession(path));
  EXPECT_EQ(b2.window.objectsDock()->table()->horizontalHeader()->logicalIndex(0), 10);
}

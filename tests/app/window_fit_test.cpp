// The workbench fits a 1366 x 768 laptop screen with every dock in its default place:
// the window's minimum size, which the docks' minimum sizes add up to, is at most that.
#include <gtest/gtest.h>
#include <QDockWidget>
#include <QTest>

#include "main_window.hpp"
#include "widgets/verdict_view.hpp"
#include "workbench_fixture.hpp"

using gw::test::sceneDefault;
using gw::test::Workbench;

TEST(WindowFit, MinimumSizeFitsA1366x768Screen) {
  Workbench w;
  w.open(sceneDefault());
  w.window.show();
  QTest::qWait(1500);  // the frame's results filled every dock
  const QSize min = w.window.minimumSizeHint().expandedTo(w.window.minimumSize());
  std::string docks;
  for (QDockWidget* d : w.window.findChildren<QDockWidget*>())
    docks += d->objectName().toStdString() + " " + std::to_string(d->minimumSizeHint().width()) + "x" +
             std::to_string(d->minimumSizeHint().height()) + "; ";
  EXPECT_LE(min.width(), 1366) << docks;
  EXPECT_LE(w.window.width(), 1366) << docks;
  EXPECT_LE(min.height(), 768 - 40) << docks;  // a panel or title bar takes the rest
}

// The guided demo points the class at the teaching dock's verdict: at 1366 x 768, with the
// dock in its default place, the verdict lies inside the dock (not clipped off its edge).
TEST(WindowFit, TeachingVerdictIsInsideItsDockAt1366x768) {
  Workbench w;
  w.open(sceneDefault());
  w.window.resize(1366, 768);
  w.window.show();
  auto* dock = w.window.findChild<QDockWidget*>("teaching");
  ASSERT_NE(dock, nullptr);
  dock->show();
  dock->raise();
  QTest::qWait(1500);
  auto* verdict = dock->findChild<gw::widgets::VerdictView*>("teachingVerdict");
  ASSERT_NE(verdict, nullptr);
  ASSERT_TRUE(verdict->isVisible());
  const QPoint right_edge = verdict->mapTo(dock, QPoint(verdict->width(), 0));
  EXPECT_LE(right_edge.x(), dock->width()) << "dock " << dock->width() << " px wide";
  EXPECT_GE(verdict->width(), 200);
}

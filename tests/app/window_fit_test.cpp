// The workbench fits a 1366 x 768 laptop screen with every dock in its default place:
// the window's minimum size, which the docks' minimum sizes add up to, is at most that.
#include <gtest/gtest.h>
#include <QDockWidget>
#include <QTest>

#include "main_window.hpp"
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

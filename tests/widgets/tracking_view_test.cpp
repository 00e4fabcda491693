// The tracking panel's view of one frame: window table rows and the translation diagnostics.
#include <gtest/gtest.h>
#include <QTableWidget>

#include "widgets/tracking_view.hpp"

using namespace gw;

namespace {
FrameResult trackedFrame() {
  FrameResult f;
  TrackingResult t;
  t.status = TrackingStatus::FromWindow;
  t.window_entry_id = 4;
  t.window_position = 0;
  t.attempts = 2;
  t.searched = false;
  for (int id : {4, 9}) {
    WindowSummary w;
    w.id = id;
    w.origin_frame = id * 10;
    w.last_frame = id * 10 + 3;
    w.last_failed = id == 9 ? 2 : 0;
    w.p1_px = {10.25 + id, 20.0};
    w.p2_px = {60.0, 70.5 + id};
    t.window.push_back(w);
  }
  t.translation.ok = true;
  t.translation.diagnostics.method = "homography";
  t.translation.diagnostics.correspondences.resize(42);
  t.translation.diagnostics.inliers = 38;
  t.translation.diagnostics.fit_error_px = 0.614;
  t.translation.diagnostics.has_homography = true;
  f.left_tracking = t;
  return f;
}
}  // namespace

TEST(TrackingView, WindowTableOneRowPerEntryWithTheAppliedMarker) {
  widgets::TrackingView view;
  const FrameResult f = trackedFrame();
  view.setFrame(&f);
  QTableWidget* t = view.windowTable();
  ASSERT_EQ(t->rowCount(), 2);
  EXPECT_EQ(t->item(0, 0)->text(), "4");
  EXPECT_EQ(t->item(0, 1)->text(), "40");
  EXPECT_EQ(t->item(0, 2)->text(), "43");
  EXPECT_EQ(t->item(0, 3)->text(), "0");
  EXPECT_EQ(t->item(0, 4)->text(), "(14.3, 20.0)");
  EXPECT_EQ(t->item(0, 5)->text(), "(60.0, 74.5)");
  EXPECT_EQ(t->item(0, 6)->text(), "applied");
  EXPECT_TRUE(t->item(0, 0)->font().bold());
  EXPECT_EQ(t->item(1, 0)->text(), "9");
  EXPECT_EQ(t->item(1, 3)->text(), "2");
  EXPECT_EQ(t->item(1, 6)->text(), "");
  EXPECT_EQ(t->item(1, 3)->foreground().color(), QColor(190, 0, 0));
  const QString d = view.details();
  EXPECT_TRUE(d.contains("from window")) << d.toStdString();
  EXPECT_TRUE(d.contains("entry #4")) << d.toStdString();
  EXPECT_TRUE(d.contains("2 attempt(s)")) << d.toStdString();
  EXPECT_TRUE(d.contains("no search")) << d.toStdString();
  EXPECT_TRUE(d.contains("homography: 42 correspondences, 38 inliers, fit error 0.61 px")) << d.toStdString();
  // A shorter window on the next frame drops the extra rows; no tracker clears it.
  FrameResult g = f;
  g.left_tracking->window.pop_back();
  view.setFrame(&g);
  EXPECT_EQ(t->rowCount(), 1);
  g.left_tracking.reset();
  view.setFrame(&g);
  EXPECT_EQ(t->rowCount(), 0);
}

TEST(TrackingView, MomentsDiagnostics) {
  TranslationDiagnostics d;
  d.method = "moments";
  d.rotation_deg = -12.345;
  d.scale = 1.0123;
  d.axis_ambiguous = true;
  EXPECT_EQ(widgets::translationSummary(d),
            "moments: rotation -12.3 deg, scale 1.012, axis direction ambiguous (both tried)");
  EXPECT_TRUE(widgets::translationSummary(TranslationDiagnostics{}).isEmpty());
}

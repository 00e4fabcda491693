// The Contour dock offscreen: switching the representation (through the
// session's undo stack) changes the drawn layers and the errors shown; the GA
// fills the fitness plot; hovering a contour point shows its RRP coordinates;
// the dock's state and the representation round-trip through a session file.
#include <gtest/gtest.h>
#include <qcustomplot.h>

#include <QComboBox>
#include <QLabel>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "contour_dock.hpp"
#include "support/test_support.hpp"
#include "widgets/contour_viewer.hpp"
#include "workbench_fixture.hpp"

using namespace gw;
using namespace gw::app;
using gw::test::Workbench;

namespace {

/// A dark pentagon with a square hole on a bright background, written as PNG.
QString pentagonImage() {
  const std::string path = test::tempDir() + "/contour_dock_pentagon.png";
  cv::Mat1b img(240, 320, uchar(210));
  const std::vector<cv::Point> outer{{60, 60}, {230, 40}, {280, 140}, {170, 210}, {50, 170}};
  cv::fillPoly(img, std::vector<std::vector<cv::Point>>{outer}, cv::Scalar(40));
  cv::rectangle(img, cv::Rect(130, 100, 40, 40), cv::Scalar(210), cv::FILLED);
  cv::imwrite(path, img);
  return QString::fromStdString(path);
}

bool hasLayer(const widgets::ContourViewer* v, const char* id) {
  for (const auto& L : v->view()->layers())
    if (L.id == QLatin1String(id) && !L.shapes.empty()) return true;
  return false;
}

/// Picks `method` in the dock's combo box as the user would.
void choose(Workbench& w, const QString& method) {
  QComboBox* box = w.window.contourDock()->methodBox();
  box->setCurrentText(method);
  emit box->activated(box->currentIndex());
  ASSERT_TRUE(w.session.engine()->waitIdle(60000));
}

}  // namespace

TEST(ContourDock, MethodSwitchChangesTheDrawnRepresentationAndTheErrors) {
  Workbench w;
  w.open(pentagonImage());
  ContourDock* dock = w.window.contourDock();
  ASSERT_NE(w.session.playback()->currentFrame(), nullptr);
  EXPECT_TRUE(hasLayer(dock->viewer(), "object_contours"));
  EXPECT_FALSE(hasLayer(dock->viewer(), "polygon"));

  ASSERT_TRUE(w.session.editParameter("ga_population", ParamValue(std::int64_t{60})));
  ASSERT_TRUE(w.session.editParameter("ga_generations", ParamValue(std::int64_t{30})));
  const int undo_before_methods = w.session.undoStack()->index();
  choose(w, "ga");
  EXPECT_EQ(w.session.parameters().getString("contour_representation"), "ga");
  EXPECT_TRUE(hasLayer(dock->viewer(), "polygon"));
  EXPECT_FALSE(hasLayer(dock->viewer(), "spline_curve"));
  const QString ga_text = dock->errorsLabel()->text();
  EXPECT_TRUE(ga_text.contains("E2")) << ga_text.toStdString();
  EXPECT_TRUE(ga_text.contains("generations")) << ga_text.toStdString();
  EXPECT_EQ(dock->fitnessPlot()->graph(0)->dataCount(), 31);  // initial population + 30 generations
  const FramePtr f = w.session.playback()->currentFrame();
  ASSERT_EQ(f->contour.method, ContourMethod::GaPolygon);
  ASSERT_EQ(f->contour.contours.size(), 2u);  // external and the hole
  ASSERT_TRUE(f->contour.contours[0].polygon.has_value());

  choose(w, "optimal");  // the optimal polygon says whether it is exact (every start vertex)
  const FramePtr fo = w.session.playback()->currentFrame();
  ASSERT_TRUE(fo->contour.contours.at(0).polygon.has_value());
  const bool exact = fo->contour.contours[0].polygon->exact;
  EXPECT_EQ(exact, fo->contour.contours[0].polygon->errors.n_points <= kDockOptimalExactLimit);
  EXPECT_TRUE(dock->errorsLabel()->text().contains(exact ? "exact" : "APPROXIMATE"))
      << dock->errorsLabel()->text().toStdString();

  choose(w, "bspline");
  EXPECT_TRUE(hasLayer(dock->viewer(), "spline_curve"));
  EXPECT_TRUE(hasLayer(dock->viewer(), "spline_control"));
  EXPECT_FALSE(hasLayer(dock->viewer(), "polygon"));
  EXPECT_TRUE(dock->errorsLabel()->text().contains("control points"));
  EXPECT_EQ(dock->fitnessPlot()->graph(0)->dataCount(), 0);

  // Undo through the session's stack back to before the method edits (edits of one
  // parameter within 1 s merge, as a slider drag does, so how many commands the three
  // choices made depends on the machine's speed): the value before them all, none.
  w.session.undoStack()->setIndex(undo_before_methods);
  ASSERT_TRUE(w.session.engine()->waitIdle(60000));
  EXPECT_EQ(dock->methodBox()->currentText(), "none");
  EXPECT_FALSE(hasLayer(dock->viewer(), "polygon"));
  EXPECT_FALSE(hasLayer(dock->viewer(), "spline_curve"));
  EXPECT_TRUE(dock->errorsLabel()->text().contains("no representation"));
  w.session.undoStack()->setIndex(w.session.undoStack()->count());  // redo them all
  ASSERT_TRUE(w.session.engine()->waitIdle(60000));
  EXPECT_EQ(dock->methodBox()->currentText(), "bspline");
  EXPECT_TRUE(hasLayer(dock->viewer(), "spline_curve"));
  EXPECT_TRUE(w.errors.isEmpty()) << w.errors.join("\n").toStdString();
}

TEST(ContourDock, HoverShowsLocationAndRrpCoordinates) {
  Workbench w;
  w.open(pentagonImage());
  ContourDock* dock = w.window.contourDock();
  const FramePtr f = w.session.playback()->currentFrame();
  ASSERT_NE(f, nullptr);
  const ObjectDescription* obj = f->left_perception.selectedObject();
  ASSERT_NE(obj, nullptr);
  const Contour& c = obj->external();
  const int ref = 3;
  const int i = c.reference.at(static_cast<std::size_t>(ref)) + 1;  // one point after reference 3
  const cv::Point2d p = c.points.at(static_cast<std::size_t>(i));
  dock->viewer()->hoverImagePoint(QPointF(p.x, p.y));
  const QString text = dock->viewer()->hoverText();
  EXPECT_TRUE(text.contains(QString("location (C 0, P %1)").arg(i))) << text.toStdString();
  const RrpCoord rrp = obj->toRrp({0, i});
  EXPECT_TRUE(text.contains(QString("RRP (C 0, Ref %1, Interp %2)").arg(rrp.ref).arg(rrp.interp)))
      << text.toStdString();
  EXPECT_EQ(w.session.highlightIndex(), i);
  dock->viewer()->hoverImagePoint(QPointF(-500, -500));
  EXPECT_TRUE(dock->viewer()->hoverText().isEmpty());
}

TEST(ContourDock, StateAndRepresentationRoundTripThroughTheSession) {
  const QString path = QString::fromStdString(test::tempDir() + "/contour_dock.gwsession");
  const QString img = pentagonImage();
  {
    Workbench w;
    w.open(img);
    choose(w, "optimal");
    w.window.contourDock()->coordinatesBox()->setCurrentIndex(1);
    ASSERT_TRUE(w.window.actions()->saveSession(path));
  }
  Workbench w2;
  w2.open(img);
  EXPECT_EQ(w2.window.contourDock()->coordinatesBox()->currentIndex(), 0);
  ASSERT_TRUE(w2.window.actions()->loadSession(path));
  ASSERT_TRUE(w2.session.engine()->waitIdle(60000));
  EXPECT_EQ(w2.window.contourDock()->coordinatesBox()->currentIndex(), 1);
  EXPECT_EQ(w2.window.contourDock()->viewer()->coordinates(), widgets::ContourViewer::Coordinates::Object);
  EXPECT_EQ(w2.window.contourDock()->methodBox()->currentText(), "optimal");
  EXPECT_TRUE(hasLayer(w2.window.contourDock()->viewer(), "polygon"));
}

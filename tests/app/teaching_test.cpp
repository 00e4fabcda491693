// Teaching mode, quality map and guided demo, offscreen: dragging
// the grasp points gives the core's alpha, beta, gamma and quality; sliders are
// undoable parameter edits; the map's optimum is the exhaustive one and a click
// places the teaching points; the guided demo loads, steps, and refuses bad files.
#include <gtest/gtest.h>

#include <qcustomplot.h>
#include <QApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QMouseEvent>
#include <QSlider>
#include <fstream>

#include "common/error.hpp"
#include "guided_demo.hpp"
#include "teaching_docks.hpp"
#include "teaching_model.hpp"
#include "widgets/quality_map_plot.hpp"
#include "widgets/teaching_view.hpp"
#include "workbench_fixture.hpp"

namespace gw {
namespace {

void sendMouse(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButtons buttons) {
  QMouseEvent e(type, pos, w->mapToGlobal(pos), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton,
                buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}

bool waitFor(const std::function<bool()>& cond, int ms = 30000) {
  QElapsedTimer t;
  t.start();
  while (!cond() && t.elapsed() < ms) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  return cond();
}

struct TeachingBench : ::testing::Test {
  test::Workbench wb;
  app::TeachingDock* dock = nullptr;
  void SetUp() override {
    wb.window.show();
    dock = wb.window.teachingDock();
    dock->show();
    dock->raise();
    wb.open(test::sceneDefault());
    ASSERT_TRUE(waitFor([&] { return wb.session.teaching()->object() != nullptr; }));
    QCoreApplication::processEvents();
    dock->view()->fitToWindow();
  }
  QPointF screenOf(cv::Point2d p) const {
    return QPointF(p.x, p.y) * dock->view()->zoom() + dock->view()->offset();
  }
  void expectCoreNumbers() {
    app::TeachingModel* m = wb.session.teaching();
    ASSERT_TRUE(dock->inspection().has_value());
    const GraspParams prm = GraspParams::fromParameters(wb.session.parameters());
    const GraspEvaluation e = evaluateGrasp(*m->object(), m->point(0), m->point(1), prm);
    const GraspEvaluation& shown = dock->inspection()->eval;
    EXPECT_DOUBLE_EQ(shown.alpha1_deg, e.alpha1_deg);
    EXPECT_DOUBLE_EQ(shown.alpha2_deg, e.alpha2_deg);
    EXPECT_DOUBLE_EQ(shown.beta1_deg, e.beta1_deg);
    EXPECT_DOUBLE_EQ(shown.beta2_deg, e.beta2_deg);
    EXPECT_DOUBLE_EQ(shown.gamma_px, e.gamma_px);
    EXPECT_DOUBLE_EQ(shown.quality, e.quality);
    EXPECT_TRUE(dock->verdict()->toPlainText().contains(QString::number(e.quality, 'f', 3)));
  }
};

TEST_F(TeachingBench, StartsOnTheSearchsGraspAndDraggingGivesTheCoreEvaluation) {
  app::TeachingModel* m = wb.session.teaching();
  const FramePtr f = wb.session.playback()->currentFrame();
  ASSERT_TRUE(f && f->left_search.selectedGrasp());
  EXPECT_EQ(m->point(0), f->left_search.selectedGrasp()->p1_loc);
  expectCoreNumbers();
  // Drag handle 1 to the opposite side of the contour, in three moves.
  const auto obj = m->object();
  const LocationCoord start = m->point(0);
  const int n = static_cast<int>(obj->contours[0].points.size());
  const cv::Point2d target = obj->contours[0].points[static_cast<std::size_t>((start.point + n / 3) % n)];
  QWidget* v = dock->view();
  const QPointF from = screenOf(obj->point(start)), to = screenOf(target);
  sendMouse(v, QEvent::MouseButtonPress, from, Qt::LeftButton);
  ASSERT_EQ(dock->view()->draggedHandle(), 0);
  for (double s : {0.3, 0.7, 1.0}) {
    sendMouse(v, QEvent::MouseMove, from + (to - from) * s, Qt::LeftButton);
    expectCoreNumbers();
  }
  sendMouse(v, QEvent::MouseButtonRelease, to, Qt::NoButton);
  EXPECT_EQ(dock->view()->draggedHandle(), -1);
  const cv::Point2d dropped = obj->point(m->point(0));
  EXPECT_LT(cv::norm(dropped - target), 2.0 / dock->view()->zoom() + 1.0);
  EXPECT_NE(m->point(0), start);
  EXPECT_GT(dock->lastUpdateMs(), 0.0);
}

TEST_F(TeachingBench, SlidersAreUndoableParameterEditsAndMoveTheVerdict) {
  QSlider* beta = dock->slider("beta_deg");
  ASSERT_NE(beta, nullptr);
  const int undo_before = wb.session.undoStack()->count();
  beta->setValue(2 * 30);  // 30 deg (two steps per degree)
  EXPECT_DOUBLE_EQ(wb.session.parameters().getDouble("beta_deg"), 30.0);
  EXPECT_EQ(wb.session.undoStack()->count(), undo_before + 1);
  ASSERT_TRUE(dock->inspection().has_value());
  EXPECT_DOUBLE_EQ(dock->inspection()->eval.checks[2].threshold, 30.0);
  expectCoreNumbers();
  wb.session.undoStack()->undo();
  EXPECT_DOUBLE_EQ(wb.session.parameters().getDouble("beta_deg"), 10.0);
  EXPECT_EQ(beta->value(), 20);
  EXPECT_DOUBLE_EQ(dock->inspection()->eval.checks[2].threshold, 10.0);
}

// Floated from a background tab (what `--dock qualityMap` does), the map dock may get no
// visibilityChanged(true): it once stayed at "no object" for good.
TEST(QualityMapDock, FloatedFromABackgroundTabComputesTheMap) {
  test::Workbench wb;
  wb.window.show();
  app::QualityMapDock* qd = wb.window.qualityMapDock();
  wb.window.teachingDock()->raise();  // some other dock in front
  QCoreApplication::processEvents();
  qd->setFloating(true);
  qd->show();
  wb.open(test::sceneDefault());
  ASSERT_TRUE(waitFor([&] { return wb.session.teaching()->object() != nullptr; }));
  ASSERT_TRUE(qd->shownToUser());
  EXPECT_TRUE(waitFor([&] { return qd->plot()->map() && !qd->computing(); }, 120000));
}

TEST_F(TeachingBench, QualityMapOptimumIsTheExhaustiveOneAndAClickPlacesThePoints) {
  app::QualityMapDock* qd = wb.window.qualityMapDock();
  qd->show();
  qd->raise();
  ASSERT_TRUE(waitFor([&] { return qd->plot()->map() && !qd->computing(); }, 120000));
  const QualityMap& map = *qd->plot()->map();
  const auto obj = wb.session.teaching()->object();
  const GraspParams prm = GraspParams::fromParameters(wb.session.parameters());
  const PairOptimum opt = exhaustiveOptimum(PairEvaluator(*obj, prm));
  ASSERT_EQ(map.optimum.found, opt.found);
  ASSERT_TRUE(opt.found);
  EXPECT_DOUBLE_EQ(map.optimum.eval.quality, opt.eval.quality);
  ASSERT_NE(map.search.selectedGrasp(), nullptr);
  EXPECT_LE(map.optimum.eval.quality, map.search.selectedGrasp()->eval.quality);
  EXPECT_TRUE(qd->plot()->summary().contains("step"));
  // Click the cell (row 3, column n/2).
  QCustomPlot* plot = qd->plot()->plot();
  plot->replot();
  const int n = static_cast<int>(map.samples.size());
  const QPointF pos(plot->xAxis->coordToPixel(n / 2), plot->yAxis->coordToPixel(3));
  sendMouse(plot, QEvent::MouseButtonPress, pos, Qt::LeftButton);
  sendMouse(plot, QEvent::MouseButtonRelease, pos, Qt::NoButton);
  EXPECT_EQ(wb.session.teaching()->point(0), map.samples[3]);
  EXPECT_EQ(wb.session.teaching()->point(1), map.samples[static_cast<std::size_t>(n / 2)]);
  expectCoreNumbers();
}

TEST_F(TeachingBench, TeachingStateIsSavedAndRestoredInTheSession) {
  app::TeachingModel* m = wb.session.teaching();
  m->setPoints({0, 5}, {0, 50});
  const nlohmann::json saved = wb.session.savePanelStates();
  m->setPoints({0, 7}, {0, 70});
  wb.session.restorePanelStates(saved);
  EXPECT_EQ(m->point(0), (LocationCoord{0, 5}));
  EXPECT_EQ(m->point(1), (LocationCoord{0, 50}));
  ASSERT_TRUE(saved.contains("quality_map"));
  ASSERT_TRUE(saved.contains("teaching_dock"));
}

/// The first failed criterion of the teaching pair (nullptr: stable).
const CriterionCheck* firstFailed(const app::TeachingDock* d) {
  return d->inspection() ? d->inspection()->firstFailed() : nullptr;
}

TEST_F(TeachingBench, GuidedDemoLoadsAndEachCriterionStepShowsItsFailure) {
  const QString path = QString::fromStdString(test::sourceDir() + "/resources/guided_demo.json");
  const auto steps = app::loadDemoSteps(path);
  ASSERT_GE(steps.size(), 6u);
  app::GuidedDemoDialog* dlg = wb.window.actions()->openGuidedDemo(path);
  ASSERT_NE(dlg, nullptr);
  EXPECT_EQ(dlg->stepIndex(), 0);
  auto step = [&](int i) {
    dlg->goTo(i);
    wb.session.engine()->waitIdle(30000);
    QCoreApplication::processEvents();
    ASSERT_TRUE(dock->inspection().has_value()) << "step " << i + 1;
  };
  step(1);  // alpha: point 1 on the tip
  EXPECT_TRUE(wb.session.teaching()->usesPolygon());
  ASSERT_NE(firstFailed(dock), nullptr);
  EXPECT_EQ(firstFailed(dock)->criterion, Criterion::Alpha1);
  step(2);  // beta: oblique line through the centroid
  ASSERT_NE(firstFailed(dock), nullptr);
  EXPECT_EQ(firstFailed(dock)->criterion, Criterion::Beta1);
  EXPECT_FALSE(dock->inspection()->eval.checks[4].failed);  // gamma holds
  step(3);                                                  // gamma: perpendicular, near one end
  ASSERT_NE(firstFailed(dock), nullptr);
  EXPECT_EQ(firstFailed(dock)->criterion, Criterion::Gamma);
  step(4);  // expansion inside the U
  EXPECT_EQ(dock->inspection()->eval.type, GraspType::Expansion);
  step(static_cast<int>(steps.size()) - 1);  // back on the scene, stricter parameters
  EXPECT_FALSE(wb.session.teaching()->usesPolygon());
  EXPECT_DOUBLE_EQ(wb.session.parameters().getDouble("alpha_deg"), 172.0);
  expectCoreNumbers();
  dlg->close();
}

TEST(GuidedDemoFile, BadFilesGetAnErrorNamingTheFile) {
  const std::string dir = test::tempDir();
  const std::string bad = dir + "/bad_demo.json";
  std::ofstream(bad) << "{\"steps\": [ {\"title\": \"x\", ";
  try {
    app::loadDemoSteps(QString::fromStdString(bad));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_demo.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("malformed JSON"), std::string::npos);
  }
  const nlohmann::json no_text = {{"steps", {{{"title", "t"}}}}};
  EXPECT_THROW(app::parseDemoSteps(no_text, "demo.json"), InputError);
  const nlohmann::json bad_points = {{"steps", {{{"title", "t"}, {"text", "x"}, {"points", {{1, 2}}}}}}};
  try {
    app::parseDemoSteps(bad_points, "demo.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("step 1"), std::string::npos);
  }
  EXPECT_THROW(app::loadDemoSteps(QString::fromStdString(dir + "/missing.json")), InputError);
}

}  // namespace
}  // namespace gw

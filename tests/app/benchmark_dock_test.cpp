// The Benchmark dock offscreen, on a synthetic Jacquard-format dataset written by the test
// (tests/support/jacquard_synthetic.hpp: bars with known grasps): it runs in its own thread
// with progress, its rows and summary are those of the core evaluation (the one `grasp-cli
// eval` runs), Cancel stops a longer run, a click on a row opens that view as the source with
// the ground-truth layer, and the settings round-trip through a session file.
#include <gtest/gtest.h>
#include <QComboBox>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>

#include "benchmark_dock.hpp"
#include "benchmark_runner.hpp"
#include "grasp/gripper_profile.hpp"
#include "support/jacquard_synthetic.hpp"
#include "widgets/image_panel.hpp"
#include "widgets/image_view.hpp"
#include "workbench_fixture.hpp"

using namespace gw;
using namespace gw::app;
using gw::test::Workbench;

namespace {

/// Waits (bounded: 600 waits of at most 1 s) for the runner to finish.
bool waitBenchmarkFinished(Session& s) {
  QSignalSpy done(s.benchmark(), &BenchmarkRunner::finished);
  for (int i = 0; i < 600 && s.benchmark()->running(); ++i) done.wait(1000);
  QCoreApplication::processEvents();
  return !s.benchmark()->running();
}

/// The options the dock builds from the session (same parameters, top-k, input).
EvaluationOptions optionsOf(const Session& s, int top_k, PredictorInput input) {
  EvaluationOptions o;
  o.predictor.perception = PerceptionParams::fromParameters(s.parameters());
  o.predictor.grasp = GraspParams::fromParameters(s.parameters());
  o.predictor.input = input;
  o.top_k = top_k;
  return o;
}

}  // namespace

class BenchmarkDockInput : public ::testing::TestWithParam<PredictorInput> {};

TEST_P(BenchmarkDockInput, RowsAndSummaryAreTheCoreEvaluations) {
  Workbench b;
  b.open(gw::test::sceneDefault());
  const std::string dir = gw::test::barDataset(2);
  BenchmarkDock* d = b.window.benchmarkDock();
  ASSERT_NE(d, nullptr);
  d->datasetEdit()->setText(QString::fromStdString(dir));
  d->inputCombo()->setCurrentIndex(GetParam() == PredictorInput::Mask ? 1 : 0);
  d->topKSpin()->setValue(3);
  QSignalSpy progress(b.session.benchmark(), &BenchmarkRunner::progress);
  ASSERT_TRUE(d->start());
  EXPECT_FALSE(d->runButton()->isEnabled());
  EXPECT_TRUE(d->cancelButton()->isEnabled());
  ASSERT_TRUE(waitBenchmarkFinished(b.session));
  EXPECT_EQ(progress.count(), 2);
  EXPECT_EQ(d->progressBar()->maximum(), 2);
  EXPECT_EQ(d->progressBar()->value(), 2);
  EXPECT_TRUE(d->runButton()->isEnabled());

  const auto core = evaluateViews(listJacquardViews(dir), optionsOf(b.session, 3, GetParam()), 1);
  ASSERT_EQ(core.size(), 2u);
  ASSERT_EQ(d->table()->rowCount(), 2);
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE(core[i].name);
    EXPECT_TRUE(core[i].success_top1);  // known answer: the bar's middle
    const QStringList want = BenchmarkDock::rowCells(core[i]);
    for (int c = 0; c < want.size(); ++c)
      if (c != 5) EXPECT_EQ(d->table()->item(i, c)->text(), want[c]) << "column " << c;  // 5: time
  }
  const EvaluationSummary want = summarize(core), got = b.session.benchmark()->last().summary;
  EXPECT_EQ(got.views, 2);
  EXPECT_EQ(got.success_top1, want.success_top1);
  EXPECT_EQ(got.success_topk, want.success_topk);
  EXPECT_DOUBLE_EQ(got.mean_iou, want.mean_iou);
  EXPECT_DOUBLE_EQ(got.mean_segmentation_iou, want.mean_segmentation_iou);
  EXPECT_TRUE(d->summaryLabel()->text().startsWith("2 views · top-1 2/2 (100.0 %) · top-3 2/2"))
      << d->summaryLabel()->text().toStdString();
  EXPECT_TRUE(b.errors.isEmpty()) << b.errors.join("\n").toStdString();
}

INSTANTIATE_TEST_SUITE_P(Inputs, BenchmarkDockInput,
                         ::testing::Values(PredictorInput::Rgb, PredictorInput::Mask),
                         [](const auto& info) { return std::string(enumName(info.param)); });

TEST(BenchmarkDock, ClickingARowOpensThatViewWithItsGroundTruth) {
  Workbench b;
  b.open(gw::test::sceneDefault());
  const std::string dir = gw::test::barDataset(2);
  BenchmarkDock* d = b.window.benchmarkDock();
  d->datasetEdit()->setText(QString::fromStdString(dir));
  ASSERT_TRUE(d->start());
  ASSERT_TRUE(waitBenchmarkFinished(b.session));
  b.window.show();
  d->show();
  d->raise();
  QTest::qWait(50);
  const QRect cell = d->table()->visualItemRect(d->table()->item(1, 0));
  QTest::mouseClick(d->table()->viewport(), Qt::LeftButton, {}, cell.center());
  ASSERT_TRUE(b.session.engine()->waitIdle(30000));
  QTest::qWait(50);
  EXPECT_EQ(b.session.source().kind, SourceSpec::Kind::Image);
  EXPECT_EQ(b.session.source().path.toStdString(), dir + "/1_bar_RGB.png");
  ASSERT_TRUE(b.session.benchmarkViewShown());
  EXPECT_EQ(b.session.benchmarkTruths().size(), 11u);  // the view's grasps file
  EXPECT_EQ(b.session.benchmarkPredictions().size(), b.session.benchmark()->last().rows[1].top.size());
  widgets::ImageView* view = b.window.imageDock(0)->panel()->view();
  bool layer = false;
  for (const widgets::OverlayLayer& l : view->layers())
    if (l.id == "ground_truth") layer = l.shapes.size() >= 2 * 11;  // outline + jaws per ground truth
  EXPECT_TRUE(layer);
  b.open(gw::test::sceneDefault());  // another source: the benchmark view is gone
  EXPECT_FALSE(b.session.benchmarkViewShown());
  EXPECT_FALSE(b.session.openBenchmarkView(7));
  EXPECT_TRUE(b.errors.back().contains("no view 7")) << b.errors.back().toStdString();
}

TEST(BenchmarkDock, CancelStopsALongerRun) {
  Workbench b;
  b.open(gw::test::sceneDefault());
  const int views =
      80;  // ~5 ms each: the cancel (one event-loop pass after the first) comes long before the end
  BenchmarkDock* d = b.window.benchmarkDock();
  d->datasetEdit()->setText(QString::fromStdString(gw::test::barDataset(views)));
  d->jobsSpin()->setValue(1);
  QSignalSpy progress(b.session.benchmark(), &BenchmarkRunner::progress);
  ASSERT_TRUE(d->start());
  ASSERT_TRUE(progress.wait(60000));  // the first view done
  d->cancelButton()->click();
  ASSERT_TRUE(waitBenchmarkFinished(b.session));
  const BenchmarkResult& r = b.session.benchmark()->last();
  EXPECT_TRUE(r.cancelled);
  EXPECT_GE(r.rows.size(), 1u);
  EXPECT_LT(r.rows.size(), static_cast<std::size_t>(views));
  EXPECT_EQ(d->table()->rowCount(), static_cast<int>(r.rows.size()));
  EXPECT_EQ(r.views.size(), r.rows.size());
  EXPECT_TRUE(d->summaryLabel()->text().startsWith("cancelled: ")) << d->summaryLabel()->text().toStdString();
}

TEST(BenchmarkDock, BadFolderIsRefusedAndSettingsRoundTrip) {
  Workbench b;
  b.open(gw::test::sceneDefault());
  BenchmarkDock* d = b.window.benchmarkDock();
  const std::string empty = gw::test::tempDir();
  d->datasetEdit()->setText(QString::fromStdString(empty));
  EXPECT_FALSE(d->start());
  ASSERT_FALSE(b.errors.isEmpty());
  EXPECT_TRUE(b.errors.back().contains(QString::fromStdString(empty))) << b.errors.back().toStdString();
  EXPECT_FALSE(b.session.benchmark()->running());

  d->datasetEdit()->setText("/data/jacquard");
  d->inputCombo()->setCurrentIndex(1);
  d->topKSpin()->setValue(7);
  d->jobsSpin()->setValue(1);
  const QString path = QString::fromStdString(gw::test::tempDir() + "/bench.gwsession");
  ASSERT_TRUE(b.window.actions()->saveSession(path));
  Workbench b2;
  ASSERT_TRUE(b2.window.actions()->loadSession(path));
  BenchmarkDock* d2 = b2.window.benchmarkDock();
  EXPECT_EQ(d2->datasetEdit()->text(), "/data/jacquard");
  EXPECT_EQ(d2->inputCombo()->currentIndex(), 1);
  EXPECT_EQ(d2->topKSpin()->value(), 7);
  EXPECT_EQ(d2->jobsSpin()->value(), 1);
}

TEST(BenchmarkDock, AGripperProfileScoresTheRunAsEvalGripperDoes) {
  Workbench b;
  b.open(gw::test::sceneDefault());
  BenchmarkDock* d = b.window.benchmarkDock();
  const QString samples = QString::fromStdString(gw::test::sourceDir() + "/samples/grippers/");
  // The choice lists the px profiles of samples/grippers, not the mm ones (an image has no scale).
  EXPECT_GE(d->gripperCombo()->findText("jacquard_px.json"), 1);
  EXPECT_EQ(d->gripperCombo()->findText("robotiq_2f85.json"), -1);
  const std::string dir = gw::test::barDataset(2);
  d->datasetEdit()->setText(QString::fromStdString(dir));
  d->setGripperProfile(samples + "jacquard_px.json");
  ASSERT_TRUE(d->start());
  ASSERT_TRUE(waitBenchmarkFinished(b.session));
  EvaluationOptions o = optionsOf(b.session, 5, PredictorInput::Rgb);
  applyImageGripperProfile((samples + "jacquard_px.json").toStdString(), o.predictor.grasp);
  EXPECT_EQ(b.session.benchmark()->last().options.predictor.grasp.max_opening_px, 192);
  EXPECT_EQ(b.session.benchmark()->last().options.predictor.grasp.finger_width_px,
            o.predictor.grasp.finger_width_px);
  const auto core = evaluateViews(listJacquardViews(dir), o, 1);
  ASSERT_EQ(d->table()->rowCount(), 2);
  for (int i = 0; i < 2; ++i) EXPECT_EQ(d->table()->item(i, 3)->text(), BenchmarkDock::rowCells(core[i])[3]);
  // The session's own gripper fields are not edited.
  EXPECT_EQ(GraspParams::fromParameters(b.session.parameters()).max_opening_px, GraspParams{}.max_opening_px);

  const QString path = QString::fromStdString(gw::test::tempDir() + "/bench_gripper.gwsession");
  ASSERT_TRUE(b.window.actions()->saveSession(path));
  Workbench b2;
  ASSERT_TRUE(b2.window.actions()->loadSession(path));
  EXPECT_EQ(b2.window.benchmarkDock()->gripperProfile(),
            QFileInfo(samples + "jacquard_px.json").absoluteFilePath());

  d->setGripperProfile(samples + "robotiq_2f85.json");  // a mm profile chosen as a file: refused
  EXPECT_FALSE(d->start());
  ASSERT_FALSE(b.errors.isEmpty());
  EXPECT_TRUE(b.errors.back().contains("robotiq_2f85.json")) << b.errors.back().toStdString();
  EXPECT_TRUE(b.errors.back().contains("px")) << b.errors.back().toStdString();
}

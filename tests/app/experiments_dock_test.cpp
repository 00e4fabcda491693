// The Experiments dock offscreen: a tiny closed-loop experiment runs in its own thread
// with progress, fills the table and plots, exports CSV and PNG/PDF, and restores its
// settings from the session; a longer one is cancelled and reports the runs done.
#include <gtest/gtest.h>
#include <qcustomplot.h>
#include <QComboBox>
#include <QElapsedTimer>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <fstream>

#include "experiment_runner.hpp"
#include "experiments_dock.hpp"
#include "widgets/robustness_plots.hpp"
#include "workbench_fixture.hpp"

using namespace gw;
using namespace gw::app;
using gw::test::Workbench;

namespace {

/// Waits (bounded by run count, not by time) for the runner to finish.
bool waitExperimentsFinished(Session& s) {
  QSignalSpy done(s.experiments(), &ExperimentRunner::finished);
  for (int i = 0; i < 600 && s.experiments()->running(); ++i) done.wait(1000);
  QCoreApplication::processEvents();
  return !s.experiments()->running();
}

}  // namespace

TEST(ExperimentsDock, RunsATinyClosedLoopSweepAndExportsIt) {
  Workbench b;
  b.open(gw::test::sceneDefault());
  ExperimentsDock* d = b.window.experimentsDock();
  ASSERT_NE(d, nullptr);
  d->runsSpin()->setValue(2);
  d->noiseEdit()->setText("0,3");
  d->lambdaEdit()->setText("1.5");
  QSignalSpy progress(b.session.experiments(), &ExperimentRunner::progress);
  ASSERT_TRUE(d->start());
  EXPECT_FALSE(d->runButton()->isEnabled());
  EXPECT_TRUE(d->cancelButton()->isEnabled());
  ASSERT_TRUE(waitExperimentsFinished(b.session));
  EXPECT_EQ(d->progressBar()->maximum(), 4);
  EXPECT_EQ(d->progressBar()->value(), 4);
  EXPECT_GE(progress.count(), 4);
  EXPECT_TRUE(d->runButton()->isEnabled());
  ASSERT_EQ(d->table()->rowCount(), 2);
  EXPECT_EQ(d->table()->item(1, 0)->text(), "3.00");
  EXPECT_EQ(d->table()->item(0, 2)->text(), "2");
  // Grasp success next to convergence: the converged runs closed the grasp.
  EXPECT_EQ(d->table()->horizontalHeaderItem(4)->text(), "holds % of converged");
  for (const auto& st : b.session.experiments()->last().loop_table) {
    EXPECT_EQ(st.executed, st.converged);
    EXPECT_EQ(d->table()->item(st.noise_gray > 0 ? 1 : 0, 4)->text(),
              st.executed ? QString::number(100 * st.success_rate, 'f', 1) : QStringLiteral("—"));
  }
  EXPECT_EQ(d->plots()->ratePlot()->graphCount(), 1);
  EXPECT_EQ(d->plots()->ratePlot()->graph(0)->dataCount(), 2);
  int starts = 0;
  for (int g = 0; g < d->plots()->startsPlot()->graphCount(); ++g)
    starts += d->plots()->startsPlot()->graph(g)->dataCount();
  EXPECT_EQ(starts, 4);
  EXPECT_EQ(b.session.experiments()->last().loop_runs.size(), 4u);

  const std::string dir = gw::test::tempDir();
  ASSERT_TRUE(d->exportCsv(QString::fromStdString(dir + "/runs.csv")));
  std::ifstream csv(dir + "/runs.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("seed,noise_gray,lambda_per_s", 0), 0u);
  EXPECT_EQ(b.session.experiments()->last().runsCsv(),
            robustnessRunsCsv(b.session.experiments()->last().loop_runs));
  for (const char* ext : {".png", ".pdf"}) {
    const QString p = QString::fromStdString(dir + "/plots" + ext);
    ASSERT_TRUE(d->exportPlots(p));
    EXPECT_GT(QFileInfo(p).size(), 1000);
  }
  EXPECT_TRUE(b.errors.isEmpty()) << b.errors.join("\n").toStdString();
}

TEST(ExperimentsDock, CancelStopsALongSweep) {
  Workbench b;
  b.open(gw::test::sceneDefault());
  ExperimentsDock* d = b.window.experimentsDock();
  d->runsSpin()->setValue(200);
  d->noiseEdit()->setText("0,2,4");
  QSignalSpy progress(b.session.experiments(), &ExperimentRunner::progress);
  ASSERT_TRUE(d->start());
  ASSERT_TRUE(progress.wait(60000));  // the first run done
  d->cancelButton()->click();
  ASSERT_TRUE(waitExperimentsFinished(b.session));
  const ExperimentResult& r = b.session.experiments()->last();
  EXPECT_TRUE(r.cancelled);
  EXPECT_GE(r.loop_runs.size(), 1u);
  EXPECT_LT(r.loop_runs.size(), 600u);
  ASSERT_FALSE(b.session.experiments()->running());
}

TEST(ExperimentsDock, BadSettingsAreRefusedAndSettingsRoundTrip) {
  Workbench b;
  b.open(gw::test::sceneDefault());
  ExperimentsDock* d = b.window.experimentsDock();
  d->noiseEdit()->setText("0,x");
  EXPECT_FALSE(d->start());
  ASSERT_FALSE(b.errors.isEmpty());
  EXPECT_TRUE(b.errors.back().contains("noise")) << b.errors.back().toStdString();
  d->noiseEdit()->setText("0,-2");
  EXPECT_FALSE(d->start());
  EXPECT_TRUE(b.errors.back().contains("--noise: -2")) << b.errors.back().toStdString();
  EXPECT_FALSE(b.session.experiments()->running());

  d->noiseEdit()->setText("1,5");
  d->modeCombo()->setCurrentIndex(1);
  d->runsSpin()->setValue(7);
  const QString path = QString::fromStdString(gw::test::tempDir() + "/exp.gwsession");
  ASSERT_TRUE(b.window.actions()->saveSession(path));
  Workbench b2;
  ASSERT_TRUE(b2.window.actions()->loadSession(path));
  ExperimentsDock* d2 = b2.window.experimentsDock();
  EXPECT_EQ(d2->noiseEdit()->text(), "1,5");
  EXPECT_EQ(d2->modeCombo()->currentIndex(), 1);
  EXPECT_EQ(d2->runsSpin()->value(), 7);
}

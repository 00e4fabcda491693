// The Execution view and teaching's "would it hold?", offscreen: the dock shows the
// simulator's outcome for the default scene's selected grasp, the time slider moves
// the drawn jaws and object, the robust success arrives off the GUI thread equal to
// the core's, the settings are undoable parameter edits, and the teaching verdict
// follows the simulator while a point moves.
#include <gtest/gtest.h>

#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>

#include "execution/grasp_execution.hpp"
#include "execution_dock.hpp"
#include "execution_request.hpp"
#include "teaching_docks.hpp"
#include "teaching_model.hpp"
#include "widgets/teaching_view.hpp"
#include "widgets/verdict_view.hpp"
#include "workbench_fixture.hpp"

namespace gw {
namespace {

bool waitFor(const std::function<bool()>& cond, int ms = 60000) {
  QElapsedTimer t;
  t.start();
  while (!cond() && t.elapsed() < ms) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  return cond();
}

const widgets::OverlayLayer* layer(const widgets::ImageView* v, const QString& id) {
  for (const auto& l : v->layers())
    if (l.id == id) return &l;
  return nullptr;
}

struct ExecutionBench : ::testing::Test {
  test::Workbench wb;
  app::ExecutionDock* dock = nullptr;
  void SetUp() override {
    wb.window.show();
    dock = wb.window.executionDock();
    ASSERT_NE(dock, nullptr);
    dock->show();
    dock->raise();
    wb.open(test::sceneDefault());
    ASSERT_TRUE(waitFor([&] { return dock->result().has_value(); }));
  }
  /// The core's execution of the frame's selected grasp with the session's parameters.
  GraspExecution coreExecution(int samples) const {
    const FramePtr f = wb.session.playback()->currentFrame();
    const GraspParams gp = GraspParams::fromParameters(wb.session.parameters());
    ExecutionParams ep = ExecutionParams::fromParameters(wb.session.parameters());
    ep.samples = samples;
    return executeGrasp(*f->left_perception.selectedObject(),
                        executionGraspOf(*f->left_search.selectedGrasp(), gp), gp, ep);
  }
};

TEST_F(ExecutionBench, ShowsTheSimulatorsOutcomeForTheSelectedGrasp) {
  const GraspExecution core = coreExecution(0);
  ASSERT_TRUE(dock->request().has_value());
  EXPECT_EQ(dock->result()->outcome, core.result.outcome);
  EXPECT_DOUBLE_EQ(dock->result()->epsilon, core.result.epsilon);
  EXPECT_DOUBLE_EQ(dock->result()->pose.rotation_deg, core.result.pose.rotation_deg);
  EXPECT_EQ(dock->result()->trace.size(), core.result.trace.size());
  const QString text = dock->verdict()->toPlainText();
  EXPECT_TRUE(text.startsWith(QString::fromLatin1(name(core.result.outcome)))) << text.toStdString();
  EXPECT_TRUE(text.contains(QString("ε = %1").arg(core.result.epsilon, 0, 'f', 4))) << text.toStdString();
  EXPECT_TRUE(text.contains("the search's choice") || dock->request()->description.contains("search"));
  // The end state is shown: the slider at the trace's last step.
  EXPECT_EQ(dock->timeSlider()->value(), dock->timeSlider()->maximum());
}

TEST_F(ExecutionBench, ScrubbingTheSliderMovesTheJawsAndTheObject) {
  QSlider* s = dock->timeSlider();
  ASSERT_GT(s->maximum(), 1);
  s->setValue(0);
  const auto* jaws0 = layer(dock->view(), "exec_jaws");
  const auto* obj0 = layer(dock->view(), "exec_object");
  ASSERT_TRUE(jaws0 && obj0 && !jaws0->shapes.empty() && !obj0->shapes.empty());
  const QVector<QPointF> pad0 = jaws0->shapes[0].points, contour0 = obj0->shapes[0].points;
  // At step 0 the object is where the perception found it.
  const auto& first = dock->result()->trace.front().pose;
  EXPECT_DOUBLE_EQ(first.rotation_deg, 0.0);
  s->setValue(s->maximum());
  const QVector<QPointF> pad1 = layer(dock->view(), "exec_jaws")->shapes[0].points;
  const QVector<QPointF> contour1 = layer(dock->view(), "exec_object")->shapes[0].points;
  ASSERT_EQ(pad0.size(), pad1.size());
  EXPECT_NE(pad0, pad1);  // jaw 1 has closed
  const ExecutionResult& r = *dock->result();
  const ObjectPose& last = r.trace.back().pose;
  const cv::Point2d p = dock->request()->object->contours[0].points[0], q = last.apply(p);
  EXPECT_NEAR(contour1[0].x(), q.x, 1e-9);
  EXPECT_NEAR(contour1[0].y(), q.y, 1e-9);
  if (std::abs(last.rotation_deg) > 1e-6 || cv::norm(last.translation_px) > 1e-6)
    EXPECT_NE(contour0, contour1);
  // Close plays the trace from the pre-grasp opening to the end.
  dock->closeButton()->click();
  EXPECT_LT(s->value(), s->maximum());
  EXPECT_TRUE(waitFor([&] { return s->value() == s->maximum(); }, 10000));
}

TEST_F(ExecutionBench, RobustSuccessArrivesOffTheGuiThreadAndEqualsTheCores) {
  auto* samples = dock->findChild<QSpinBox*>("executionSamples");
  ASSERT_NE(samples, nullptr);
  samples->setValue(16);
  EXPECT_EQ(wb.session.parameters().getInt(app::kSamplesParam), 16);
  ASSERT_TRUE(waitFor([&] {
    return dock->result() && !dock->robustPending() &&
           dock->verdict()->toPlainText().contains("success probability ");
  }));
  const GraspExecution core = coreExecution(16);
  ASSERT_TRUE(core.robust.has_value());
  const QString expected = QString("success probability %1 % (%2 of 16 hold")
                               .arg(100.0 * core.robust->probability, 0, 'f', 1)
                               .arg(core.robust->holds);
  EXPECT_TRUE(dock->verdict()->toPlainText().contains(expected))
      << dock->verdict()->toPlainText().toStdString();
}

TEST_F(ExecutionBench, FrictionAndGripperProfileAreUndoableParameterEdits) {
  auto* mu = dock->findChild<QDoubleSpinBox*>("executionMu");
  ASSERT_NE(mu, nullptr);
  const int undo0 = wb.session.undoStack()->index();
  mu->setValue(0.3);
  EXPECT_DOUBLE_EQ(wb.session.parameters().getDouble(app::kFrictionParam), 0.3);
  EXPECT_EQ(wb.session.undoStack()->index(), undo0 + 1);
  ASSERT_TRUE(waitFor([&] { return dock->result() && std::abs(dock->result()->mu - 0.3) < 1e-12; }));
  wb.session.undoStack()->undo();
  EXPECT_LT(wb.session.parameters().getDouble(app::kFrictionParam), 0.0);
  EXPECT_EQ(mu->value(), mu->minimum());  // shown as "tan β"
  // A mm profile at 2 px/mm: an 85 mm stroke is 170 px, the 22 mm pads 44 px, in one undo step.
  auto* scale = dock->findChild<QDoubleSpinBox*>("executionPxPerMm");
  ASSERT_NE(scale, nullptr);
  scale->setValue(2.0);
  const int undo1 = wb.session.undoStack()->index();
  ASSERT_TRUE(dock->loadGripperProfile(
      QString::fromStdString(test::sourceDir() + "/samples/grippers/robotiq_2f85.json")));
  EXPECT_DOUBLE_EQ(wb.session.parameters().getDouble("max_opening_px"), 170.0);
  EXPECT_DOUBLE_EQ(wb.session.parameters().getDouble("finger_width_px"), 44.0);
  EXPECT_EQ(wb.session.undoStack()->index(), undo1 + 1);
  wb.session.undoStack()->undo();
  EXPECT_DOUBLE_EQ(wb.session.parameters().getDouble("max_opening_px"), 10000.0);
  EXPECT_DOUBLE_EQ(wb.session.parameters().getDouble("finger_width_px"), 9.0);
  // A file that is not a profile: an error naming it, nothing changed.
  wb.errors.clear();
  EXPECT_FALSE(
      dock->loadGripperProfile(QString::fromStdString(test::sourceDir() + "/samples/scenes/default.json")));
  ASSERT_FALSE(wb.errors.isEmpty());
  EXPECT_TRUE(wb.errors.back().contains("default.json")) << wb.errors.back().toStdString();
  EXPECT_EQ(wb.session.undoStack()->index(), undo1);  // nothing pushed
  EXPECT_DOUBLE_EQ(wb.session.parameters().getDouble("max_opening_px"), 10000.0);
}

TEST(TeachingWouldItHold, TheVerdictFollowsTheSimulatorWhileAPointMoves) {
  test::Workbench wb;
  wb.window.show();
  app::TeachingDock* dock = wb.window.teachingDock();
  dock->show();
  dock->raise();
  wb.open(test::sceneDefault());
  app::TeachingModel* m = wb.session.teaching();
  ASSERT_TRUE(waitFor([&] { return m->object() != nullptr && dock->inspection().has_value(); }));
  auto expected = [&] {
    const auto obj = m->object();
    const ExecutionResult r =
        app::simulatePair(*obj, obj->point(m->point(0)), obj->point(m->point(1)), wb.session.parameters());
    return QString("would it hold? %1").arg(QString::fromLatin1(name(r.outcome)));
  };
  const QString before = dock->verdict()->toPlainText();
  EXPECT_TRUE(before.contains(expected())) << before.toStdString();
  // Move point 1 a quarter of the contour away: the verdict is the simulator's for the new pair.
  const int n = static_cast<int>(m->object()->contours[0].points.size());
  LocationCoord p = m->point(0);
  p.point = (p.point + n / 4) % n;
  m->setPoint(0, p);
  const QString after = dock->verdict()->toPlainText();
  EXPECT_TRUE(after.contains(expected())) << after.toStdString();
  EXPECT_NE(before, after);
}

}  // namespace
}  // namespace gw

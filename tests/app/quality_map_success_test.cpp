// The quality map coloured by success probability, offscreen: the colour choice
// computes the success of the map's pairs off the GUI thread (the dock keeps
// answering while it runs), the cells show 1 - P(holds) of the core's success map,
// and the choice is a panel state saved with the session.
#include <gtest/gtest.h>

#include <QApplication>
#include <QElapsedTimer>

#include "teaching_docks.hpp"
#include "teaching_model.hpp"
#include "widgets/quality_map_plot.hpp"
#include "workbench_fixture.hpp"

namespace gw {
namespace {

bool waitUntil(const std::function<bool()>& cond, int ms) {
  QElapsedTimer t;
  t.start();
  while (!cond() && t.elapsed() < ms) QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  return cond();
}

TEST(QualityMapSuccess, ColourBySuccessShowsTheCoresRobustSuccessComputedOffTheGuiThread) {
  test::Workbench wb;
  wb.window.show();
  app::QualityMapDock* qd = wb.window.qualityMapDock();
  qd->show();
  qd->raise();
  wb.open(test::sceneDefault());
  ASSERT_TRUE(waitUntil([&] { return wb.session.teaching()->object() != nullptr; }, 30000));
  ASSERT_TRUE(waitUntil([&] { return qd->plot()->map() && !qd->computing(); }, 120000));
  EXPECT_EQ(qd->plot()->success(), nullptr);
  qd->setColourBySuccess(true);
  EXPECT_TRUE(qd->computing());
  // The GUI thread keeps running while the worker computes: events are processed.
  int ticks = 0;
  ASSERT_TRUE(waitUntil(
      [&] {
        ++ticks;
        return qd->plot()->success() && !qd->computing();
      },
      300000));
  EXPECT_GT(ticks, 1);
  const SuccessMap& s = *qd->plot()->success();
  ASSERT_TRUE(s.complete);
  const QualityMap& map = *qd->plot()->map();
  const SuccessMap core = computeSuccessMap(map, *wb.session.teaching()->object(),
                                            GraspParams::fromParameters(wb.session.parameters()),
                                            ExecutionParams::fromParameters(wb.session.parameters()));
  ASSERT_EQ(core.probability.rows, s.probability.rows);
  const int n = static_cast<int>(map.samples.size());
  int finite = 0;
  for (int r = 0; r < n; r += 7)
    for (int c = 0; c < n; c += 5) {
      const float p = core.at(r, c);
      if (std::isfinite(p)) {
        ++finite;
        EXPECT_FLOAT_EQ(s.at(r, c), p);
        EXPECT_DOUBLE_EQ(qd->plot()->cellValue(r, c), 1.0 - p);
      } else {
        EXPECT_DOUBLE_EQ(qd->plot()->cellValue(r, c), 8.5);
      }
    }
  EXPECT_GT(finite, 0);
  const nlohmann::json saved = wb.session.savePanelStates();
  ASSERT_TRUE(saved.contains("quality_map"));
  EXPECT_EQ(saved["quality_map"]["colour_by_success"], true);
  qd->setColourBySuccess(false);
  ASSERT_TRUE(waitUntil([&] { return qd->plot()->map() && !qd->computing(); }, 120000));
  EXPECT_EQ(qd->plot()->success(), nullptr);
  wb.session.restorePanelStates(saved);
  EXPECT_TRUE(qd->colourBySuccess());
}

}  // namespace
}  // namespace gw

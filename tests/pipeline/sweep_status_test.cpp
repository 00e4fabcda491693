// A closed-loop run keeps why it ended as values (outcome, stop reason, violation, detail);
// the text of the CSV `reason` column and the summaries' keys are formatted from them in
// sweep_status.cpp, with the same text as before the values were kept, and a summary counts
// runs by the values, whatever the detail's text says.
#include <gtest/gtest.h>

#include "pipeline/robustness_sweep.hpp"
#include "pipeline/sweep_stats.hpp"
#include "pipeline/sweep_status.hpp"

namespace {

using namespace gw;

SweepRun run(SweepOutcome o, StopReason s = StopReason::None, SweepViolation v = SweepViolation::None,
             std::string detail = {}) {
  SweepRun r;
  r.outcome = o;
  r.stop_reason = s;
  r.violation = v;
  r.detail = std::move(detail);
  r.frames = 42;
  return r;
}

struct ReasonCase {
  SweepRun run;
  const char* text;
};

class SweepReasonText : public ::testing::TestWithParam<ReasonCase> {};

TEST_P(SweepReasonText, FormatsTheValuesAsTheCsvColumnShowsThem) {
  EXPECT_EQ(sweepReasonText(GetParam().run), GetParam().text);
  EXPECT_EQ(GetParam().run.reason(), GetParam().text);
}

INSTANTIATE_TEST_SUITE_P(
    EveryOutcome, SweepReasonText,
    ::testing::Values(
        ReasonCase{run(SweepOutcome::Converged), ""},
        ReasonCase{run(SweepOutcome::Stopped, StopReason::TrackingLost, SweepViolation::None,
                       "lost: no stable grasp"),
                   "tracking lost: lost: no stable grasp"},
        ReasonCase{run(SweepOutcome::Stopped, StopReason::ObjectOutOfImage, SweepViolation::None, "3 px out"),
                   "object out of image: 3 px out"},
        ReasonCase{run(SweepOutcome::BudgetExhausted), "still moving after 42 frames"},
        ReasonCase{run(SweepOutcome::Violation, StopReason::None, SweepViolation::NonFiniteVelocity),
                   "non-finite velocity"},
        ReasonCase{run(SweepOutcome::Violation, StopReason::None, SweepViolation::OverLimitVelocity,
                       "(0.500000 m/s, 0.100000 rad/s)"),
                   "over-limit velocity (0.500000 m/s, 0.100000 rad/s)"},
        ReasonCase{run(SweepOutcome::Violation, StopReason::None, SweepViolation::StopWithoutReason),
                   "stop without a reason or with a non-zero velocity"},
        ReasonCase{run(SweepOutcome::Violation, StopReason::None, SweepViolation::NotExecuted),
                   "converged but no grasp was executed"},
        ReasonCase{run(SweepOutcome::Violation, StopReason::None, SweepViolation::MovesAfterGrasp),
                   "the robot moves after the grasp closed"},
        ReasonCase{run(SweepOutcome::Violation, StopReason::None, SweepViolation::Exception, "bad scene"),
                   "exception: bad scene"}));

TEST(SweepStatus, StoppedRunsAreKeyedByTheirStopReasonOthersByTheirOutcome) {
  EXPECT_EQ(sweepStatusText(sweepStatus(run(SweepOutcome::Stopped, StopReason::Stalled))), "stalled");
  EXPECT_EQ(sweepStatusText(sweepStatus(run(SweepOutcome::Converged))), "converged");
  EXPECT_EQ(sweepStatusText(sweepStatus(run(SweepOutcome::BudgetExhausted))), "budget exhausted");
  // A stop reason left on a run that did not stop does not split its outcome's count.
  EXPECT_EQ(sweepStatus(run(SweepOutcome::Violation, StopReason::Stalled)),
            sweepStatus(run(SweepOutcome::Violation)));
}

TEST(SweepStatus, TheSummaryCountsTheValuesNotTheDetailsText) {
  RobustnessOptions o;
  o.noise_gray = {0};
  o.lambdas_per_s = {1};
  std::vector<SweepRun> runs = {
      run(SweepOutcome::Stopped, StopReason::TrackingLost, SweepViolation::None, "stalled: says the detail"),
      run(SweepOutcome::Stopped, StopReason::TrackingLost, SweepViolation::None, "no colon here"),
      run(SweepOutcome::Stopped, StopReason::Stalled, SweepViolation::None, "error 2 px for 30 frames"),
      run(SweepOutcome::Converged)};
  for (SweepRun& r : runs) r.c.noise_sigma_gray = 0, r.c.lambda_per_s = 1;
  const std::vector<RobustnessSetting> t = summarizeRobustness(o, runs);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ((t[0].stop_reasons.at({SweepOutcome::Stopped, StopReason::TrackingLost})), 2);
  EXPECT_EQ((t[0].stop_reasons.at({SweepOutcome::Stopped, StopReason::Stalled})), 1);
  EXPECT_EQ(sweep_stats::countsText(sweepStatusCountsText(t[0].stop_reasons)),
            "converged=1;stalled=1;tracking lost=2");
}

TEST(SweepStatus, EveryEnumValueHasADistinctName) {
  for (const auto& names :
       {kStopReasonTable.names(), kSweepViolationTable.names(), kSweepOutcomeTable.names()})
    for (std::size_t i = 0; i < names.size(); ++i)
      for (std::size_t j = i + 1; j < names.size(); ++j) EXPECT_NE(names[i], names[j]);
}

}  // namespace

// The mechanics preset's re-ranking (evaluation/robust_ranking.hpp) and the
// criteria-versus-outcome study (evaluation/execution_study.hpp) on shapes with
// known answers.
#include <gtest/gtest.h>

#include "evaluation/execution_study.hpp"
#include "evaluation/robust_ranking.hpp"
#include "grasp/grasp_search.hpp"
#include "perception/perception.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

/// The selected object of a white polygon on black, through the perception as a user's image.
ObjectDescription rrObject(const std::vector<cv::Point2d>& polygon) {
  const PerceptionResult per = perceive(test::drawPolygon({480, 320}, polygon), PerceptionParams{});
  const ObjectDescription* o = per.selectedObject();
  return o ? *o : ObjectDescription{};
}
ObjectDescription rrRectangle() { return rrObject({{100, 100}, {300, 100}, {300, 160}, {100, 160}}); }

Grasp rrGraspAt(cv::Point2d p1, cv::Point2d p2) {
  Grasp g;
  g.p1_px = p1;
  g.p2_px = p2;
  g.type = GraspType::Squeezing;
  return g;
}

TEST(RobustRanking, AGraspBesideTheObjectFallsBehindOneAcrossItsMiddle) {
  const ObjectDescription obj = rrRectangle();
  GraspSearchResult r;
  r.grasps = {rrGraspAt({400, 100}, {400, 160}),   // beside the object: misses
              rrGraspAt({200, 100}, {200, 160})};  // across the middle, antipodal: holds
  r.selected = 0;
  GraspParams gp;
  gp.quality_preset = QualityPreset::Mechanics;
  const RobustRanking rk = rankByRobustSuccess(r, obj, gp, ExecutionParams{}, RobustRankingParams{});
  ASSERT_EQ(rk.probability.size(), 2u);
  EXPECT_NEAR(r.grasps[0].p1_px.x, 200, 1e-9);
  EXPECT_GT(rk.probability[0], 0.9);
  EXPECT_EQ(rk.probability[1], 0);
  EXPECT_EQ(rk.success[1].by_outcome[static_cast<int>(ExecutionOutcome::Misses)],
            RobustRankingParams{}.samples);
  EXPECT_EQ(r.selected, 0);
}

TEST(RobustRanking, OtherPresetsKeepTheSearchOrderAndOnlyTheFirstKAreSimulated) {
  const ObjectDescription obj = rrRectangle();
  GraspSearchResult r;
  r.grasps = {rrGraspAt({400, 100}, {400, 160}), rrGraspAt({200, 100}, {200, 160})};
  GraspParams gp;  // default preset
  EXPECT_TRUE(rankByRobustSuccess(r, obj, gp, ExecutionParams{}, RobustRankingParams{}).probability.empty());
  EXPECT_NEAR(r.grasps[0].p1_px.x, 400, 1e-9);
  gp.quality_preset = QualityPreset::Mechanics;
  RobustRankingParams one;
  one.candidates = 1;  // the holding grasp is second: not simulated, not moved
  const RobustRanking rk = rankByRobustSuccess(r, obj, gp, ExecutionParams{}, one);
  EXPECT_NEAR(r.grasps[0].p1_px.x, 400, 1e-9);
  EXPECT_EQ(rk.probability[1], -1);
}

TEST(RobustRanking, IsDeterministicForASeedOnASearchedShape) {
  const ObjectDescription obj = rrObject({{100, 100}, {300, 120}, {280, 200}, {150, 230}, {90, 170}});
  GraspParams gp;
  gp.quality_preset = QualityPreset::Mechanics;
  gp.setWeights(presetWeights(QualityPreset::Mechanics));
  GraspSearchResult a = GraspSearch(gp).search(obj), b = a;
  ASSERT_FALSE(a.grasps.empty());
  RobustRankingParams strict;
  strict.tie_z = 0;  // order by the estimated probability alone
  const RobustRanking ra = rankByRobustSuccess(a, obj, gp, ExecutionParams{}, strict);
  const RobustRanking rb = rankByRobustSuccess(b, obj, gp, ExecutionParams{}, strict);
  ASSERT_EQ(ra.probability, rb.probability);
  for (std::size_t i = 0; i < a.grasps.size(); ++i) EXPECT_EQ(a.grasps[i].p1_px, b.grasps[i].p1_px);
  // Within the stable ones of the first K, the probabilities do not increase.
  for (std::size_t i = 1; i < a.grasps.size(); ++i)
    if (ra.probability[i] >= 0 && a.grasps[i].eval.stable() && a.grasps[i - 1].eval.stable())
      EXPECT_LE(ra.probability[i], ra.probability[i - 1]);
}

// Two-proportion test with N = 32: 31/32 against 32/32 is within 2 standard errors (a tie),
// 16/32 against 32/32 is not; z = 0 ties only equal estimates; never simulated is last.
TEST(RobustRanking, TiesAreEstimatesWithinZStandardErrorsOfTheBest) {
  EXPECT_EQ(robustTier(31.0 / 32, 1.0, 32, 2), 0);
  EXPECT_EQ(robustTier(16.0 / 32, 1.0, 32, 2), 1);
  EXPECT_EQ(robustTier(31.0 / 32, 1.0, 32, 0), 1);
  EXPECT_EQ(robustTier(1.0, 1.0, 32, 0), 0);
  EXPECT_EQ(robustTier(-1, 1.0, 32, 2), 2);
  // z sqrt(2 pbar (1 - pbar) / N) by hand: p* = 0.75, p = 0.5, pbar = 0.625, N = 32: se = 0.121
  EXPECT_EQ(robustTier(0.5, 0.75, 32, 2.0), 1);  // 0.25 > 2 se = 0.242
  EXPECT_EQ(robustTier(0.5, 0.75, 32, 2.1), 0);  // 0.25 <= 2.1 se = 0.254
}

// With the default z a clearly more robust grasp is still moved ahead of a miss, and two
// holds keep the cheap order between them.
TEST(RobustRanking, TiedCandidatesKeepTheCheapOrderAClearlyBetterOneMovesAhead) {
  const ObjectDescription obj = rrRectangle();
  GraspSearchResult r;
  r.grasps = {rrGraspAt({400, 100}, {400, 160}), rrGraspAt({200, 100}, {200, 160}),
              rrGraspAt({180, 100}, {180, 160})};
  GraspParams gp;
  gp.quality_preset = QualityPreset::Mechanics;
  const RobustRanking rk = rankByRobustSuccess(r, obj, gp, ExecutionParams{}, RobustRankingParams{});
  EXPECT_NEAR(r.grasps[0].p1_px.x, 200, 1e-9);  // the miss falls behind both holds
  EXPECT_NEAR(r.grasps[1].p1_px.x, 180, 1e-9);  // the two holds keep their order
  EXPECT_NEAR(r.grasps[2].p1_px.x, 400, 1e-9);
  EXPECT_EQ(rk.probability[2], 0);
}

TEST(ExecutionStudy, FailurePatternGroupsTheCriteria) {
  GraspEvaluation e;
  for (Criterion c : {Criterion::Alpha1, Criterion::Beta2, Criterion::OpeningMax, Criterion::JawFit1}) {
    CriterionCheck k;
    k.criterion = c;
    k.failed = true;
    e.checks.push_back(k);
  }
  EXPECT_EQ(studyFailurePattern(e), (1 << kStudyAlpha) | (1 << kStudyBeta) | (1 << kStudyOpening));
}

TEST(ExecutionStudy, EverySqueezingCandidateIsSimulatedAndCounted) {
  const ObjectDescription obj = rrRectangle();
  const GraspParams gp;
  const GraspSearchResult r = GraspSearch(gp).search(obj);
  const std::vector<StudyCandidate> cs = studyCandidates(obj, r, gp, ExecutionParams{});
  long squeezing = 0;
  for (const Grasp& g : r.grasps) squeezing += g.type == GraspType::Squeezing;
  ASSERT_EQ(static_cast<long>(cs.size()), squeezing);
  StudyTable t;
  for (const StudyCandidate& c : cs) {
    EXPECT_EQ(c.failed, studyFailurePattern(r.grasps[static_cast<std::size_t>(c.index)].eval));
    t.add(c);
  }
  EXPECT_EQ(t.candidates, squeezing);
  // The search's best grasp on a rectangle passes every criterion and holds.
  ASSERT_GE(r.selected, 0);
  EXPECT_GT(t.outcomeCount(0, ExecutionOutcome::Holds), 0);
  EXPECT_NE(studyMarkdown(t).find("| passes all |"), std::string::npos);
}

}  // namespace
}  // namespace gw

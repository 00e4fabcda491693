// The GA of thesis 4.3 and its baselines: known answers on sampled polygons,
// optimality of the dynamic programme against the GA and Douglas-Peucker on
// seeded random contours, reproducibility for a seed, stopping criteria.
#include <gtest/gtest.h>

#include "polygon/polygon_baselines.hpp"
#include "polygon/polygon_ga.hpp"
#include "polygon_fixtures.hpp"

namespace gw {
namespace {

const std::vector<cv::Point2d> kPentagon{{10, 10}, {60, 5}, {80, 40}, {45, 70}, {5, 50}};

PolygonGaParams vertexBudget(int n_vertices, unsigned seed) {
  PolygonGaParams p;
  p.error = PolygonErrorFunction::E2;
  p.evaluation = PolygonEvaluation::ErrorNd;
  p.nd_threshold = n_vertices;
  p.ga.population = 100;
  p.ga.max_generations = 400;
  p.ga.seed = seed;
  return p;
}

TEST(PolygonGa, SeededRunRecoversThePolygonsOwnVertices) {
  std::vector<int> corners;
  const auto pts = test::sampledPolygon(kPentagon, 1.0, &corners);
  PolygonGaParams p = vertexBudget(5, 3);
  p.initial = GaInitialPopulation::Seed;
  const PolygonApprox a = approximatePolygonGa(pts, p);
  EXPECT_EQ(a.vertices, corners);
  EXPECT_DOUBLE_EQ(a.errors.e2_px2, 0.0);
}

TEST(PolygonGa, NonZeroCurvatureSeedIsTheCornerSet) {
  std::vector<int> corners;
  const auto pts = test::sampledPolygon(kPentagon, 1.0, &corners);
  EXPECT_EQ(bitsToVertices(nonZeroCurvatureIndividual(pts)), corners);
}

TEST(OptimalPolygon, RecoversThePolygonsOwnVertices) {
  std::vector<int> corners;
  const auto pts = test::sampledPolygon(kPentagon, 2.0, &corners);
  bool exact = false;
  const PolygonApprox a = optimalPolygon(pts, 5, {}, &exact);
  EXPECT_TRUE(exact);
  EXPECT_EQ(a.vertices, corners);
  EXPECT_NEAR(a.errors.e2_px2, 0.0, 1e-9);
  EXPECT_EQ(optimalPolygonForError(pts, 1e-6).vertices, corners);
  EXPECT_TRUE(a.exact);
  EXPECT_EQ(a.starts_tried, static_cast<int>(pts.size()));
  // Above exact_limit with 1 candidate start: s = 0 and one more, and the result says so.
  const PolygonApprox b = optimalPolygon(pts, 5, {10, 1}, &exact);
  EXPECT_FALSE(exact);
  EXPECT_FALSE(b.exact);
  EXPECT_EQ(b.starts_tried, 2);
}

TEST(DouglasPeucker, RecoversThePolygonsOwnVertices) {
  std::vector<int> corners;
  const auto pts = test::sampledPolygon(kPentagon, 1.0, &corners);
  EXPECT_EQ(douglasPeucker(pts, 0.5).vertices, corners);
  EXPECT_EQ(douglasPeuckerVertices(pts, 5).vertices, corners);
}

class OptimalVsOthers : public testing::TestWithParam<unsigned> {};

TEST_P(OptimalVsOthers, OptimalE2NeverAboveGaOrDouglasPeuckerAtTheSameVertexCount) {
  const auto pts = test::randomContour(GetParam(), 60);
  const PolygonApprox ga = approximatePolygonGa(pts, vertexBudget(10, GetParam()));
  const PolygonApprox dp = douglasPeucker(pts, 1.5);
  for (const PolygonApprox* other : {&ga, &dp}) {
    SCOPED_TRACE(other->method + " n_d " + std::to_string(other->errors.n_d));
    ASSERT_GE(other->errors.n_d, 3);
    const PolygonApprox opt = optimalPolygon(pts, other->errors.n_d);
    EXPECT_EQ(opt.errors.n_d, other->errors.n_d);
    EXPECT_LE(opt.errors.e2_px2, other->errors.e2_px2 + 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(RandomContours, OptimalVsOthers, testing::Values(1u, 2u, 3u, 4u, 5u, 6u),
                         [](const auto& info) { return "seed" + std::to_string(info.param); });

class GaSettings : public testing::TestWithParam<GaImprovement> {};

TEST_P(GaSettings, ReproducibleForASeedAndIndependentOfThreads) {
  const auto pts = test::randomContour(11, 300);
  PolygonGaParams p = PolygonGaParams::thesisSetting();  // table 4.5: Eo, error(), 500 individuals, 100 gen.
  p.improvement = GetParam();
  p.ga.seed = 42;
  const PolygonApprox a = approximatePolygonGa(pts, p);
  const PolygonApprox b = approximatePolygonGa(pts, p);
  p.ga.threads = 2;
  const PolygonApprox c = approximatePolygonGa(pts, p);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.vertices, c.vertices);
  ASSERT_EQ(a.history.size(), c.history.size());
  for (std::size_t g = 0; g < a.history.size(); ++g) EXPECT_EQ(a.history[g].mean, c.history[g].mean);
  p.ga.seed = 43;
  p.ga.threads = 1;
  EXPECT_NE(approximatePolygonGa(pts, p).history, a.history);
}

INSTANTIATE_TEST_SUITE_P(Both, GaSettings, testing::Values(GaImprovement::None, GaImprovement::RepairShift),
                         [](const auto& info) { return std::string(enumName(info.param)); });

TEST(PolygonGa, BestEvaluationNeverWorsensAndHistoryCoversEveryGeneration) {
  const auto pts = test::randomContour(5, 120);
  PolygonGaParams p = PolygonGaParams::thesisSetting();
  p.ga.population = 100;
  const PolygonApprox a = approximatePolygonGa(pts, p);
  EXPECT_EQ(a.generations, 100);
  EXPECT_EQ(a.stop_reason, "generations");
  ASSERT_EQ(a.history.size(), 101u);
  for (std::size_t g = 1; g < a.history.size(); ++g) {
    EXPECT_LE(a.history[g].best, a.history[g - 1].best);
    EXPECT_LE(a.history[g].best, a.history[g].mean);
  }
  EXPECT_LT(a.history.back().best, a.history.front().best);
}

TEST(PolygonGa, ImprovedRandomStartRecoversThePolygonsOwnVertices) {
  std::vector<int> corners;
  const auto pts = test::sampledPolygon(kPentagon, 1.0, &corners);
  PolygonGaParams p = vertexBudget(5, 9);  // random initial population, repair_shift
  p.ga.max_generations = 50;
  const PolygonApprox a = approximatePolygonGa(pts, p);
  EXPECT_EQ(a.improvement, "repair_shift");
  EXPECT_EQ(a.vertices, corners);
}

TEST(PolygonGa, ImprovedIsNoWorseThanTheThesisSettingAtTheSameBudget) {
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto pts = test::randomContour(seed, 120);
    PolygonGaParams p = vertexBudget(12, seed);
    p.ga.max_generations = 100;
    const PolygonApprox improved = approximatePolygonGa(pts, p);
    p.improvement = GaImprovement::None;
    const PolygonApprox thesis = approximatePolygonGa(pts, p);
    ASSERT_EQ(improved.errors.n_d, 12);
    const double opt = optimalPolygon(pts, 12).errors.e2_px2;
    EXPECT_LE(improved.errors.e2_px2, 1.1 * opt);  // the aim: within 10 % of the optimum
    if (thesis.errors.n_d == 12) EXPECT_LE(improved.errors.e2_px2, thesis.errors.e2_px2 + 1e-9);
  }
}

TEST(PolygonGa, NdErrorKeepsTheErrorBelowItsThreshold) {
  const auto pts = test::randomContour(9, 80);
  PolygonGaParams p;
  p.error = PolygonErrorFunction::EInf;
  p.evaluation = PolygonEvaluation::NdError;
  p.error_threshold = 1.5;
  p.initial = GaInitialPopulation::Seed;
  p.ga.population = 100;
  p.ga.max_generations = 300;
  const PolygonApprox a = approximatePolygonGa(pts, p);
  EXPECT_LE(a.errors.einf_px, 1.5);
  EXPECT_LT(a.errors.n_d, 40);
}

struct StopCase {
  GaStopCriterion stop;
  const char* reason;
};

class GaStopping : public testing::TestWithParam<StopCase> {};

TEST_P(GaStopping, StopsBeforeTheGenerationLimitWithItsReason) {
  std::vector<int> corners;
  const auto pts = test::sampledPolygon(kPentagon, 2.0, &corners);
  PolygonGaParams p = vertexBudget(5, 1);
  p.improvement = GaImprovement::None;  // the thesis's GA: duplicates allowed, so "similar" can occur
  p.ga.no_duplicates = false;
  p.initial = GaInitialPopulation::Seed;  // the optimum is in the first population
  p.error_threshold = 1e-9;
  p.ga.population = 40;
  p.ga.max_generations = 2000;
  p.ga.stability_generations = 50;
  p.ga.stop = GetParam().stop;
  const PolygonApprox a = approximatePolygonGa(pts, p);
  EXPECT_EQ(a.stop_reason, GetParam().reason);
  EXPECT_LT(a.generations, 2000);
  EXPECT_EQ(a.vertices, corners);
}

INSTANTIATE_TEST_SUITE_P(Criteria, GaStopping,
                         testing::Values(StopCase{GaStopCriterion::Stability, "stability"},
                                         StopCase{GaStopCriterion::TooSimilar, "similar"},
                                         StopCase{GaStopCriterion::Threshold, "threshold"}),
                         [](const auto& info) { return std::string(info.param.reason); });

}  // namespace
}  // namespace gw

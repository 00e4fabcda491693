// The GA's local improvement (polygon_improve.hpp): the vertex-budget repair
// reaches the budget from above and below, the vertex shift never raises E2,
// and the parameter table round-trips through a ParameterSet.
#include <gtest/gtest.h>

#include <random>

#include "polygon/polygon_ga.hpp"
#include "polygon/polygon_improve.hpp"
#include "polygon_fixtures.hpp"

namespace gw {
namespace {

std::vector<int> randomVertices(unsigned seed, int n, double p) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution keep(p);
  std::vector<int> v;
  for (int i = 0; i < n; ++i)
    if (keep(rng)) v.push_back(i);
  return v;
}

class Repair : public testing::TestWithParam<unsigned> {};

TEST_P(Repair, ReachesTheBudgetFromAboveAndBelowAndShiftNeverRaisesE2) {
  const auto pts = test::randomContour(GetParam(), 150);
  const ChordCost cost(pts);
  for (double density : {0.02, 0.5, 0.9}) {
    SCOPED_TRACE("density " + std::to_string(density));
    std::vector<int> v = repairVertexBudget(cost, randomVertices(GetParam(), 150, density), 15);
    ASSERT_EQ(v.size(), 15u);
    EXPECT_TRUE(std::is_sorted(v.begin(), v.end()));
    EXPECT_EQ(std::adjacent_find(v.begin(), v.end()), v.end());
    const double before = polygonErrors(pts, v).e2_px2;
    shiftVertices(cost, v);
    ASSERT_EQ(v.size(), 15u);
    EXPECT_TRUE(std::is_sorted(v.begin(), v.end()));
    EXPECT_LE(polygonErrors(pts, v).e2_px2, before + 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(RandomContours, Repair, testing::Values(1u, 2u, 3u, 4u),
                         [](const auto& info) { return "seed" + std::to_string(info.param); });

TEST(Repair, RemovingFromThePolygonsOwnPointsKeepsItsCorners) {
  const std::vector<cv::Point2d> square{{0, 0}, {40, 0}, {40, 40}, {0, 40}};
  std::vector<int> corners;
  const auto pts = test::sampledPolygon(square, 1.0, &corners);
  std::vector<int> all(pts.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  EXPECT_EQ(repairVertexBudget(ChordCost(pts), all, 4), corners);
}

TEST(PolygonGaParams, TableRoundTripsAndRejectsOutOfRange) {
  ParameterSet set(PolygonGaParams::specs());
  PolygonGaParams p = PolygonGaParams::thesisSetting();
  p.ga.population = 321;
  p.error = PolygonErrorFunction::E2;
  p.ga.stop = GaStopCriterion::Stability;
  p.toParameters(set);
  const PolygonGaParams q = PolygonGaParams::fromParameters(set);
  EXPECT_EQ(q.ga.population, 321);
  EXPECT_EQ(q.error, PolygonErrorFunction::E2);
  EXPECT_EQ(q.ga.stop, GaStopCriterion::Stability);
  EXPECT_EQ(q.improvement, GaImprovement::None);
  EXPECT_EQ(set.spec("ga_population").unit, "individuals");
  EXPECT_THROW(set.set("ga_population", std::int64_t{1}), ParameterError);
  EXPECT_THROW(set.set("ga_error", std::string("l1")), ParameterError);
  EXPECT_EQ(PolygonGaParams::fromParameters(ParameterSet(PolygonGaParams::specs())).improvement,
            GaImprovement::RepairShift);
}

}  // namespace
}  // namespace gw

// Step 3 of algorithm 5.1 (grasp/pair_refinement.hpp): the branch and bound selects what
// the brute force (exhaustive_refinement: every point pair of every compatible pair
// scored, no bound) selects, to 1e-12, on seeded random stars with and without holes
// (squeezing and expansion pairs), every quality term on (weight 1 each); every
// candidate not pruned is its pair's own optimum, a pruned one says why.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "grasp/grasp_search.hpp"
#include "grasp/shape_objects.hpp"

namespace gw {
namespace {

/// A seeded random star polygon: `n` vertices at equal angles, radii r_lo..r_hi px.
std::vector<cv::Point2d> randomStar(std::mt19937_64& rng, cv::Point2d c, int n, double r_lo, double r_hi) {
  std::uniform_real_distribution<double> radius(r_lo, r_hi);
  std::vector<cv::Point2d> poly;
  for (int k = 0; k < n; ++k) {
    const double a = -2.0 * M_PI * k / n, r = radius(rng);
    poly.push_back({c.x + r * std::cos(a), c.y + r * std::sin(a)});
  }
  return poly;
}

/// Seed s: a 24-vertex star of radii 30-45 px; odd seeds get one or two holes (stars of
/// radii 5-9 px within 11 px of the centre, so inside the outer one and apart).
ObjectDescription randomShape(int seed) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
  const std::vector<cv::Point2d> outer = randomStar(rng, {100, 100}, 24, 30, 45);
  std::vector<std::vector<cv::Point2d>> holes;
  if (seed % 2 == 1) {
    holes.push_back(randomStar(rng, {89, 100}, 10, 5, 9));
    if (seed % 4 == 1) holes.push_back(randomStar(rng, {111, 100}, 10, 5, 9));
  }
  return test::makeObject(outer, holes);
}

/// Every quality term on, weight 1 (Q_open too, which the default preset leaves out).
GraspParams allTerms(bool exhaustive = false) {
  GraspParams p;
  p.quality_preset = QualityPreset::Custom;
  p.setWeights(QualityWeights{1, 1, 1, 1, 1, 1, 1, 1, 1});
  p.exhaustive_refinement = exhaustive;
  return p;
}

bool notBetter(int f, double q, int bf, double bq) { return f != bf ? f > bf : q >= bq - 1e-12; }

class RandomShapes : public ::testing::TestWithParam<int> {};

TEST_P(RandomShapes, BranchAndBoundSelectsTheBruteForceOptimum) {
  const ObjectDescription obj = randomShape(GetParam());
  const GraspSearchResult bb = searchGrasps(obj, allTerms());
  const GraspSearchResult ex = searchGrasps(obj, allTerms(true));
  ASSERT_EQ(bb.status, ex.status) << bb.message << " / " << ex.message;
  ASSERT_EQ(bb.pairs.size(), ex.pairs.size());
  ASSERT_EQ(bb.grasps.size(), ex.grasps.size());
  ASSERT_FALSE(bb.grasps.empty());
  // The best candidate (the selection when stable): same failures, same quality.
  EXPECT_EQ(bb.grasps.front().eval.failed_count, ex.grasps.front().eval.failed_count);
  EXPECT_NEAR(bb.grasps.front().eval.quality, ex.grasps.front().eval.quality, 1e-12);
  EXPECT_FALSE(bb.grasps.front().refinement.pruned);
  std::map<std::pair<int, int>, const Grasp*> by_pair;
  for (const Grasp& g : ex.grasps) {
    EXPECT_FALSE(g.refinement.pruned);  // the brute force prunes nothing
    by_pair[{g.region1, g.region2}] = &g;
  }
  for (const Grasp& g : bb.grasps) {
    const Grasp& e = *by_pair.at({g.region1, g.region2});
    SCOPED_TRACE("regions " + std::to_string(g.region1) + ", " + std::to_string(g.region2));
    if (!g.refinement.pruned) {  // the pair's own optimum
      // (an unstable candidate's evaluateMeasures may pick the other type: stable ones compared)
      if (e.eval.stable()) {
        EXPECT_TRUE(g.eval.stable());
        EXPECT_NEAR(g.eval.quality, e.eval.quality, 1e-12);
      }
      continue;
    }
    const PairRefinement& r = g.refinement;
    EXPECT_EQ(r.reason().rfind("pruned: bound ", 0), 0u) << r.reason();
    // The bound did not beat the best, and the pair's optimum is no better than the bound.
    EXPECT_TRUE(notBetter(r.bound_failed, r.bound_quality, r.best_failed, r.best_quality));
    if (e.eval.stable()) EXPECT_TRUE(notBetter(0, e.eval.quality, r.bound_failed, r.bound_quality));
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomShapes, ::testing::Range(1, 33),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return "seed" + std::to_string(i.param);
                         });

// The sweep above covers both grasp types and prunes: a test of the bound that never
// prunes, or shapes without expansion pairs, would prove nothing.
TEST(RandomShapes, CoverBothGraspTypesAndPrune) {
  int squeezing = 0, expansion = 0, pruned = 0;
  for (int seed = 1; seed < 33; ++seed) {
    const GraspSearchResult r = searchGrasps(randomShape(seed), allTerms());
    for (const Grasp& g : r.grasps) {
      squeezing += g.eval.stable() && g.type == GraspType::Squeezing;
      expansion += g.eval.stable() && g.type == GraspType::Expansion;
      pruned += g.refinement.pruned;
    }
  }
  EXPECT_GT(squeezing, 0);
  EXPECT_GT(expansion, 0);
  EXPECT_GT(pruned, 0);
}

}  // namespace
}  // namespace gw

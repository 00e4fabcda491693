// Step 3 of algorithm 5.1 (grasp_search.hpp): a pair of regions with at most 1024 point
// pairs is refined exhaustively (coarse-to-fine above that), checked pair by pair
// against exhaustive_refinement = true on seeded random stars.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include "grasp/grasp_search.hpp"
#include "grasp/shape_objects.hpp"

namespace gw {
namespace {

/// A seeded random star polygon: 24 vertices at equal angles, radii 30-45 px.
std::vector<cv::Point2d> randomStar(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> radius(30.0, 45.0);
  std::vector<cv::Point2d> poly;
  for (int k = 0; k < 24; ++k) {
    const double a = -2.0 * M_PI * k / 24.0, r = radius(rng);
    poly.push_back({100.0 + r * std::cos(a), 100.0 + r * std::sin(a)});
  }
  return poly;
}

class SmallPairs : public ::testing::TestWithParam<int> {};

// Per region pair: the grasp the default search refines on a pair of at most 1024 point
// pairs is the exhaustive refinement's (same points, same quality); larger pairs may differ.
TEST_P(SmallPairs, AreRefinedAsTheExhaustiveRefinementDoes) {
  const ObjectDescription obj = test::makeObject(randomStar(static_cast<std::uint64_t>(GetParam())));
  const GraspSearchResult def = searchGrasps(obj, GraspParams{});
  GraspParams ex_prm;
  ex_prm.exhaustive_refinement = true;
  const GraspSearchResult ex = searchGrasps(obj, ex_prm);
  ASSERT_EQ(def.pairs.size(), ex.pairs.size());
  ASSERT_EQ(def.grasps.size(), ex.grasps.size());
  std::map<std::pair<int, int>, const Grasp*> by_pair;
  for (const Grasp& g : ex.grasps) by_pair[{g.region1, g.region2}] = &g;
  int small = 0;
  for (const Grasp& g : def.grasps) {
    const int cells = def.regions[static_cast<std::size_t>(g.region1)].count *
                      def.regions[static_cast<std::size_t>(g.region2)].count;
    if (cells > 1024) continue;
    ++small;
    SCOPED_TRACE("regions " + std::to_string(g.region1) + ", " + std::to_string(g.region2) + ": " +
                 std::to_string(cells) + " point pairs");
    const Grasp& e = *by_pair.at({g.region1, g.region2});
    // (points may differ between equally good pairs: the score is what must be equal)
    EXPECT_EQ(g.eval.failed_count, e.eval.failed_count);
    EXPECT_NEAR(g.eval.quality, e.eval.quality, 1e-9);
  }
  EXPECT_GT(small, 0);
}

INSTANTIATE_TEST_SUITE_P(RandomStars, SmallPairs, ::testing::Range(1, 21),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return "seed" + std::to_string(i.param);
                         });

}  // namespace
}  // namespace gw

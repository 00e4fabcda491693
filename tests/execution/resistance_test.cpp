// Ferrari-Canny epsilon (resistance.hpp) against hand computations.
#include <gtest/gtest.h>

#include "exec_shapes.hpp"
#include "execution/resistance.hpp"

namespace gw {
namespace {

class DiscEpsilon : public ::testing::TestWithParam<double> {};

// Two antipodal contacts on a disc of radius R (L = R): the four wrenches
// (+-1, +-mu, -+mu) span a tetrahedron whose faces lie mu / sqrt(mu^2 + 2) from the origin.
TEST_P(DiscEpsilon, TwoAntipodalContactsMatchTheHandComputation) {
  const double mu = GetParam(), R = 37;
  const cv::Point2d c(100, 50);
  const std::vector<ExecutionContact> k{{0, c + cv::Point2d(-R, 0), {-1, 0}, true},
                                        {1, c + cv::Point2d(R, 0), {1, 0}, true}};
  EXPECT_NEAR(resistanceEpsilon(k, mu, c, R), mu / std::sqrt(mu * mu + 2), 1e-12);
}
INSTANTIATE_TEST_SUITE_P(Friction, DiscEpsilon, ::testing::Values(0.1, 0.25, 0.5, 1.0, 2.0));

TEST(Epsilon, IsScaleInvariant) {
  const double mu = 0.4;
  const std::vector<ExecutionContact> small{{0, {-10, 3}, {-1, 0}, true}, {1, {10, -2}, {1, 0}, true}};
  std::vector<ExecutionContact> big = small;
  for (auto& k : big) k.point_px *= 7.5;
  EXPECT_NEAR(resistanceEpsilon(small, mu, {0, 0}, 12), resistanceEpsilon(big, mu, {0, 0}, 90), 1e-12);
}

TEST(Epsilon, IsZeroWithoutFrictionForTwoContactsAndWithoutForceClosure) {
  const std::vector<ExecutionContact> k{{0, {-10, 0}, {-1, 0}, true}, {1, {10, 0}, {1, 0}, true}};
  EXPECT_EQ(resistanceEpsilon(k, 0.0, {0, 0}, 10), 0.0);
  // Both pushing the same way: no closure.
  const std::vector<ExecutionContact> same{{0, {-10, 0}, {-1, 0}, true}, {1, {10, 0}, {-1, 0}, true}};
  EXPECT_EQ(resistanceEpsilon(same, 0.5, {0, 0}, 10), 0.0);
  EXPECT_EQ(resistanceEpsilon({}, 0.5, {0, 0}, 10), 0.0);
}

TEST(Epsilon, FaceContactsResistMoreTorqueThanPointContacts) {
  const double mu = 0.3;
  const std::vector<ExecutionContact> points{{0, {-50, 0}, {-1, 0}, true}, {1, {50, 0}, {1, 0}, true}};
  const std::vector<ExecutionContact> faces{{0, {-50, -20}, {-1, 0}, true},
                                            {0, {-50, 20}, {-1, 0}, true},
                                            {1, {50, -20}, {1, 0}, true},
                                            {1, {50, 20}, {1, 0}, true}};
  EXPECT_GT(resistanceEpsilon(faces, mu, {0, 0}, 54), resistanceEpsilon(points, mu, {0, 0}, 54));
}

TEST(MaterialCentroid, SubtractsHoles) {
  // 100 x 100 square at the origin with a 20 x 20 hole centred at (30, 0).
  const auto outer = test::squarePoly({0, 0}, 100, 0), hole = test::squarePoly({30, 0}, 20, 0);
  const cv::Point2d c = materialCentroid(ExecutionObject{{outer, hole}});
  EXPECT_NEAR(c.x, -(400.0 * 30) / (10000 - 400), 1e-9);
  EXPECT_NEAR(c.y, 0, 1e-9);
  EXPECT_NEAR(characteristicLength(ExecutionObject{{outer}}, {0, 0}), 50 * std::sqrt(2.0), 1e-9);
}

}  // namespace
}  // namespace gw

// The quality map coloured by robust success (evaluation/success_map.hpp) on a
// rectangle: a pair across the middle of the long sides holds, a pair on one side
// does not; the grid is symmetric, NaN on its diagonal, reproducible and cancellable.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>

#include "evaluation/success_map.hpp"
#include "perception/perception.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

ObjectDescription smRectangle() {
  const PerceptionResult per = perceive(
      test::drawPolygon({480, 320}, {{100, 100}, {300, 100}, {300, 160}, {100, 160}}), PerceptionParams{});
  const ObjectDescription* o = per.selectedObject();
  return o ? *o : ObjectDescription{};
}

/// The map sample nearest to image point p.
int sampleNear(const QualityMap& m, const ObjectDescription& obj, cv::Point2d p) {
  int best = -1;
  double bd = 1e300;
  for (std::size_t i = 0; i < m.samples.size(); ++i) {
    const LocationCoord l = m.samples[i];
    const cv::Point2d q =
        obj.contours[static_cast<std::size_t>(l.contour)].points[static_cast<std::size_t>(l.point)];
    if (cv::norm(q - p) < bd) bd = cv::norm(q - p), best = static_cast<int>(i);
  }
  return best;
}

struct Fixture {
  ObjectDescription obj = smRectangle();
  GraspParams gp;
  QualityMap map;
  SuccessMapOptions opt;
  Fixture() {
    QualityMapOptions qo;
    qo.max_samples = 40;
    qo.exhaustive = false;
    qo.with_search = false;
    map = computeQualityMap(obj, gp, qo);
    opt.max_rows = 40;  // every sample its own grid row
    opt.samples = 4;
  }
};

TEST(SuccessMap, AcrossTheMiddleHoldsAlongOneSideDoesNot) {
  Fixture f;
  ASSERT_FALSE(f.obj.empty());
  const SuccessMap s = computeSuccessMap(f.map, f.obj, f.gp, ExecutionParams{}, f.opt);
  ASSERT_TRUE(s.complete);
  EXPECT_EQ(s.stride, 1);
  EXPECT_EQ(s.samples, 4);
  const int top = sampleNear(f.map, f.obj, {200, 100}), bottom = sampleNear(f.map, f.obj, {200, 160});
  const int top_left = sampleNear(f.map, f.obj, {140, 100});
  EXPECT_FLOAT_EQ(s.at(top, bottom), 1.0f);
  EXPECT_FLOAT_EQ(s.at(top, top_left), 0.0f);  // both jaws on the same face: no squeeze
  for (int r = 0; r < s.probability.rows; ++r) {
    EXPECT_TRUE(std::isnan(s.probability(r, r)));
    for (int c = 0; c < r; ++c) {
      EXPECT_EQ(s.probability(r, c), s.probability(c, r));
      EXPECT_GE(s.probability(r, c), 0.0f);
      EXPECT_LE(s.probability(r, c), 1.0f);
    }
  }
}

TEST(SuccessMap, ACoarseGridCoversTheMapAndIsReproducible) {
  Fixture f;
  f.opt.max_rows = 10;
  const SuccessMap a = computeSuccessMap(f.map, f.obj, f.gp, ExecutionParams{}, f.opt);
  const SuccessMap b = computeSuccessMap(f.map, f.obj, f.gp, ExecutionParams{}, f.opt);
  const int n = static_cast<int>(f.map.samples.size());
  EXPECT_EQ(a.stride, (n + 9) / 10);
  EXPECT_LE(a.probability.rows, 10);
  EXPECT_EQ(cv::norm(a.probability != a.probability), cv::norm(b.probability != b.probability));
  for (int r = 0; r < a.probability.rows; ++r)
    for (int c = 0; c < a.probability.cols; ++c)
      if (r != c) EXPECT_EQ(a.probability(r, c), b.probability(r, c));
  EXPECT_EQ(a.at(n - 1, 0), a.probability(a.probability.rows - 1, 0));
  EXPECT_TRUE(std::isnan(a.at(n, 0)));
}

TEST(SuccessMap, CancelledStopsIncomplete) {
  Fixture f;
  std::atomic<bool> cancel{true};
  const SuccessMap s = computeSuccessMap(f.map, f.obj, f.gp, ExecutionParams{}, f.opt, &cancel);
  EXPECT_FALSE(s.complete);
}

}  // namespace
}  // namespace gw

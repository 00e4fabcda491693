// Known-transform tests of the B-spline/RRP translator (thesis 5.3.1): a shape
// moved by a seeded random similarity must carry its grasp to the transformed
// points; RRP coordinates on a spline are the same on its moved copy.
#include <gtest/gtest.h>

#include <random>

#include "tracking/bspline_translator.hpp"
#include "tracking_fixtures.hpp"

namespace gw {
namespace {

TEST(SplineRrp, SameCoordinatesOnTheMovedSpline) {
  const auto c = test::blob(60, 360);
  const BSplineFitResult fit = fitBSpline(test::apply(cv::Matx33d(1, 0, 200, 0, 1, 200, 0, 0, 1), c));
  const cv::Matx23d m(1.2 * std::cos(0.4), -1.2 * std::sin(0.4), 30, 1.2 * std::sin(0.4), 1.2 * std::cos(0.4),
                      -5);
  const QuadraticBSpline moved = transformed(fit.spline, m);
  const int samples = 8 * fit.spline.spans();
  for (const cv::Point2d p : {cv::Point2d(260, 200), cv::Point2d(200, 150), cv::Point2d(150, 230)}) {
    const SplineRrp r = splineRrp(fit.spline, samples, p, 1.0);
    EXPECT_LT(cv::norm(fromSplineRrp(fit.spline, samples, r, 1.0) - p), 1e-6);
    const cv::Point2d q(m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2), m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2));
    EXPECT_LT(cv::norm(fromSplineRrp(moved, samples, r, 1.2) - q), 1e-6);
  }
}

class BSplineShapes : public ::testing::TestWithParam<int> {};

TEST_P(BSplineShapes, CarriesTheGraspUnderSimilarity) {
  const auto shape = test::syntheticShapes()[static_cast<std::size_t>(GetParam())];
  const auto ref = test::describePolygon(shape);
  std::mt19937 rng(3000 + GetParam());
  const BSplineTranslator tr;
  std::vector<double> err;
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(i);
    const auto t = test::randomSimilarity(rng, {320, 240});
    const auto tgt = test::describePolygon(test::apply(t, shape));
    const auto g = test::graspAcross(ref, 30.0 * i, 5);
    const auto r = tr.translate(g, ref, tgt);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_EQ(r.diagnostics.method, "bspline");
    EXPECT_GT(r.diagnostics.spline_control_points, 3);
    err.push_back(cv::norm(r.grasp.points.p1_px - test::apply(t, g.p1_px)));
    err.push_back(cv::norm(r.grasp.points.p2_px - test::apply(t, g.p2_px)));
  }
  EXPECT_LT(test::median(err), 0.5);
  EXPECT_LT(*std::max_element(err.begin(), err.end()), 3.0);
}

INSTANTIATE_TEST_SUITE_P(Synthetic, BSplineShapes, ::testing::Range(0, 4),
                         [](const auto& info) { return "shape" + std::to_string(info.param); });

TEST(BSplineTranslator, FailsWithReasonOnAnEmptyTarget) {
  const auto ref = test::describePolygon(test::syntheticShapes()[0]);
  const auto g = test::graspAcross(ref, 0, 0);
  const auto r = BSplineTranslator().translate(g, ref, ObjectDescription{});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, TranslationFailure::EmptyContour);
}

TEST(BSplineTranslator, FailsWhenTheTargetIsAnotherShape) {
  const auto ref = test::describePolygon(test::blob(60));
  std::vector<cv::Point2d> star;
  for (int i = 0; i < 10; ++i) {
    const double a = M_PI * i / 5, r = i % 2 ? 25 : 90;
    star.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  const auto r =
      BSplineTranslator().translate(test::graspAcross(ref, 0, 0), ref, test::describePolygon(star));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, TranslationFailure::SplineFitFailed) << r.message;
}

}  // namespace
}  // namespace gw

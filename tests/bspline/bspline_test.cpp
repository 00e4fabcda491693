// Quadratic B-splines and their automatic setup (thesis 4.4): the curve's own
// properties, characteristic points on a shape with known curvature, and the
// benchmark of 4.4.4 (a reference contour that is itself a B-spline).
#include <gtest/gtest.h>

#include <cmath>

#include "bspline/bspline_fit.hpp"
#include "bspline/one_sided_distance.hpp"

namespace gw {
namespace {

/// A closed uniform quadratic B-spline: n control points on r = R (1 + a cos(f t)).
QuadraticBSpline referenceSpline(int n, double radius, double amp, int lobes, cv::Point2d c = {200, 200}) {
  QuadraticBSpline s;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n;
    const double r = radius * (1 + amp * std::cos(lobes * t));
    s.control.emplace_back(c.x + r * std::cos(t), c.y + r * std::sin(t));
  }
  return s;
}

using test::oneSidedDistance;

TEST(QuadraticBSpline, SpansJoinContinuouslyAtTheKnots) {
  const QuadraticBSpline s = referenceSpline(7, 50, 0.3, 3);
  for (int j = 0; j < 7; ++j) {
    SCOPED_TRACE(j);
    EXPECT_LT(cv::norm(s.spanPoint(j, 1) - s.spanPoint(j + 1, 0)), 1e-9);
    EXPECT_LT(cv::norm(s.spanTangent(j, 1) - s.spanTangent(j + 1, 0)), 1e-9);
    EXPECT_LT(cv::norm(s.spanPoint(j, 0) - s.knot(j)), 1e-9);
  }
  EXPECT_LT(cv::norm(s.at(3.0 / 7 + 0.5 / 7) - s.spanPoint(3, 0.5)), 1e-9);
}

TEST(QuadraticBSpline, NormalisedSamplingIsInvariantToSimilarities) {
  const QuadraticBSpline s = referenceSpline(9, 40, 0.2, 2);
  const double a = 0.7, k = 1.3;
  const cv::Matx23d m(k * std::cos(a), -k * std::sin(a), 12, k * std::sin(a), k * std::cos(a), -30);
  const auto before = s.sample(50), after = transformed(s, m).sample(50);
  for (std::size_t i = 0; i < before.size(); ++i) {
    const cv::Point2d p = before[i];
    const cv::Point2d q(m(0, 0) * p.x + m(0, 1) * p.y + m(0, 2), m(1, 0) * p.x + m(1, 1) * p.y + m(1, 2));
    EXPECT_LT(cv::norm(q - after[i]), 1e-9);
  }
}

TEST(BSplineSetup, FourLobedShapeHasFourConvexitiesEightInflexionsAndSkipsSingleConcavities) {
  std::vector<cv::Point2d> c;  // r = 60 (1 + 0.25 cos 4t), clockwise on screen (v down)
  for (int i = 0; i < 400; ++i) {
    const double t = 2 * M_PI * i / 400;
    const double r = 60 * (1 + 0.25 * std::cos(4 * t));
    c.emplace_back(200 + r * std::cos(t), 200 + r * std::sin(t));
  }
  const auto pts = characteristicPoints(c, {});
  int convex = 0, concave = 0, inflex = 0, concave_kept = 0;
  for (const auto& p : pts) {
    convex += p.type == CharacteristicType::Convexity;
    concave += p.type == CharacteristicType::Concavity;
    concave_kept += p.type == CharacteristicType::Concavity && p.selected;
    inflex += p.type == CharacteristicType::Inflexion;
    if (p.type == CharacteristicType::Convexity) EXPECT_EQ(p.index % 100, 0) << p.index;  // lobe tips
    if (p.type == CharacteristicType::Concavity) EXPECT_EQ(p.index % 100, 50) << p.index;
  }
  EXPECT_EQ(convex, 4);
  EXPECT_EQ(concave, 4);
  EXPECT_EQ(concave_kept, 0);
  EXPECT_EQ(inflex, 8);
}

struct BenchCase {
  const char* name;
  int controls;
  double amp;
  int lobes;
  bool digitise;  ///< round the contour to integer pixels
  double accuracy_px;
};

class SplineBenchmark : public testing::TestWithParam<BenchCase> {};

TEST_P(SplineBenchmark, RecoversAReferenceSplineWithinTheStatedAccuracy) {
  const BenchCase& bc = GetParam();
  const QuadraticBSpline ref = referenceSpline(bc.controls, 80, bc.amp, bc.lobes);
  std::vector<cv::Point2d> contour = ref.polyline(1.0);
  if (bc.digitise)
    for (auto& p : contour) p = cv::Point2d(std::round(p.x), std::round(p.y));
  BSplineFitParams p;
  p.accuracy_px = bc.accuracy_px;
  const BSplineFitResult r = fitBSpline(contour, p);
  std::cout << bc.name << ": reference " << bc.controls << " control points, recovered " << r.spline.spans()
            << " (initial " << r.initial.spans() << "), accuracy " << r.achieved_accuracy_px
            << " px, iterations " << r.iterations << "\n";
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.achieved_accuracy_px, bc.accuracy_px);
  // Independent check on the curve itself: both ways between fitted and reference splines.
  const auto fitted = r.spline.polyline(0.5), reference = ref.polyline(0.5);
  const double slack = bc.digitise ? 1.0 : 0.25;
  EXPECT_LE(oneSidedDistance(fitted, reference), bc.accuracy_px + slack);
  EXPECT_LE(oneSidedDistance(reference, fitted), bc.accuracy_px + slack);
  EXPECT_LE(r.spline.spans(), 3 * bc.controls);
}

INSTANTIATE_TEST_SUITE_P(Reference, SplineBenchmark,
                         testing::Values(BenchCase{"ellipse_like_10", 10, 0.15, 2, false, 1.0},
                                         BenchCase{"three_lobes_12", 12, 0.3, 3, false, 1.0},
                                         BenchCase{"five_lobes_25", 25, 0.35, 5, true, 2.0},
                                         BenchCase{"five_lobes_25_acc3", 25, 0.35, 5, true, 3.0}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(BSplineSetup, RejectsTinyContours) {
  EXPECT_THROW(fitBSpline({{0, 0}, {1, 0}, {1, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace gw

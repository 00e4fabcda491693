// Curvature functions (thesis eq. 5.2) on synthetic contours with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "grasp/curvature.hpp"
#include "grasp/grasp_regions.hpp"
#include "grasp/grasp_search.hpp"
#include "grasp/shape_objects.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

const CurvatureFunction kAll[] = {CurvatureFunction::KTorsion, CurvatureFunction::KCosine,
                                  CurvatureFunction::KCurvature};

TEST(Curvature, KFromFingerWidthAccountsForSpacing) {
  EXPECT_EQ(kFromFingerWidth(9, 1.0, 1000), 5);  // 2k ~ 9 px at 1 px spacing
  EXPECT_EQ(kFromFingerWidth(9, 0.5, 1000), 9);  // denser points, more of them
  EXPECT_EQ(kFromFingerWidth(9, 3.0, 1000), 2);
  EXPECT_EQ(kFromFingerWidth(1, 5.0, 1000), 1);  // at least 1
  EXPECT_EQ(kFromFingerWidth(100, 1.0, 11), 5);  // at most (n-1)/2
}

TEST(Curvature, StraightSideIsFlatAndRightAngleCornerIs90) {
  const auto pts = test::samplePolyline({{0, 0}, {100, 0}, {100, 60}, {0, 60}});
  ASSERT_EQ(pts.size(), 320u);
  for (auto f : kAll) {
    SCOPED_TRACE(name(f));
    const auto c = curvatureFunction(pts, 5, f);
    EXPECT_NEAR(c[50], 180.0, 1e-9);  // middle of the top side
    EXPECT_NEAR(c[100], 90.0, 1e-9);  // corner (100, 0)
    EXPECT_NEAR(curvatureAt(pts, 100, 5, f), 90.0, 1e-9);
    EXPECT_NEAR(curvatureAt(pts, 103, 5, f), c[103], 1e-9);
    for (double v : c) {
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 180.0 + 1e-9);
    }
  }
}

TEST(Curvature, KTorsionPrefixSumsMatchDirectFormula) {
  const auto pts = test::samplePolyline(test::circlePolygon({50, 50}, 30, 17));
  for (int k : {1, 3, 7}) {
    const auto c = curvatureFunction(pts, k, CurvatureFunction::KTorsion);
    for (int i = 0; i < static_cast<int>(pts.size()); i += 7)
      EXPECT_NEAR(c[static_cast<std::size_t>(i)], curvatureAt(pts, i, k, CurvatureFunction::KTorsion), 1e-9);
  }
}

TEST(Curvature, CircleIsUniformAndBelowFlat) {
  const auto pts = test::samplePolyline(test::circlePolygon({0, 0}, 50, 720));
  const auto c = curvatureFunction(pts, 5, CurvatureFunction::KTorsion);
  double lo = 1e9, hi = -1e9;
  for (double v : c) lo = std::min(lo, v), hi = std::max(hi, v);
  EXPECT_LT(hi - lo, 0.5);
  // Mean of the points at arc s, 2s, ..., ks: the vector to it deviates from
  // the tangent by ~ s (2k+1) / (6R); both sides: 180 - alpha ~ s (2k+1) / (3R) rad.
  const double s = meanPointSpacing(pts);
  EXPECT_NEAR(180.0 - lo, s * 11.0 / (3.0 * 50.0) * 180.0 / CV_PI, 0.05);
}

TEST(Curvature, OutwardNormalsOfClockwiseRectangle) {
  const auto obj = test::makeObject({{0, 0}, {100, 0}, {100, 60}, {0, 60}});
  const auto& pts = obj.external().points;
  const auto n = normals(pts, 5);
  EXPECT_NEAR(n[50].x, 0, 1e-9);  // top side (v = 0): outward is -v
  EXPECT_NEAR(n[50].y, -1, 1e-9);
  EXPECT_NEAR(n[130].x, 1, 1e-9);  // right side: +u
  const auto na = normalAt(pts, 130, 5);
  EXPECT_NEAR(na.x, 1, 1e-9);
}

TEST(Curvature, DegenerateContoursDoNotCrash) {
  for (std::size_t n : {0u, 1u, 2u, 3u}) {
    std::vector<cv::Point2d> pts(n, cv::Point2d(5, 5));
    for (auto f : kAll) {
      const auto c = curvatureFunction(pts, 5, f);
      EXPECT_EQ(c.size(), n);
      for (double v : c) EXPECT_TRUE(std::isfinite(v));
    }
    const auto nn = normals(pts, 5);
    for (const auto& v : nn) EXPECT_TRUE(std::isfinite(v.x) && std::isfinite(v.y));
  }
  EXPECT_THROW(curvatureFunctionFromName("k_banana"), ParameterError);
  EXPECT_EQ(curvatureFunctionFromName("k_cosine"), CurvatureFunction::KCosine);
}

TEST(GraspRegions, RectangleHasOneRegionPerSide) {
  const auto obj = test::makeObject({{0, 0}, {100, 0}, {100, 60}, {0, 60}});
  GraspParams prm;
  const auto& pts = obj.external().points;
  const auto c = curvatureFunction(pts, 5, prm.curvature_function);
  const auto regs = extractRegions(obj.external(), 0, c, normals(pts, 5), prm);
  ASSERT_EQ(regs.size(), 4u);
  for (const auto& r : regs) {
    EXPECT_NEAR(std::hypot(r.normal.x, r.normal.y), 1.0, 1e-9);
    EXPECT_LT(r.accumulated_curvature, GraspParams{}.region_bending_limit_deg);  // only the corner ends bend
    EXPECT_GT(r.count, 40);
  }
}

TEST(GraspRegions, CircleIsCutIntoSmallRegionsByAccumulatedCurvature) {
  // Fig. 5.4: the accumulated curvature splits a circle into several regions.
  const auto obj = test::makeObject(test::circlePolygon({0, 0}, 60, 720));
  const auto& pts = obj.external().points;
  for (auto mode : {RegionAccumulation::Bending, RegionAccumulation::Excess}) {
    GraspParams prm;
    prm.region_accumulation = mode;
    const auto c = curvatureFunction(pts, 5, prm.curvature_function);
    const auto regs = extractRegions(obj.external(), 0, c, normals(pts, 5), prm);
    EXPECT_GE(regs.size(), 4u);
    int total = 0;
    for (const auto& r : regs) total += r.count;
    EXPECT_GE(total, static_cast<int>(pts.size()) - 5 * static_cast<int>(regs.size()));
  }
}

/// Regions of a synthetic curvature array (Excess accumulation: each flat point adds
/// alpha_i - alpha_deg; spacing 1 px, so min_region_length_px counts points).
std::vector<GraspRegion> excessRegions(const std::vector<double>& curv, double limit_deg, double min_len_px) {
  GraspParams prm;
  prm.region_accumulation = RegionAccumulation::Excess;
  prm.alpha_deg = 160;
  prm.region_excess_limit_deg = limit_deg;
  prm.min_region_length_px = min_len_px;
  const std::vector<cv::Point2d> nrm(curv.size(), cv::Point2d(0, -1));
  return regionsFromCurvature(0, curv, nrm, {}, 1.0, 1, prm);
}

/// Points [first, first + len) of an n-point contour set to `value`, others 100 (not flat).
std::vector<double> runs(int n, const std::vector<std::pair<int, int>>& first_len, double value) {
  std::vector<double> c(static_cast<std::size_t>(n), 100.0);
  for (auto [f, l] : first_len)
    for (int i = f; i < f + l; ++i) c[static_cast<std::size_t>(i % n)] = value;
  return c;
}

TEST(GraspRegions, RunsShorterThanTheLowerBoundAreDropped) {
  // Runs of 4 and 12 points; the bound 5 px drops the first (thesis 5.2.7, step 1).
  const auto regs = excessRegions(runs(60, {{5, 4}, {30, 12}}, 170), 1e9, 5);
  ASSERT_EQ(regs.size(), 1u);
  EXPECT_EQ(regs[0].first, 30);
  EXPECT_EQ(regs[0].count, 12);
}

TEST(GraspRegions, TheLimitClosesARegionOnlyOnceItIsLongEnoughAndAShortTailJoinsIt) {
  // One run of 23 points, each adding 10 deg of excess; limit 30 deg -> pieces of 3 points,
  // but with a 5 px bound a piece closes at 5 points: 5 + 5 + 5 + 5, and the 3-point tail
  // joins the last piece. Every point of the run is in a region.
  const auto regs = excessRegions(runs(80, {{10, 23}}, 170), 30, 5);
  ASSERT_EQ(regs.size(), 4u);
  int total = 0;
  for (const auto& r : regs) {
    EXPECT_GE(r.count, 5);
    total += r.count;
  }
  EXPECT_EQ(total, 23);
  EXPECT_EQ(regs.front().first, 10);
  EXPECT_EQ(regs.back().last, 32);
  EXPECT_EQ(regs.back().count, 8);
  // Without the bound the limit cuts every 3 points and the 2-point tail stands alone.
  const auto loose = excessRegions(runs(80, {{10, 23}}, 170), 30, 0);
  EXPECT_EQ(loose.size(), 8u);
}

}  // namespace
}  // namespace gw

namespace gw {
namespace {

TEST(Curvature, PolynomialAngleMatchesAtan2) {
  double worst = 0;
  for (int i = 0; i <= 20000; ++i) {
    const double t = -CV_PI + 2 * CV_PI * i / 20000.0;
    for (double r : {1e-3, 1.0, 250.0}) {
      const double c = r * std::cos(t), s = r * std::sin(t);
      worst = std::max(worst, std::abs(angleFromDotCross(c, s) - std::atan2(std::abs(s), c) * 180.0 / CV_PI));
    }
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_EQ(angleFromDotCross(-1, 0), 180.0);
  EXPECT_EQ(angleFromDotCross(0, 1), 90.0);
  EXPECT_EQ(angleFromDotCross(0, 0), 0.0);
}

TEST(Curvature, OnePassGeometryMatchesTheSeparateFunctions) {
  const auto pts = test::samplePolyline(test::circlePolygon({50, 50}, 40, 11));
  std::vector<double> c;
  std::vector<cv::Point2d> n;
  std::vector<int> s;
  for (auto f : kAll) {
    contourGeometry(pts, 4, f, &c, &n, &s);
    const auto c2 = curvatureFunction(pts, 4, f);
    const auto n2 = normals(pts, 4);
    const auto s2 = turnSigns(pts, 4);
    for (std::size_t i = 0; i < pts.size(); ++i) {
      EXPECT_NEAR(c[i], c2[i], 1e-9);
      EXPECT_NEAR(n[i].x, n2[i].x, 1e-12);
      EXPECT_EQ(s[i], s2[i]);
      EXPECT_EQ(s[i], c[i] < 180.0 - 1e-6 ? 1 : 0) << i;  // a convex polygon turns right, or is straight
    }
  }
}

}  // namespace
}  // namespace gw

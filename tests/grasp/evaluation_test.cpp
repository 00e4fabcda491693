// Grasp evaluation (thesis 5.2.6) against an independent brute-force formula,
// and the relative-to-moments coordinates (table 5.1).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "grasp/grasp.hpp"
#include "grasp/shape_objects.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

constexpr double kDeg = 180.0 / CV_PI;

/// Reference k-torsion: acos of the normalized dot product, loops written out.
double refKTorsion(const std::vector<cv::Point2d>& p, int i, int k) {
  const int n = static_cast<int>(p.size());
  double ax = 0, ay = 0, bx = 0, by = 0;
  for (int j = 1; j <= k; ++j) {
    const auto& a = p[static_cast<std::size_t>((i - j + n) % n)];
    const auto& b = p[static_cast<std::size_t>((i + j) % n)];
    ax += a.x / k, ay += a.y / k, bx += b.x / k, by += b.y / k;
  }
  const double ux = ax - p[static_cast<std::size_t>(i)].x, uy = ay - p[static_cast<std::size_t>(i)].y;
  const double vx = bx - p[static_cast<std::size_t>(i)].x, vy = by - p[static_cast<std::size_t>(i)].y;
  const double c = (ux * vx + uy * vy) / (std::sqrt(ux * ux + uy * uy) * std::sqrt(vx * vx + vy * vy));
  return std::acos(std::clamp(c, -1.0, 1.0)) * kDeg;
}

TEST(EvaluateGrasp, MatchesBruteForceOnAnEllipse) {
  std::vector<cv::Point2d> ellipse;
  for (int i = 0; i < 400; ++i) {
    const double t = 2 * CV_PI * i / 400;
    ellipse.emplace_back(300 + 120 * std::cos(t), 200 + 70 * std::sin(t));
  }
  const auto obj = test::makeObject(ellipse, {}, 1.0);
  const auto& pts = obj.external().points;
  const int n = static_cast<int>(pts.size());
  GraspParams prm;
  // The thesis quality, checked below: 5.2.7 step 4, alpha, beta, gamma normalised, equal weights
  // (no opening term since the thesis preset became the literal ranking).
  prm.setWeights(presetWeights(QualityPreset::Thesis));
  const int k = kFromFingerWidth(prm.finger_width_px, meanPointSpacing(pts), pts.size());
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, n - 1);
  const cv::Point2d c = obj.moments.centroid_px;
  for (int trial = 0; trial < 200; ++trial) {
    const int i = pick(rng), j = pick(rng);
    if (i == j) continue;
    const auto e = evaluateGrasp(obj, {0, i}, {0, j}, prm);
    const cv::Point2d p1 = pts[static_cast<std::size_t>(i)], p2 = pts[static_cast<std::size_t>(j)];
    EXPECT_NEAR(e.alpha1_deg, refKTorsion(pts, i, k), 1e-3);  // polynomial arctangent
    EXPECT_NEAR(e.alpha2_deg, refKTorsion(pts, j, k), 1e-3);
    // gamma: point-line distance |(p2-p1) x (c-p1)| / |p2-p1|
    const double L = std::hypot(p2.x - p1.x, p2.y - p1.y);
    EXPECT_NEAR(e.gamma_px, std::abs((p2.x - p1.x) * (c.y - p1.y) - (p2.y - p1.y) * (c.x - p1.x)) / L, 1e-9);
    EXPECT_NEAR(e.opening_px, L, 1e-9);
    // |beta|: unsigned angle between the normal and the ideal finger direction.
    const cv::Point2d n1 = normalAt(pts, i, k), n2 = normalAt(pts, j, k);
    const cv::Point2d u = (p2 - p1) * (1.0 / L);
    const double sign = e.type == GraspType::Squeezing ? -1.0 : 1.0;
    EXPECT_NEAR(std::abs(e.beta1_deg), std::acos(std::clamp(sign * u.dot(n1), -1.0, 1.0)) * kDeg, 1e-6);
    EXPECT_NEAR(std::abs(e.beta2_deg), std::acos(std::clamp(-sign * u.dot(n2), -1.0, 1.0)) * kDeg, 1e-6);
    // The chosen type is the one with the smaller total beta.
    const double other = std::acos(std::clamp(-sign * u.dot(n1), -1.0, 1.0)) * kDeg +
                         std::acos(std::clamp(sign * u.dot(n2), -1.0, 1.0)) * kDeg;
    EXPECT_LE(std::abs(e.beta1_deg) + std::abs(e.beta2_deg), other + 1e-9);
    // Checks and quality.
    const int failed = (e.alpha1_deg < 160) + (e.alpha2_deg < 160) + (std::abs(e.beta1_deg) > 10) +
                       (std::abs(e.beta2_deg) > 10) + (e.gamma_px > 25);
    EXPECT_EQ(e.failed_count, failed);
    const double q = ((180 - e.alpha1_deg) + (180 - e.alpha2_deg)) / 40.0 +
                     (std::abs(e.beta1_deg) + std::abs(e.beta2_deg)) / 20.0 + e.gamma_px / 25.0;
    EXPECT_NEAR(e.quality, q, 1e-9);
  }
}

TEST(EvaluateGrasp, AntipodalPairOnARectangleAndReasons) {
  const auto obj = test::makeObject({{0, 0}, {100, 0}, {100, 60}, {0, 60}});
  GraspParams prm;
  // top side middle (index 50) and bottom side middle: bottom runs from (100,60) to (0,60), indices 160..260.
  const auto e = evaluateGrasp(obj, {0, 50}, {0, 210}, prm);
  EXPECT_EQ(e.type, GraspType::Squeezing);
  EXPECT_NEAR(e.beta1_deg, 0, 1e-9);
  EXPECT_NEAR(e.beta2_deg, 0, 1e-9);
  EXPECT_NEAR(e.gamma_px, 0, 1e-9);
  EXPECT_NEAR(e.opening_px, 60, 1e-9);
  EXPECT_TRUE(e.stable());
  EXPECT_TRUE(e.reasons().empty());
  // A slanted pair: top at u = 30, bottom at u = 70 -> beta = atan(40/60) = 33.7 deg, fails beta1/beta2.
  const auto s = evaluateGrasp(obj, {0, 30}, {0, 190}, prm);
  EXPECT_NEAR(std::abs(s.beta1_deg), std::atan2(40, 60) * kDeg, 1e-9);
  EXPECT_TRUE(s.checks[static_cast<int>(Criterion::Beta1)].failed);
  EXPECT_NEAR(s.checks[static_cast<int>(Criterion::Beta1)].excess, std::atan2(40, 60) * kDeg - 10, 1e-9);
  EXPECT_NE(s.reasons().find("beta1"), std::string::npos);
  // Corner point: alpha = 90 fails alpha1 by 70 deg.
  const auto c = evaluateGrasp(obj, {0, 100}, {0, 210}, prm);
  EXPECT_NEAR(c.alpha1_deg, 90, 1e-9);
  EXPECT_NEAR(c.checks[static_cast<int>(Criterion::Alpha1)].excess, 70, 1e-9);
  EXPECT_THROW(evaluateGrasp(obj, {0, 100000}, {0, 1}, prm), std::out_of_range);
  EXPECT_THROW(evaluateGrasp(obj, {3, 0}, {0, 1}, prm), std::out_of_range);
}

TEST(EvaluateGrasp, ExpansionInsideAHole) {
  const auto obj = test::makeObject(test::rotatedRect({100, 100}, 160, 160, 0),
                                    {test::rotatedRect({100, 100}, 80, 40, 0)});
  const auto& hole = obj.contours[1].points;
  // Find the hole points at (100, 80) and (100, 120).
  int top = -1, bottom = -1;
  for (int i = 0; i < static_cast<int>(hole.size()); ++i) {
    if (std::hypot(hole[static_cast<std::size_t>(i)].x - 100, hole[static_cast<std::size_t>(i)].y - 80) <
        1e-9)
      top = i;
    if (std::hypot(hole[static_cast<std::size_t>(i)].x - 100, hole[static_cast<std::size_t>(i)].y - 120) <
        1e-9)
      bottom = i;
  }
  ASSERT_GE(top, 0);
  ASSERT_GE(bottom, 0);
  const auto e = evaluateGrasp(obj, {1, top}, {1, bottom}, GraspParams{});
  EXPECT_EQ(e.type, GraspType::Expansion);
  EXPECT_NEAR(e.beta1_deg, 0, 1e-9);
  EXPECT_NEAR(e.opening_px, 40, 1e-9);
  EXPECT_TRUE(e.stable());
}

TEST(RelativeCoords, RoundTripAndInvariance) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int trial = 0; trial < 100; ++trial) {
    ShapeMoments m;
    m.area_px2 = 1000 + 9000 * (U(rng) + 1);
    m.centroid_px = {300 + 100 * U(rng), 200 + 100 * U(rng)};
    m.theta_min_rad = U(rng) * CV_PI / 2;
    const cv::Point2d p1(m.centroid_px.x + 80 * U(rng), m.centroid_px.y + 80 * U(rng));
    const cv::Point2d p2(m.centroid_px.x + 80 * U(rng), m.centroid_px.y + 80 * U(rng));
    const auto r = relativeCoords(m, p1, p2);
    const auto [q1, q2] = graspLineFromRelative(m, r);
    EXPECT_NEAR(q1.x, p1.x, 1e-6);
    EXPECT_NEAR(q1.y, p1.y, 1e-6);
    EXPECT_NEAR(q2.x, p2.x, 1e-6);
    EXPECT_NEAR(q2.y, p2.y, 1e-6);
    EXPECT_LE(r.dist_gp1, r.dist_gp2);
    // Similarity transform of the object: rotation a, scale s, translation t.
    const double a = U(rng) * 1.2, s = 1.5 + U(rng);
    const cv::Point2d t(40 * U(rng), 40 * U(rng));
    auto T = [&](cv::Point2d p) {
      const cv::Point2d d = p - m.centroid_px;
      return m.centroid_px + t +
             cv::Point2d(s * (std::cos(a) * d.x - std::sin(a) * d.y),
                         s * (std::sin(a) * d.x + std::cos(a) * d.y));
    };
    ShapeMoments m2 = m;
    m2.area_px2 = m.area_px2 * s * s;
    m2.centroid_px = m.centroid_px + t;
    m2.theta_min_rad = m.theta_min_rad + a;
    const auto r2 = relativeCoords(m2, T(p1), T(p2));
    EXPECT_NEAR(r2.dist_c, r.dist_c, 1e-6);
    EXPECT_NEAR(r2.angle_w_imin_deg, r.angle_w_imin_deg, 1e-6);
    EXPECT_NEAR(r2.dist_gp1, r.dist_gp1, 1e-6);
    EXPECT_NEAR(r2.dist_gp2, r.dist_gp2, 1e-6);
  }
}

TEST(RelativeCoords, KnownValuesOnAHorizontalAxis) {
  ShapeMoments m;
  m.area_px2 = 10000;  // s = 100
  m.centroid_px = {0, 0};
  m.theta_min_rad = 0;  // I_min along +u
  // Vertical grasp line at u = 20 from v = -30 to v = 50.
  const auto r = relativeCoords(m, {20, -30}, {20, 50});
  EXPECT_NEAR(r.dist_c, 0.2, 1e-12);
  EXPECT_NEAR(r.angle_w_imin_deg, 90, 1e-12);
  EXPECT_NEAR(r.dist_gp1, -0.3, 1e-12);
  EXPECT_NEAR(r.dist_gp2, 0.5, 1e-12);
  // Parallel to the axis: X is the foot of the perpendicular from the centroid.
  const auto p = relativeCoords(m, {-10, 5}, {30, 5});
  EXPECT_NEAR(p.angle_w_imin_deg, 0, 1e-12);
  EXPECT_NEAR(p.dist_gp1, -0.1, 1e-12);
  EXPECT_NEAR(p.dist_gp2, 0.3, 1e-12);
}

TEST(Names, EnumsHaveJsonNames) {
  EXPECT_STREQ(name(GraspType::Squeezing), "squeezing");
  EXPECT_STREQ(name(GraspType::Expansion), "expansion");
  EXPECT_STREQ(name(Criterion::OpeningMax), "opening_max");
  EXPECT_STREQ(name(GraspSearchStatus::NoStableGrasp), "no_stable_grasp");
}

}  // namespace
}  // namespace gw

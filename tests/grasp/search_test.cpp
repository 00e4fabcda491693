// Grasp search (algorithm 5.1) on synthetic shapes with known answers.
#include <gtest/gtest.h>

#include <cmath>

#include "common/error.hpp"
#include "grasp/grasp_search.hpp"
#include "grasp/shape_objects.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

double dist(cv::Point2d a, cv::Point2d b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// Every grasp is consistent: points on their contours, checks in enum order, ranking sorted.
void expectConsistent(const ObjectDescription& obj, const GraspSearchResult& r) {
  ASSERT_EQ(r.curvature_deg.size(), obj.contours.size());
  for (std::size_t i = 0; i < r.grasps.size(); ++i) {
    const Grasp& g = r.grasps[i];
    EXPECT_EQ(obj.point(g.p1_loc), g.p1_px);
    EXPECT_EQ(obj.point(g.p2_loc), g.p2_px);
    EXPECT_EQ(obj.toLocation(g.p1_rrp), g.p1_loc);
    EXPECT_EQ(obj.toLocation(g.p2_rrp), g.p2_loc);
    ASSERT_EQ(g.eval.checks.size(), 9u);
    int failed = 0;
    for (std::size_t c = 0; c < 9; ++c) {
      EXPECT_EQ(static_cast<int>(g.eval.checks[c].criterion), static_cast<int>(c));
      failed += g.eval.checks[c].failed;
      EXPECT_EQ(g.eval.checks[c].failed, g.eval.checks[c].excess > 0);
    }
    EXPECT_EQ(failed, g.eval.failed_count);
    EXPECT_GE(g.eval.quality, 0.0);
    EXPECT_GE(g.region1, 0);
    EXPECT_GE(g.region2, 0);
    if (i > 0) {
      const Grasp& p = r.grasps[i - 1];
      EXPECT_TRUE(p.eval.failed_count < g.eval.failed_count ||
                  (p.eval.failed_count == g.eval.failed_count && p.eval.quality <= g.eval.quality));
    }
  }
  if (r.selected >= 0) {
    EXPECT_EQ(r.status, GraspSearchStatus::Ok);
    EXPECT_TRUE(r.grasps[static_cast<std::size_t>(r.selected)].eval.stable());
  }
}

struct RectCase {
  double angle_deg, w, h;
};

void PrintTo(const RectCase& c, std::ostream* os) {
  *os << c.w << "x" << c.h << " px at " << c.angle_deg << " deg";
}

class RotatedRectangle : public ::testing::TestWithParam<RectCase> {};

TEST_P(RotatedRectangle, BestGraspSqueezesTheShortSideThroughTheCentroid) {
  const auto [angle, w, h] = GetParam();
  SCOPED_TRACE(::testing::Message() << "angle " << angle << " size " << w << "x" << h);
  const cv::Point2d c(320.3, 240.7);
  const auto obj = test::makeObject(test::rotatedRect(c, w, h, angle));
  const auto r = searchGrasps(obj);
  expectConsistent(obj, r);
  ASSERT_EQ(r.status, GraspSearchStatus::Ok) << r.message;
  const Grasp& g = *r.selectedGrasp();
  EXPECT_EQ(g.type, GraspType::Squeezing);
  EXPECT_NEAR(g.eval.opening_px, std::min(w, h), 1.0);
  EXPECT_LT(std::abs(g.eval.beta1_deg), 1.0);
  EXPECT_LT(std::abs(g.eval.beta2_deg), 1.0);
  EXPECT_LT(g.eval.gamma_px, 1.0);
  EXPECT_GT(g.eval.alpha1_deg, 179.0);
  EXPECT_GT(g.eval.alpha2_deg, 179.0);
  EXPECT_NEAR(dist((g.p1_px + g.p2_px) * 0.5, obj.moments.centroid_px), 0.0, 1.0);
  // The grasp line is perpendicular to the long side: along the minimum-inertia axis' normal.
  EXPECT_NEAR(std::abs(std::abs(g.relative.angle_w_imin_deg) - 90.0), 0.0, 1.5);
  // The long-side grasp is also found (it is stable too), ranked below.
  bool long_found = false;
  for (const auto& o : r.grasps)
    long_found |= o.eval.stable() && std::abs(o.eval.opening_px - std::max(w, h)) < 1.5;
  EXPECT_TRUE(long_found);
}

INSTANTIATE_TEST_SUITE_P(AnglesAndSizes, RotatedRectangle,
                         ::testing::Values(RectCase{0, 120, 60}, RectCase{17, 120, 60}, RectCase{45, 120, 60},
                                           RectCase{90, 120, 60}, RectCase{133, 120, 60},
                                           RectCase{-70, 120, 60}, RectCase{0, 200, 40},
                                           RectCase{30, 200, 40}, RectCase{60, 80, 50}, RectCase{-15, 50, 90},
                                           RectCase{200, 300, 100}),
                         [](const auto& info) {
                           return test::testName("angle" +
                                                 std::to_string(static_cast<int>(info.param.angle_deg)) +
                                                 "_" + std::to_string(static_cast<int>(info.param.w)) + "x" +
                                                 std::to_string(static_cast<int>(info.param.h)));
                         });

TEST(GraspSearch, DiscGivesSqueezingGraspThroughTheCentre) {
  const auto obj = test::makeObject(test::circlePolygon({200, 150}, 60, 720));
  const auto r = searchGrasps(obj);
  expectConsistent(obj, r);
  ASSERT_EQ(r.status, GraspSearchStatus::Ok) << r.message;
  const Grasp& g = *r.selectedGrasp();
  EXPECT_EQ(g.type, GraspType::Squeezing);
  EXPECT_NEAR(g.eval.opening_px, 120, 1.5);
  EXPECT_LT(g.eval.gamma_px, 1.5);
  EXPECT_LT(std::abs(g.eval.beta1_deg), 2.0);
  EXPECT_GT(r.regions.size(), 4u);
}

TEST(GraspSearch, AnnulusHasExpansionGraspsOnTheHole) {
  const cv::Point2d c(200, 200);
  const auto obj = test::makeObject(test::circlePolygon(c, 90, 720), {test::circlePolygon(c, 45, 360)});
  const auto r = searchGrasps(obj);
  expectConsistent(obj, r);
  ASSERT_EQ(r.status, GraspSearchStatus::Ok) << r.message;
  int expansion = 0, wall = 0;
  for (const auto& g : r.grasps) {
    if (g.type == GraspType::Expansion && g.eval.stable()) {
      ++expansion;
      EXPECT_EQ(g.p1_loc.contour, 1);
      EXPECT_EQ(g.p2_loc.contour, 1);
      EXPECT_NEAR(g.eval.opening_px, 90, 2.0);
    }
    if (g.type == GraspType::Squeezing && g.eval.stable() && g.p1_loc.contour != g.p2_loc.contour) ++wall;
  }
  EXPECT_GT(expansion, 0);
  EXPECT_GT(wall, 0);  // squeezing across the ring wall (outer contour vs hole)
  bool hole_regions = false;
  for (const auto& reg : r.regions) hole_regions |= reg.contour == 1;
  EXPECT_TRUE(hole_regions);
  // Holes ignored on request: no expansion grasp any more.
  GraspParams no_holes;
  no_holes.use_holes = false;
  const auto r2 = searchGrasps(obj, no_holes);
  for (const auto& g : r2.grasps) EXPECT_EQ(g.type, GraspType::Squeezing);
  EXPECT_TRUE(r2.curvature_deg[1].empty());
}

TEST(GraspSearch, LShapeSqueezesAnArmOnALineThroughTheCentroid) {
  // Arms 30 px wide, 100 px long; the centroid (35.6, 35.6)+offset lies outside the object.
  const cv::Point2d o(50, 50);
  std::vector<cv::Point2d> l = {{0, 0}, {100, 0}, {100, 30}, {30, 30}, {30, 100}, {0, 100}};
  for (auto& p : l) p += o;
  const auto obj = test::makeObject(l);
  EXPECT_NEAR(obj.moments.centroid_px.x, o.x + 35.588, 0.05);
  const auto r = searchGrasps(obj);
  expectConsistent(obj, r);
  ASSERT_EQ(r.status, GraspSearchStatus::Ok) << r.message;
  const Grasp& g = *r.selectedGrasp();
  EXPECT_EQ(g.type, GraspType::Squeezing);
  EXPECT_NEAR(g.eval.opening_px, 30, 1.5);
  EXPECT_LT(g.eval.gamma_px, 2.0);
}

TEST(GraspSearch, GripperLimitsRejectWithReasons) {
  const auto obj = test::makeObject(test::rotatedRect({100, 100}, 120, 60, 0));
  GraspParams prm;
  prm.max_opening_px = 40;  // nothing fits
  auto r = searchGrasps(obj, prm);
  EXPECT_NE(r.status, GraspSearchStatus::Ok);
  EXPECT_EQ(r.selected, -1);
  for (const auto& g : r.grasps) {
    EXPECT_FALSE(g.eval.feasible);
    EXPECT_TRUE(g.eval.checks[static_cast<int>(Criterion::OpeningMax)].failed);
  }
  prm.max_opening_px = 100;  // only the short side fits
  prm.min_opening_px = 50;
  r = searchGrasps(obj, prm);
  ASSERT_EQ(r.status, GraspSearchStatus::Ok);
  EXPECT_NEAR(r.selectedGrasp()->eval.opening_px, 60, 1.0);
  prm.min_opening_px = 70;
  prm.max_opening_px = 200;  // only the long side
  r = searchGrasps(obj, prm);
  ASSERT_EQ(r.status, GraspSearchStatus::Ok);
  EXPECT_NEAR(r.selectedGrasp()->eval.opening_px, 120, 1.0);
}

TEST(GraspSearch, ExhaustiveRefinementIsAtLeastAsGood) {
  const auto obj = test::makeObject(test::rotatedRect({200, 200}, 150, 70, 23));
  GraspParams fast, full;
  full.exhaustive_refinement = true;
  const auto a = searchGrasps(obj, fast), b = searchGrasps(obj, full);
  ASSERT_EQ(a.status, GraspSearchStatus::Ok);
  ASSERT_EQ(b.status, GraspSearchStatus::Ok);
  EXPECT_EQ(a.pairs.size(), b.pairs.size());
  EXPECT_LE(b.selectedGrasp()->eval.quality, a.selectedGrasp()->eval.quality + 1e-12);
}

TEST(GraspSearch, AllCurvatureFunctionsFindTheRectangleGrasp) {
  const auto obj = test::makeObject(test::rotatedRect({200, 200}, 150, 70, 10));
  for (auto f : {CurvatureFunction::KTorsion, CurvatureFunction::KCosine, CurvatureFunction::KCurvature}) {
    SCOPED_TRACE(name(f));
    GraspParams prm;
    prm.curvature_function = f;
    const auto r = searchGrasps(obj, prm);
    ASSERT_EQ(r.status, GraspSearchStatus::Ok) << r.message;
    EXPECT_NEAR(r.selectedGrasp()->eval.opening_px, 70, 1.0);
  }
}

TEST(GraspSearch, LiteralExcessAccumulationAlsoFindsTheRectangleGrasp) {
  const auto obj = test::makeObject(test::rotatedRect({200, 200}, 160, 70, -20));
  GraspParams prm;
  prm.region_accumulation = RegionAccumulation::Excess;
  const auto r = searchGrasps(obj, prm);
  expectConsistent(obj, r);
  ASSERT_EQ(r.status, GraspSearchStatus::Ok) << r.message;
  EXPECT_NEAR(r.selectedGrasp()->eval.opening_px, 70, 1.0);
  EXPECT_LT(r.selectedGrasp()->eval.gamma_px, 1.0);
  // Straight sides are cut into several regions in this mode.
  EXPECT_GT(r.regions.size(), 4u);
}

TEST(GraspSearch, RejectedGraspsKeepTheirReasons) {
  // An off-centre hole moves the centroid off the symmetric point pairs.
  const auto obj = test::makeObject(test::rotatedRect({100.37, 100.81}, 90, 40, 17),
                                    {test::rotatedRect({121.3, 106.2}, 9.3, 7.1, 17)});
  GraspParams prm;
  prm.gamma_px = 1e-9;  // no line between sampled points passes that close to the centroid
  const auto r = searchGrasps(obj, prm);
  expectConsistent(obj, r);
  EXPECT_EQ(r.status, GraspSearchStatus::NoStableGrasp);
  EXPECT_EQ(r.selected, -1);
  ASSERT_FALSE(r.grasps.empty());
  EXPECT_NE(r.message.find("none stable"), std::string::npos);
  for (const auto& g : r.grasps) {
    EXPECT_GT(g.eval.failed_count, 0);
    EXPECT_FALSE(g.eval.reasons().empty());
  }
}

TEST(GraspSearch, DegenerateInputsGiveAClearStatus) {
  ObjectDescription empty;
  EXPECT_EQ(searchGrasps(empty).status, GraspSearchStatus::NoObject);
  for (std::size_t n : {0u, 1u, 2u, 5u}) {
    ObjectDescription o;
    o.contours.resize(1);
    for (std::size_t i = 0; i < n; ++i)
      o.contours[0].points.emplace_back(10.0 + static_cast<double>(i), 10.0);
    const auto r = searchGrasps(o);
    EXPECT_EQ(r.status, GraspSearchStatus::ContourTooSmall) << n;
    EXPECT_FALSE(r.message.empty());
  }
  {  // all points at one place
    ObjectDescription o;
    o.contours.resize(1);
    o.contours[0].points.assign(50, cv::Point2d(3, 3));
    const auto r = searchGrasps(o);
    EXPECT_NE(r.status, GraspSearchStatus::Ok);
    EXPECT_EQ(r.selected, -1);
  }
  {  // a zero-area back-and-forth segment
    const auto o = test::makeObject({{0, 0}, {50, 0}});
    const auto r = searchGrasps(o);
    EXPECT_EQ(r.selected == -1, r.status != GraspSearchStatus::Ok);
    for (const auto& g : r.grasps) EXPECT_TRUE(std::isfinite(g.eval.quality));
  }
  {  // tiny 3x3 square: too sharp everywhere, or too small
    const auto o = test::makeObject(test::rotatedRect({5, 5}, 3, 3, 0));
    const auto r = searchGrasps(o);
    EXPECT_NE(r.status, GraspSearchStatus::Ok);
    EXPECT_FALSE(r.message.empty());
  }
  {  // a triangle: sharp corners, flat sides never opposite
    const auto o = test::makeObject({{0, 0}, {100, 0}, {50, 86.6}});
    const auto r = searchGrasps(o);
    EXPECT_EQ(r.status, GraspSearchStatus::NoCompatiblePair) << name(r.status);
  }
  {  // NaN coordinates must not crash
    ObjectDescription o = test::makeObject(test::rotatedRect({50, 50}, 40, 20, 0));
    o.contours[0].points[3].x = std::nan("");
    EXPECT_NO_THROW(searchGrasps(o));
  }
}

TEST(GraspParams, SpecsAreUniqueGroupedAndRoundTrip) {
  const auto specs = GraspParams::specs();
  ParameterSet set(specs);  // throws on a duplicate name
  for (const auto& s : specs) {
    EXPECT_EQ(s.group, "grasp") << s.name;
    EXPECT_FALSE(s.description.empty()) << s.name;
  }
  const GraspParams d = GraspParams::fromParameters(set);
  EXPECT_EQ(d.alpha_deg, 160);
  EXPECT_EQ(d.beta_deg, 10);
  EXPECT_EQ(d.gamma_px, 25);
  EXPECT_EQ(d.finger_width_px, 9);
  set.set("alpha_deg", 150.0);
  set.set("curvature_function", std::string("k_cosine"));
  set.set("region_accumulation", std::string("excess"));
  set.set("exhaustive_refinement", true);
  const GraspParams p = GraspParams::fromParameters(set);
  EXPECT_EQ(p.alpha_deg, 150);
  EXPECT_EQ(p.curvature_function, CurvatureFunction::KCosine);
  EXPECT_EQ(p.region_accumulation, RegionAccumulation::Excess);
  EXPECT_TRUE(p.exhaustive_refinement);
  EXPECT_THROW(set.set("alpha_deg", 200.0), ParameterError);
  set.set("min_opening_px", 500.0);
  set.set("max_opening_px", 100.0);
  EXPECT_THROW(GraspParams::fromParameters(set), ParameterError);
}

}  // namespace
}  // namespace gw

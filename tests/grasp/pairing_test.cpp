// Compatible region pairs (algorithm 5.1 step 2) on a region whose mean normal is
// far from its best point's normal: a "D" (flat side + half disc) with long arcs
// (region_bending_limit_deg = 80), so the arc region holding the point opposite the
// flat side's centre has a mean normal ~30 deg off. The thesis's test with the mean
// normals alone (pi +- 2 beta) rejected that pair and the search missed the
// exhaustive optimum; the test with the regions' normal spreads keeps it.
#include <gtest/gtest.h>

#include <cmath>

#include "grasp/grasp_search.hpp"
#include "grasp/quality_map.hpp"
#include "grasp/shape_objects.hpp"

namespace gw {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// Flat side x = 20 (y 20..220), half disc of radius 100 centred at (20, 120) on its right.
ObjectDescription dShape() {
  std::vector<cv::Point2d> poly;
  for (int deg = -90; deg <= 90; ++deg)
    poly.emplace_back(20 + 100 * std::cos(deg * kPi / 180), 120 + 100 * std::sin(deg * kPi / 180));
  return test::makeObject(poly);
}

struct DCase {
  double bending_limit_deg;
};
void PrintTo(const DCase& c, std::ostream* os) { *os << "bending limit " << c.bending_limit_deg << " deg"; }

class DShape : public ::testing::TestWithParam<DCase> {};

TEST_P(DShape, SearchFindsTheExhaustiveOptimumAcrossTheFlatSide) {
  SCOPED_TRACE(::testing::Message() << "bending limit " << GetParam().bending_limit_deg);
  const ObjectDescription obj = dShape();
  GraspParams prm;
  prm.region_bending_limit_deg = GetParam().bending_limit_deg;
  const PairOptimum opt = exhaustiveOptimum(PairEvaluator(obj, prm));
  ASSERT_TRUE(opt.found);
  // Known answer: the flat side's centre (20, 120) against the arc's apex (120, 120)
  // (normals exactly opposite, line through the centroid (62.4, 120)).
  const cv::Point2d a = obj.point(opt.p1), b = obj.point(opt.p2);
  const cv::Point2d flat = a.x < b.x ? a : b, apex = a.x < b.x ? b : a;
  EXPECT_NEAR(flat.x, 20, 1.0);
  EXPECT_NEAR(apex.x, 120, 1.0);
  EXPECT_NEAR(flat.y, 120, 3.0);
  EXPECT_NEAR(apex.y, 120, 3.0);

  const GraspSearchResult r = searchGrasps(obj, prm);
  ASSERT_EQ(r.status, GraspSearchStatus::Ok) << r.message;
  const Grasp& g = *r.selectedGrasp();
  EXPECT_NEAR(g.eval.quality, opt.eval.quality, 1e-12);  // the exact refinement: the optimum itself
  const cv::Point2d gf = g.p1_px.x < g.p2_px.x ? g.p1_px : g.p2_px,
                    ga = g.p1_px.x < g.p2_px.x ? g.p2_px : g.p1_px;
  EXPECT_NEAR(gf.y, 120, 4.0);
  EXPECT_NEAR(ga.x, 120, 1.0);
  EXPECT_NEAR(ga.y, 120, 4.0);
}

INSTANTIATE_TEST_SUITE_P(Limits, DShape, ::testing::Values(DCase{40}, DCase{80}, DCase{100}));

TEST(DShape, TheApexRegionsMeanNormalIsMoreThanTwoBetaOffYetItIsPaired) {
  const ObjectDescription obj = dShape();
  GraspParams prm;
  prm.region_bending_limit_deg = 80;
  const GraspSearchResult r = searchGrasps(obj, prm);
  const auto& pts = obj.contours[0].points;
  const int n = static_cast<int>(pts.size());
  auto regionAt = [&](cv::Point2d p) {
    for (std::size_t i = 0; i < r.regions.size(); ++i) {
      const GraspRegion& g = r.regions[i];
      for (int o = 0; o < g.count; ++o)
        if (std::hypot(pts[static_cast<std::size_t>((g.first + o) % n)].x - p.x,
                       pts[static_cast<std::size_t>((g.first + o) % n)].y - p.y) < 0.75)
          return static_cast<int>(i);
    }
    return -1;
  };
  const int flat = regionAt({20, 120}), apex = regionAt({120, 120});
  ASSERT_GE(flat, 0);
  ASSERT_GE(apex, 0);
  const double dev_deg = std::acos(-r.regions[static_cast<std::size_t>(flat)].normal.dot(
                             r.regions[static_cast<std::size_t>(apex)].normal)) *
                         180 / kPi;
  EXPECT_GT(dev_deg, 2 * prm.beta_deg) << "the case the mean-normal test alone rejects";
  bool paired = false;
  for (const CompatiblePair& p : r.pairs)
    paired = paired || (p.region1 == std::min(flat, apex) && p.region2 == std::max(flat, apex));
  EXPECT_TRUE(paired);
}

}  // namespace
}  // namespace gw

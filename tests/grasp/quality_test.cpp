// Extended global quality (grasp/grasp_quality.hpp): known answers of the
// gripper terms, the presets, and the choice on a long bar with a knob at
// one end (no tie-break towards a short grasp on a tip).
#include "grasp/grasp_quality.hpp"

#include <gtest/gtest.h>

#include <random>

#include "grasp/grasp_rectangle.hpp"
#include "grasp/grasp_search.hpp"
#include "shape_objects.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

/// A 300 x 30 bar (axis along u, centre (200, 150)).
ObjectDescription bar() { return test::makeObject(test::rotatedRect({200, 150}, 300, 30, 0)); }

TEST(GripperTerms, TorqueEndsRangeAndJawKnownAnswers) {
  const ObjectDescription o = bar();
  const QualityFrame f = qualityFrame(o);
  EXPECT_NEAR(f.major_hi_px - f.major_lo_px, 300, 1.0);
  // r_g^2 = (300^2 + 30^2) / 12.
  EXPECT_NEAR(f.gyration_radius_px, std::sqrt((300.0 * 300 + 30 * 30) / 12.0), 0.5);
  QualityTerms t;
  gripperTerms({200, 135}, {200, 165}, 20, 20, f, 10, 5, 100, t);  // across the middle
  EXPECT_NEAR(t.torque, 0, 1e-6);
  EXPECT_NEAR(t.ends, 0, 1e-3);
  EXPECT_NEAR(t.range, (30 + 10) / 100.0, 1e-9);
  EXPECT_EQ(t.jaw, 0);
  gripperTerms({350, 135}, {350, 165}, 4, 10, f, 10, 5, 100, t);  // across the right tip, jaw 1 overhangs
  EXPECT_NEAR(t.ends, 1, 1e-3);
  EXPECT_NEAR(t.torque, 150 / f.gyration_radius_px, 1e-3);
  EXPECT_NEAR(t.jaw, 0.5 * (1 - 4.0 / 10), 1e-9);
  // A gripper opening wider than the object is long: the range is the object's length (300).
  gripperTerms({200, 135}, {200, 165}, 20, 20, f, 10, 5, 10000, t);
  EXPECT_NEAR(t.range, (30 + 10) / (f.major_hi_px - f.major_lo_px), 1e-9);
  EXPECT_NEAR(t.range, 40.0 / 300, 0.002);
}

TEST(QualityPresets, ThesisIsTheLiteralRankingDefaultAddsTheGripperTerms) {
  const QualityWeights th = presetWeights(QualityPreset::Thesis), df = presetWeights(QualityPreset::Default);
  // Thesis 5.2.7 step 4: alpha, beta, gamma with equal weights, nothing else (the 0.25 opening
  // term the preset had before was the project's, not the thesis's).
  EXPECT_EQ(th.alpha * th.beta * th.gamma, 1);
  EXPECT_EQ(th.opening + th.torque + th.jaw + th.range + th.ends + th.gap, 0);
  // Mechanics re-ranks the best candidates of the default quality by simulated success.
  const QualityWeights me = presetWeights(QualityPreset::Mechanics);
  EXPECT_EQ(me.alpha * me.beta * me.gamma, 1);
  EXPECT_EQ(me.torque * me.jaw * me.range * me.ends * me.gap, 1);
  EXPECT_EQ(me.opening, 0);
  EXPECT_EQ(df.torque * df.jaw * df.range * df.ends * df.gap, 1);
  EXPECT_EQ(df.opening, 0);  // the struct's default too
  EXPECT_EQ(GraspParams{}.weights().opening, df.opening);
  QualityWeights custom;
  custom.ends = 7;
  EXPECT_EQ(presetWeights(QualityPreset::Custom, custom).ends, 7);
  ParameterSet set(GraspParams::specs());
  set.setFromText("quality_preset", "thesis");
  set.setFromText("quality_weight_ends", "3");  // ignored by a preset other than custom
  EXPECT_EQ(GraspParams::fromParameters(set).quality_weight_ends, 0);
  set.setFromText("quality_preset", "custom");
  EXPECT_EQ(GraspParams::fromParameters(set).quality_weight_ends, 3);
}

TEST(QualityPresets, DefaultPicksTheBarsMiddleNotItsTip) {
  const ObjectDescription o = bar();
  const GraspSearchResult r = GraspSearch(GraspParams{}).search(o);
  ASSERT_NE(r.selectedGrasp(), nullptr) << r.message;
  const Grasp& g = *r.selectedGrasp();
  const cv::Point2d mid = (g.p1_px + g.p2_px) * 0.5;
  EXPECT_NEAR(mid.x, 200, 40) << "grasp centre " << mid;
  EXPECT_NEAR(g.eval.opening_px, 30, 2);
  EXPECT_GT(g.eval.terms.alpha + g.eval.terms.beta + g.eval.terms.gamma, -1);  // terms are filled
  EXPECT_NEAR(g.eval.quality, g.eval.terms.total(GraspParams{}.weights()), 1e-9);
}

TEST(GraspRectangle, OpeningAddsTheClearanceWithinTheRange) {
  const GraspRectangle r = graspRectangle({10, 10}, {10, 40}, 5, 9, 0, 100);
  EXPECT_NEAR(r.opening_px, 40, 1e-12);
  EXPECT_NEAR(r.angle_deg, 90, 1e-12);
  EXPECT_EQ(r.center_px, cv::Point2d(10, 25));
  EXPECT_EQ(r.jaw_px, 9);
  EXPECT_NEAR(graspRectangle({0, 0}, {100, 0}, 5, 9, 0, 104).opening_px, 104, 1e-12);
}

}  // namespace
}  // namespace gw

namespace gw {
namespace {

TEST(GripperTerms, FlatRunFitsCountBothSidesAndWrap) {
  // 10 points: flat except index 4; the run 5..3 wraps around the start.
  std::vector<double> curv(10, 180.0);
  curv[4] = 100;
  const std::vector<double> fit = flatRunFits(curv, 160, 2.0);
  EXPECT_DOUBLE_EQ(fit[4], (2 * 9 + 1) * 2.0);  // the point itself is not checked, only its neighbours
  EXPECT_DOUBLE_EQ(fit[5], (2 * 0 + 1) * 2.0);  // its left neighbour (4) is not flat
  EXPECT_DOUBLE_EQ(fit[9], (2 * 4 + 1) * 2.0);  // 4 flat on the left (5..8), 4 on the right (0..3)
  EXPECT_DOUBLE_EQ(fit[0], (2 * 3 + 1) * 2.0);  // right: 1, 2, 3 -> 3
}

/// The flat run on each side of point i counted point by point around the contour (oracle).
double fitByCounting(const std::vector<double>& curv, double alpha_deg, double spacing, int i) {
  const int n = static_cast<int>(curv.size());
  auto run = [&](int step) {
    int c = 0;
    while (c < n && curv[static_cast<std::size_t>(((i + step * (c + 1)) % n + n) % n)] >= alpha_deg) ++c;
    return c;
  };
  return (2.0 * std::min(run(-1), run(1)) + 1.0) * spacing;
}

TEST(GripperTerms, FlatRunFitsEqualCountingOnRandomContours) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 40);
    const double p_flat = trial % 10 == 0 ? 1.0 : trial % 10 == 1 ? 0.0 : 0.8;
    std::bernoulli_distribution flat(p_flat);
    std::vector<double> curv(static_cast<std::size_t>(n));
    for (double& a : curv) a = flat(rng) ? 170.0 : 120.0;
    const std::vector<double> fit = flatRunFits(curv, 160, 1.5);
    ASSERT_EQ(fit.size(), curv.size());
    for (int i = 0; i < n; ++i)
      ASSERT_DOUBLE_EQ(fit[static_cast<std::size_t>(i)], fitByCounting(curv, 160, 1.5, i))
          << "n " << n << " i " << i;
  }
}

TEST(GripperTerms, FlatRunFitsOfARunEqualTheContoursFits) {
  std::mt19937_64 rng(11);
  int runs = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 40);
    std::bernoulli_distribution flat(trial % 10 == 0 ? 1.0 : 0.7);
    std::vector<double> curv(static_cast<std::size_t>(n));
    for (double& a : curv) a = flat(rng) ? 170.0 : 120.0;
    const std::vector<double> fit = flatRunFits(curv, 160, 1.5);
    // Every stretch of flat points (a part of a maximal run, possibly across index 0).
    const int first = static_cast<int>(rng() % static_cast<unsigned>(n));
    int count = 0;
    while (count < n && curv[static_cast<std::size_t>((first + count) % n)] >= 160) ++count;
    if (count == 0) continue;
    const int skip = static_cast<int>(rng() % static_cast<unsigned>(count));  // start inside the run
    const int len = 1 + static_cast<int>(rng() % static_cast<unsigned>(count - skip));
    std::vector<double> out(static_cast<std::size_t>(len));
    flatRunFitsOfRun(curv, 160, 1.5, first + skip, len, out.data());
    for (int o = 0; o < len; ++o)
      ASSERT_EQ(out[static_cast<std::size_t>(o)], fit[static_cast<std::size_t>((first + skip + o) % n)])
          << "n " << n << " first " << first + skip << " o " << o;
    ++runs;
  }
  EXPECT_GT(runs, 100);
}

}  // namespace
}  // namespace gw

namespace gw {
namespace {

/// Axis-aligned box [u0, u1] x [v0, v1] as a polygon.
std::vector<cv::Point2d> box(double u0, double v0, double u1, double v1) {
  return {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
}

TEST(GapFraction, KnownAnswersOnASquareRing) {
  // Outer 200 x 200 around (200, 200), hole 100 x 100: the rim is 50 px wide.
  const ObjectDescription ring = test::makeObject(box(100, 100, 300, 300), {box(150, 150, 250, 250)});
  const auto& c = ring.contours;
  EXPECT_NEAR(gapFraction({100, 200}, {300, 200}, c, true), 0.5, 1e-9);   // squeeze across the hole
  EXPECT_NEAR(gapFraction({100, 200}, {150, 200}, c, true), 0.0, 1e-9);   // squeeze across the rim
  EXPECT_NEAR(gapFraction({150, 200}, {250, 200}, c, false), 0.0, 1e-9);  // expansion inside the hole
  EXPECT_NEAR(gapFraction({100, 200}, {300, 200}, c, false), 0.5, 1e-9);  // "expansion" over the rims
  EXPECT_NEAR(gapFraction({120, 120}, {280, 280}, c, true), 100.0 / 160.0, 1e-9);  // diagonal, hole 150-250
  EXPECT_EQ(gapFraction({100, 200}, {100, 200}, c, true), 0.0);                    // degenerate segment
}

TEST(GapFraction, TheIndexGivesTheReferenceValueOnRandomSegmentsOfAStarWithHoles) {
  // 24-point star (radii 60-140) around (300, 300) with two square holes; 2000 seeded segments.
  std::vector<cv::Point2d> star;
  cv::RNG rng(7);
  for (int i = 0; i < 24; ++i) {
    const double a = i * CV_PI / 12, r = i % 2 ? 60 + rng.uniform(0.0, 20.0) : 120 + rng.uniform(0.0, 20.0);
    star.push_back({300 + r * std::cos(a), 300 + r * std::sin(a)});
  }
  const ObjectDescription o = test::makeObject(star, {box(270, 270, 300, 300), box(310, 300, 330, 340)});
  const GapIndex index = gapIndex(o.contours);
  EXPECT_GT(index.chunks.size(), 4u);
  int with_gap = 0;
  for (int k = 0; k < 2000; ++k) {
    const cv::Point2d p1(rng.uniform(150.0, 450.0), rng.uniform(150.0, 450.0)),
        p2(rng.uniform(150.0, 450.0), rng.uniform(150.0, 450.0));
    const bool squeezing = k % 2 == 0;
    const double ref = gapFraction(p1, p2, o.contours, squeezing);
    SCOPED_TRACE(testing::Message() << p1 << " " << p2 << " squeezing " << squeezing);
    EXPECT_NEAR(gapFraction(p1, p2, index, squeezing), ref, 1e-12);
    with_gap += ref > 0.05 && ref < 0.95;
  }
  EXPECT_GT(with_gap, 500);  // the sweep meets mixed segments, not only all-in or all-out ones
}

/// A ladder 400 x 140 (u from 100 to 500): rails 20 px thick, 4 rungs 20 px wide, the centroid
/// (300, 200) in the middle hole -- the shape of the Jacquard ladder views.
ObjectDescription ladder() {
  return test::makeObject(box(100, 130, 500, 270),
                          {box(120, 150, 230, 250), box(250, 150, 350, 250), box(370, 150, 480, 250)});
}

/// The best stable squeezing grasp (what a gripper that only closes, e.g. Jacquard's, can do).
const Grasp* bestSqueeze(const GraspSearchResult& r) {
  for (const Grasp& g : r.grasps)
    if (g.type == GraspType::Squeezing && g.eval.stable()) return &g;
  return nullptr;
}

TEST(QualityPresets, DefaultSqueezesOneRailOfALadderNotItsWholeWidthOverAHole) {
  const ObjectDescription o = ladder();
  const GraspSearchResult r = GraspSearch(GraspParams{}).search(o);
  const Grasp* g = bestSqueeze(r);
  ASSERT_NE(g, nullptr) << r.message;
  EXPECT_NEAR(g->eval.opening_px, 20, 2) << g->p1_px << " " << g->p2_px;
  EXPECT_NEAR(g->eval.terms.gap, 0, 1e-9);
  EXPECT_NEAR(g->eval.quality, g->eval.terms.total(GraspParams{}.weights()), 1e-9);
  // An expansion grasp inside the middle hole closes over nothing: no gap either.
  ASSERT_NE(r.selectedGrasp(), nullptr);
  if (r.selectedGrasp()->type == GraspType::Expansion)
    EXPECT_NEAR(r.selectedGrasp()->eval.terms.gap, 0, 1e-9);
  // Without the term, the squeeze across the whole width (over the middle hole) wins:
  // its centre is the centroid, and a share 100 / 140 of its closing segment is a gap.
  GraspParams no_gap;
  no_gap.quality_weight_gap = 0;
  const GraspSearchResult rw = GraspSearch(no_gap).search(o);
  const Grasp* w = bestSqueeze(rw);
  ASSERT_NE(w, nullptr);
  EXPECT_NEAR(w->eval.opening_px, 140, 2);
  EXPECT_EQ(w->eval.terms.gap, 0);  // not computed at weight 0
  EXPECT_NEAR(gapFraction(w->p1_px, w->p2_px, o.contours, true), 100.0 / 140, 0.01);
}

}  // namespace
}  // namespace gw

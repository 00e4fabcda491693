// Quality map and pair inspection (grasp/quality_map.hpp, grasp/pair_inspection.hpp):
// known optimum on a rectangle, the exhaustive optimum against an independent
// brute force over evaluateGrasp(), the map's evaluation against the search's
// figures for every searched candidate, labels, blocks and the inspection's terms.
#include <gtest/gtest.h>

#include <cmath>

#include "grasp/pair_inspection.hpp"
#include "grasp/quality_map.hpp"
#include "grasp/quality_map_drawing.hpp"
#include "grasp/shape_objects.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

struct ShapeCase {
  std::string name;
  std::vector<cv::Point2d> outer;
  std::vector<std::vector<cv::Point2d>> holes;
  double spacing_px = 2.0;
};

std::vector<cv::Point2d> rect(double x0, double y0, double w, double h) {
  return {{x0, y0}, {x0 + w, y0}, {x0 + w, y0 + h}, {x0, y0 + h}};
}

std::vector<ShapeCase> shapes() {
  return {
      {"rectangle_120x40", rect(20, 20, 120, 40), {}, 2.0},
      {"square_60", rect(10, 10, 60, 60), {}, 2.0},
      {"l_shape", {{0, 0}, {100, 0}, {100, 30}, {30, 30}, {30, 90}, {0, 90}}, {}, 2.0},
      {"ellipse_like", test::circlePolygon({80, 60}, 40, 48), {}, 2.0},
      {"frame_with_hole", rect(0, 0, 100, 80), {rect(30, 25, 40, 30)}, 2.0},
      {"trapezoid", {{0, 0}, {90, 0}, {70, 50}, {20, 50}}, {}, 2.0},
  };
}

class QualityMapShapes : public ::testing::TestWithParam<ShapeCase> {};

/// True when point i of contour c lies on a flat run (alpha >= alpha_deg) shorter than
/// min_region_length_px: walks the contour both ways with evaluateGrasp()'s alpha.
bool onShortFlatRun(const ObjectDescription& obj, int c, int i, const GraspParams& prm) {
  const auto& pts = obj.contours[static_cast<std::size_t>(c)].points;
  const int n = static_cast<int>(pts.size());
  auto alpha = [&](int j) {
    j = ((j % n) + n) % n;
    return evaluateGrasp(obj, {c, j}, {c, (j + n / 2) % n}, prm).alpha1_deg;
  };
  if (alpha(i) < prm.alpha_deg) return false;
  int count = 1;
  for (int d = 1; d < n && alpha(i + d) >= prm.alpha_deg; ++d) ++count;
  for (int d = 1; d < n && count < n && alpha(i - d) >= prm.alpha_deg; ++d) ++count;
  return count * meanPointSpacing(pts) < prm.min_region_length_px;
}

/// Independent brute force: every admissible pair through the public per-pair
/// evaluateGrasp() (curvature and normals computed point by point).
double bruteForceOptimum(const ObjectDescription& obj, const GraspParams& prm, bool* found,
                         std::size_t* admissible = nullptr) {
  *found = false;
  double best = 1e300;
  std::vector<LocationCoord> pts;
  for (std::size_t c = 0; c < obj.contours.size(); ++c)
    for (std::size_t i = 0; i < obj.contours[c].points.size(); ++i)
      if (!onShortFlatRun(obj, static_cast<int>(c), static_cast<int>(i), prm))
        pts.push_back({static_cast<int>(c), static_cast<int>(i)});
  if (admissible) *admissible = pts.size();
  for (std::size_t a = 0; a < pts.size(); ++a)
    for (std::size_t b = a + 1; b < pts.size(); ++b) {
      const GraspEvaluation e = evaluateGrasp(obj, pts[a], pts[b], prm);
      if (e.stable() && e.quality < best) best = e.quality, *found = true;
    }
  return best;
}

TEST_P(QualityMapShapes, ExhaustiveOptimumEqualsIndependentBruteForce) {
  const ShapeCase& sc = GetParam();
  SCOPED_TRACE(sc.name);
  const ObjectDescription obj = test::makeObject(sc.outer, sc.holes, sc.spacing_px);
  const GraspParams prm;
  bool found = false;
  std::size_t n = 0;
  const double brute = bruteForceOptimum(obj, prm, &found, &n);
  long long pairs = 0;
  const PairOptimum opt = exhaustiveOptimum(PairEvaluator(obj, prm), &pairs);
  ASSERT_EQ(opt.found, found);
  EXPECT_EQ(pairs, static_cast<long long>(n * (n - 1) / 2));
  if (found) {
    EXPECT_NEAR(opt.eval.quality, brute, 1e-9);
    EXPECT_TRUE(opt.eval.stable());
    EXPECT_NEAR(evaluateGrasp(obj, opt.p1, opt.p2, prm).quality, opt.eval.quality, 1e-9);
  }
}

TEST_P(QualityMapShapes, MapEvaluationEqualsTheSearchForEverySearchedCandidate) {
  const ShapeCase& sc = GetParam();
  SCOPED_TRACE(sc.name);
  const ObjectDescription obj = test::makeObject(sc.outer, sc.holes, sc.spacing_px);
  const GraspParams prm;
  const QualityMap map = computeQualityMap(obj, prm);
  ASSERT_FALSE(map.search.grasps.empty());
  const PairEvaluator ev(obj, prm);
  for (const Grasp& g : map.search.grasps) {
    const GraspEvaluation e = ev.evaluate(g.p1_loc, g.p2_loc);
    EXPECT_DOUBLE_EQ(e.quality, g.eval.quality);
    EXPECT_EQ(e.failed_count, g.eval.failed_count);
    EXPECT_DOUBLE_EQ(e.gamma_px, g.eval.gamma_px);
    EXPECT_DOUBLE_EQ(e.alpha1_deg, g.eval.alpha1_deg);
    EXPECT_DOUBLE_EQ(e.beta2_deg, g.eval.beta2_deg);
    // and the per-point evaluation of teaching mode agrees
    EXPECT_NEAR(evaluateGrasp(obj, g.p1_loc, g.p2_loc, prm).quality, g.eval.quality, 1e-9);
  }
  if (const Grasp* s = map.search.selectedGrasp()) {
    ASSERT_TRUE(map.optimum.found);  // the search's choice is an admissible stable pair
    EXPECT_LE(map.optimum.eval.quality, s->eval.quality + 1e-12);
    EXPECT_GE(map.qualityRatio(), 1.0 - 1e-12);
    // the exact refinement: the search's choice is the optimum itself
    EXPECT_TRUE(map.searchFindsOptimum()) << s->eval.quality << " vs optimum " << map.optimum.eval.quality
                                          << ": " << name(diagnoseSearchMiss(map, obj).cause);
  }
}

TEST_P(QualityMapShapes, CellsAreSymmetricAndLabelledByTheFirstFailedCriterion) {
  const ShapeCase& sc = GetParam();
  SCOPED_TRACE(sc.name);
  const ObjectDescription obj = test::makeObject(sc.outer, sc.holes, sc.spacing_px);
  GraspParams prm;
  QualityMapOptions mo;
  mo.max_samples = 40;
  mo.exhaustive = false;
  const QualityMap map = computeQualityMap(obj, prm, mo);
  const int n = static_cast<int>(map.samples.size());
  ASSERT_LE(n, 40 + static_cast<int>(obj.contours.size()));
  EXPECT_EQ(map.blocks.size(), obj.contours.size());
  for (int r = 0; r < n; ++r) {
    EXPECT_EQ(map.label(r, r), static_cast<int>(PairLabel::SamePoint));
    EXPECT_EQ(map.sampleIndex(map.samples[static_cast<std::size_t>(r)]), r);
    for (int c = r + 1; c < n; c += 3) {
      const GraspEvaluation e = evaluateGrasp(obj, map.samples[static_cast<std::size_t>(r)],
                                              map.samples[static_cast<std::size_t>(c)], prm);
      EXPECT_FLOAT_EQ(map.quality(r, c), static_cast<float>(e.quality));
      EXPECT_EQ(map.quality(r, c), map.quality(c, r));
      EXPECT_EQ(map.label(r, c), map.label(c, r));
      const CriterionCheck* first = nullptr;
      for (const auto& k : e.checks)
        if (k.failed && !first) first = &k;
      EXPECT_EQ(map.label(r, c), first ? static_cast<int>(first->criterion) + 1 : 0);
    }
  }
  const cv::Mat img = renderQualityMap(map, 3);
  EXPECT_EQ(img.rows, 3 * n);
  EXPECT_EQ(img.type(), CV_8UC3);
}

INSTANTIATE_TEST_SUITE_P(Shapes, QualityMapShapes, ::testing::ValuesIn(shapes()),
                         [](const auto& info) { return test::testName(info.param.name); });

TEST(QualityMap, RectangleOptimumIsAcrossTheShortSideAtTheCentre) {
  // 120 x 40 px rectangle at (20, 20): the best grasp squeezes the two long
  // sides through the centroid (80, 40): p = (80, 20) and (80, 60), opening 40.
  const ObjectDescription obj = test::makeObject(rect(20, 20, 120, 40), {}, 1.0);
  const QualityMap map = computeQualityMap(obj, GraspParams{});
  ASSERT_TRUE(map.optimum.found);
  const cv::Point2d a = obj.point(map.optimum.p1), b = obj.point(map.optimum.p2);
  EXPECT_NEAR(a.x, 80, 0.5);
  EXPECT_NEAR(b.x, 80, 0.5);
  EXPECT_NEAR(std::min(a.y, b.y), 20, 1e-9);
  EXPECT_NEAR(std::max(a.y, b.y), 60, 1e-9);
  EXPECT_NEAR(map.optimum.eval.gamma_px, 0, 0.5);
  EXPECT_EQ(map.optimum.eval.type, GraspType::Squeezing);
  EXPECT_EQ(map.step, 2);  // 320 contour points, at most 300 samples
}

TEST(QualityMap, HolesAreExtraBlocksUnlessUseHolesIsOff) {
  const ObjectDescription obj = test::makeObject(rect(0, 0, 100, 80), {rect(30, 25, 40, 30)}, 2.0);
  GraspParams prm;
  QualityMapOptions mo;
  mo.exhaustive = false;
  mo.with_search = false;
  const QualityMap with = computeQualityMap(obj, prm, mo);
  ASSERT_EQ(with.blocks.size(), 2u);
  EXPECT_EQ(with.blocks[1].contour, 1);
  EXPECT_EQ(with.blocks[1].first_sample, with.blocks[0].samples);
  prm.use_holes = false;
  const QualityMap without = computeQualityMap(obj, prm, mo);
  ASSERT_EQ(without.blocks.size(), 1u);
  EXPECT_EQ(without.sampleIndex({1, 0}), -1);
}

TEST(PairInspection, NumbersAreTheCoreEvaluationsAndTermsSumToTheQuality) {
  const ObjectDescription obj = test::makeObject(rect(20, 20, 120, 40), {}, 1.0);
  GraspParams prm;
  prm.quality_weight_opening = 0.5;
  const LocationCoord a = nearestContourPoint(obj, {70, 19}), b = nearestContourPoint(obj, {95, 61});
  ASSERT_EQ(obj.point(a), cv::Point2d(70, 20));
  const PairInspection in = inspectPair(obj, a, b, prm);
  const GraspEvaluation e = evaluateGrasp(obj, a, b, prm);
  EXPECT_DOUBLE_EQ(in.eval.quality, e.quality);
  EXPECT_DOUBLE_EQ(in.eval.beta1_deg, e.beta1_deg);
  double sum = 0;
  for (const auto& t : in.terms) sum += t.contribution;
  EXPECT_NEAR(sum, e.quality, 1e-9);
  ASSERT_EQ(in.terms.size(), 9u);  // alpha, beta, gamma, opening and the gripper terms (grasp_quality.hpp)
  EXPECT_EQ(in.terms[4].name, "torque");
  EXPECT_NEAR(in.terms[4].term, e.terms.torque, 1e-12);
  EXPECT_NEAR(in.terms[2].term, e.gamma_px / prm.gamma_px, 1e-12);
  EXPECT_DOUBLE_EQ(in.terms[3].weight, 0.5);
  // gamma = distance from the centroid to the foot of the perpendicular
  EXPECT_NEAR(cv::norm(in.gamma_foot_px - in.centroid_px), e.gamma_px, 1e-9);
  // k-neighbourhood: p_{i-k}, p_{i+k} k points (1 px each) away along the flat side
  EXPECT_NEAR(cv::norm(in.p1.before_px - in.p1.p_px), in.p1.k, 1e-9);
  EXPECT_NEAR(in.p1.alpha_deg, 180, 1e-9);
  // 25 px sideways over a 40 px opening: beta fails first
  ASSERT_NE(in.firstFailed(), nullptr);
  EXPECT_EQ(in.firstFailed()->criterion, Criterion::Beta1);
}

}  // namespace
}  // namespace gw

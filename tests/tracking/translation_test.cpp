// Known-transform tests of the grasp translators (thesis 5.3): a shape moved by
// a seeded random similarity (moments) or plane-induced homography must carry
// its grasp to the transformed points.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "support/test_support.hpp"
#include "tracking/contour_geometry.hpp"
#include "tracking/homography_translator.hpp"
#include "tracking/moments_translator.hpp"
#include "tracking_fixtures.hpp"

namespace gw {
namespace {

struct Errors {
  std::vector<double> px;
  int failures = 0;
};

/// Error of a translation: distance of each translated point to the transformed reference point.
void record(const TranslationResult& r, const cv::Matx33d& t, const GraspPoints& g, Errors& e) {
  if (!r.ok) {
    ++e.failures;
    return;
  }
  e.px.push_back(cv::norm(r.grasp.points.p1_px - test::apply(t, g.p1_px)));
  e.px.push_back(cv::norm(r.grasp.points.p2_px - test::apply(t, g.p2_px)));
}

class ExactShapes : public ::testing::TestWithParam<int> {};

TEST_P(ExactShapes, MomentsCarryTheGraspUnderSimilarityExactly) {
  const auto shape = test::syntheticShapes()[static_cast<std::size_t>(GetParam())];
  const auto ref = test::describePolygon(shape);
  std::mt19937 rng(1000 + GetParam());
  MomentsTranslator tr;
  for (int i = 0; i < 10; ++i) {
    SCOPED_TRACE(i);
    const auto t = test::randomSimilarity(rng, {320, 240});
    const auto tgt = test::describePolygon(test::apply(t, shape));
    const auto g = test::graspAcross(ref, 20.0 * i, 5);
    const auto r = tr.translate(g, ref, tgt);
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_LT(cv::norm(r.grasp.points.p1_px - test::apply(t, g.p1_px)), 1e-6);
    EXPECT_LT(cv::norm(r.grasp.points.p2_px - test::apply(t, g.p2_px)), 1e-6);
    EXPECT_LT(r.grasp.snap1_px, 1e-6);
  }
}

TEST_P(ExactShapes, HomographyCarriesTheGraspUnderPerspective) {
  const auto shape = test::syntheticShapes()[static_cast<std::size_t>(GetParam())];
  const auto ref = test::describePolygon(test::apply(cv::Matx33d(1, 0, 320, 0, 1, 240, 0, 0, 1), shape));
  std::mt19937 rng(2000 + GetParam());
  HomographyTranslator tr;
  Errors e;
  for (int i = 0; i < 10; ++i) {
    const auto t = test::randomPerspective(rng, {0, 0}, 30) * cv::Matx33d(1, 0, -320, 0, 1, -240, 0, 0, 1);
    const auto t2 = cv::Matx33d(1, 0, 320, 0, 1, 240, 0, 0, 1) * t;
    const auto tgt = test::describePolygon(test::apply(t2, ref.external().points));
    const auto g = test::graspAcross(ref, 20.0 * i, 5);
    const auto r = tr.translate(g, ref, tgt);
    if (!r.ok) std::cout << "  " << r.message << "\n";
    record(r, t2, g, e);
  }
  RecordProperty("median_px", std::to_string(test::median(e.px)));
  std::cout << "shape " << GetParam() << ": homography median " << test::median(e.px) << " px, p95 "
            << test::percentile(e.px, 0.95) << " px, failures " << e.failures << "/10\n";
  EXPECT_LE(e.failures, 1);
  EXPECT_LT(test::median(e.px), 2.0);
  // The smooth blob (shape 4): its curvature peaks are not projective invariant, so a
  // few correspondences drift (measured: median 0.47 px, p95 7.4 px); the polygons 0.4-1.2 px.
  EXPECT_LT(test::percentile(e.px, 0.95), GetParam() == 4 ? 10.0 : 2.0);
}

INSTANTIATE_TEST_SUITE_P(Shapes, ExactShapes, ::testing::Range(0, 5));

TEST(MomentsTranslator, RasterizedSimilarityUnderOnePixelMedian) {
  std::mt19937 rng(7);
  MomentsTranslator tr;
  Errors e;
  for (const auto& shape : test::syntheticShapes()) {
    const auto t0 = cv::Matx33d(1, 0, 320, 0, 1, 240, 0, 0, 1);
    const auto ref = test::describeMask(test::drawPolygon({640, 480}, test::apply(t0, shape)));
    for (int i = 0; i < 6; ++i) {
      const auto t = test::randomSimilarity(rng, {320, 240}) * cv::Matx33d(1, 0, -320, 0, 1, -240, 0, 0, 1);
      const auto tgt = test::describeMask(test::drawPolygon({640, 480}, test::apply(t * t0, shape)));
      const auto g = test::graspAcross(ref, 30.0 * i, 3);
      record(tr.translate(g, ref, tgt), t, g, e);
    }
  }
  std::cout << "moments rasterized similarity: median " << test::median(e.px) << " px, p95 "
            << test::percentile(e.px, 0.95) << " px, failures " << e.failures << "\n";
  EXPECT_EQ(e.failures, 0);
  EXPECT_LT(test::median(e.px), 1.0);
  EXPECT_LT(test::percentile(e.px, 0.95), 8.0);
}

TEST(MomentsTranslator, IsotropicShapeFailsClearly) {
  const auto sq = test::describePolygon({{0, 0}, {100, 0}, {100, 100}, {0, 100}});
  const auto g = test::graspAcross(sq, 0);
  const auto r = MomentsTranslator().translate(g, sq, sq);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, TranslationFailure::IsotropicShape);
  EXPECT_NE(r.message.find("isotropic"), std::string::npos) << r.message;
}

TEST(MomentsTranslator, EmptyTargetFailsClearly) {
  const auto ref = test::describePolygon(test::syntheticShapes()[0]);
  const auto r = MomentsTranslator().translate(test::graspAcross(ref, 0), ref, ObjectDescription{});
  EXPECT_EQ(r.reason, TranslationFailure::EmptyContour);
}

TEST(MomentsTranslator, LineMissingTheContourFailsClearly) {
  const auto ref = test::describePolygon(test::syntheticShapes()[1]);
  GraspPoints g;  // a "grasp" far outside the object
  g.p1_px = ref.moments.centroid_px + cv::Point2d(500, 500);
  g.p2_px = ref.moments.centroid_px + cv::Point2d(510, 500);
  const auto r = MomentsTranslator().translate(g, ref, ref);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, TranslationFailure::GraspLineMissesContour);
  EXPECT_NE(r.message.find("fewer than twice"), std::string::npos) << r.message;
}

TEST(MomentsTranslator, SymmetricShapeOffersBothAxisDirections) {
  const auto shape = test::rotatedRect({0, 0}, 160, 60, 0);
  const auto ref = test::describePolygon(shape);
  const auto tgt = test::describePolygon(test::apply(cv::Matx33d(0, -1, 300, 1, 0, 200, 0, 0, 1), shape));
  const auto r = MomentsTranslator().translate(test::graspAcross(ref, 90, 0), ref, tgt);
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.diagnostics.axis_ambiguous);
  EXPECT_EQ(r.alternatives.size(), 1u);
}

TEST(HomographyTranslator, CircleHasTooFewCorrespondences) {
  std::vector<cv::Point2d> c;
  for (int i = 0; i < 400; ++i)
    c.emplace_back(100 * std::cos(i * CV_PI / 200), 100 * std::sin(i * CV_PI / 200));
  const auto d = test::describePolygon(c);
  const auto r = HomographyTranslator().translate(test::graspAcross(d, 0), d, d);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.reason, TranslationFailure::TooFewCorrespondences);
  EXPECT_NE(r.message.find("curvature peaks"), std::string::npos) << r.message;
}

TEST(HomographyTranslator, UnrelatedShapeIsRejectedNotTranslated) {
  const auto shapes = test::syntheticShapes();
  const auto ref = test::describePolygon(shapes[0]);
  std::vector<cv::Point2d> star;
  for (int i = 0; i < 10; ++i) {
    const double r = i % 2 ? 40 : 100, a = i * CV_PI / 5;
    star.emplace_back(r * std::cos(a), r * std::sin(a));
  }
  const auto tgt = test::describePolygon(star);
  const auto r = HomographyTranslator().translate(test::graspAcross(ref, 0), ref, tgt);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(r.reason == TranslationFailure::DegenerateHomography ||
              r.reason == TranslationFailure::InconsistentCorrespondences)
      << r.message;
}

TEST(HomographyTranslator, MoreCorrespondencesWithRansac) {
  const auto shape = test::syntheticShapes()[3];
  const auto ref = test::describePolygon(shape);
  std::mt19937 rng(5);
  HomographyTranslatorParams p;
  p.matching.count = 8;
  p.ransac = true;
  HomographyTranslator tr(p);
  Errors e;
  for (int i = 0; i < 8; ++i) {
    const auto t = test::randomPerspective(rng, {0, 0}, 25);
    const auto tgt = test::describePolygon(test::apply(t, ref.external().points));
    const auto g = test::graspAcross(ref, 25.0 * i, 4);
    const auto r = tr.translate(g, ref, tgt);
    record(r, t, g, e);
    if (r.ok) EXPECT_GE(r.diagnostics.inliers, 4);
  }
  std::cout << "homography 8 points + RANSAC: median " << test::median(e.px) << " px\n";
  EXPECT_LE(e.failures, 1);
  EXPECT_LT(test::median(e.px), 2.0);
}

}  // namespace
}  // namespace gw

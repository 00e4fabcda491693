// Grasp search on images through the primary perception (drawn by the test):
// shapes touching the border (never a finger on the image frame), no object,
// non-bimodal images.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <opencv2/imgproc.hpp>

#include "common/image_file.hpp"
#include "grasp/grasp_search.hpp"
#include "perception/perception.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

void expectSane(const cv::Mat& img, const GraspSearchResult& r) {
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(r.selected >= 0, r.status == GraspSearchStatus::Ok);
  for (const auto& g : r.grasps) {
    EXPECT_TRUE(std::isfinite(g.eval.quality));
    for (const auto& p : {g.p1_px, g.p2_px}) {
      EXPECT_GE(p.x, -1.0);
      EXPECT_GE(p.y, -1.0);
      EXPECT_LE(p.x, img.cols);
      EXPECT_LE(p.y, img.rows);
    }
  }
}

TEST(ImageSearch, RectangleImageGivesTheShortSideGrasp) {
  const cv::Mat1b img = test::drawPolygon({640, 480}, test::rotatedRect({320, 240}, 220, 90, 35), 30, 210);
  const auto per = perceive(img);
  ASSERT_NE(per.selectedObject(), nullptr);
  const auto r = searchSelected(per, GraspParams{});
  expectSane(img, r);
  ASSERT_EQ(r.status, GraspSearchStatus::Ok) << r.message;
  const Grasp& g = *r.selectedGrasp();
  EXPECT_EQ(g.type, GraspType::Squeezing);
  EXPECT_NEAR(g.eval.opening_px, 90, 3.0);
  EXPECT_LT(g.eval.gamma_px, 3.0);
  EXPECT_LT(std::abs(g.eval.beta1_deg), 4.0);
}

/// No grasp point on the image frame: where the border cuts an object it is not an edge.
void expectNoPointOnTheBorder(const cv::Mat& img, const GraspSearchResult& r) {
  for (const auto& g : r.grasps)
    for (const auto& p : {g.p1_px, g.p2_px}) {
      EXPECT_GT(std::min(p.x, p.y), 1.0) << p;
      EXPECT_LT(p.x, img.cols - 2.0) << p;
      EXPECT_LT(p.y, img.rows - 2.0) << p;
    }
}

/// What a shape touching the image border must give.
struct BorderCase {
  const char* what;
  std::vector<cv::Point2d> poly;
  GraspSearchStatus status;
  double opening_px;    ///< of the selected grasp (when Ok)
  double v1_px, v2_px;  ///< image rows of the two grasp points, smaller first (NaN: not checked)
};

TEST(ImageSearch, ShapesTouchingTheBorder) {
  const double any = std::nan("");
  const std::vector<BorderCase> cases = {
      // The visible part keeps both long sides (60 px apart): the grasp goes across them.
      {"cut by the left border", test::rotatedRect({20, 120}, 160, 60, 10), GraspSearchStatus::Ok, 60, any,
       any},
      // A band crossing the whole image: the grasp across it, at its two horizontal sides.
      {"spanning the image", test::rotatedRect({160, 120}, 400, 50, 0), GraspSearchStatus::Ok, 50, 95, 145},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    const cv::Mat1b img = test::drawPolygon({320, 240}, c.poly, 255, 0);
    const auto per = perceive(img);
    ASSERT_NE(per.selectedObject(), nullptr) << per.message;
    EXPECT_TRUE(per.selectedObject()->external().touches_border);
    const auto r = searchSelected(per, GraspParams{});
    expectSane(img, r);
    expectNoPointOnTheBorder(img, r);
    ASSERT_EQ(r.status, c.status) << r.message;
    const Grasp& g = *r.selectedGrasp();
    EXPECT_TRUE(g.eval.stable()) << g.eval.reasons();
    EXPECT_EQ(g.type, GraspType::Squeezing);
    EXPECT_NEAR(g.eval.opening_px, c.opening_px, 3.0);
    EXPECT_LT(std::abs(g.eval.beta1_deg), 5.0);
    EXPECT_LT(std::abs(g.eval.beta2_deg), 5.0);
    if (!std::isnan(c.v1_px)) {
      EXPECT_NEAR(std::min(g.p1_px.y, g.p2_px.y), c.v1_px, 2.0);
      EXPECT_NEAR(std::max(g.p1_px.y, g.p2_px.y), c.v2_px, 2.0);
    }
  }
  // A corner of a square (30 deg) cut by two borders: the visible part,
  // (0,0) (69.3,0) (22,82) (0,69.3), has no pair of sides within the 10 deg
  // friction cone of each other, so there is no stable grasp.
  const cv::Mat1b corner = test::drawPolygon({320, 240}, test::rotatedRect({0, 0}, 120, 120, 30), 255, 0);
  const auto per = perceive(corner);
  ASSERT_NE(per.selectedObject(), nullptr) << per.message;
  EXPECT_TRUE(per.selectedObject()->external().touches_border);
  const auto r = searchSelected(per, GraspParams{});
  expectSane(corner, r);
  expectNoPointOnTheBorder(corner, r);
  EXPECT_EQ(r.status, GraspSearchStatus::NoCompatiblePair) << r.message;
  // A uniform image (the polygon covers it all) has no object.
  const cv::Mat1b whole = test::drawPolygon({320, 240}, {{-5, -5}, {330, -5}, {330, 250}, {-5, 250}}, 255, 0);
  EXPECT_EQ(searchSelected(perceive(whole), GraspParams{}).status, GraspSearchStatus::NoObject);
}

TEST(ImageSearch, NoObjectAndEmptyImage) {
  for (const cv::Mat& img : {cv::Mat(cv::Mat1b(120, 160, static_cast<uchar>(0))),
                             cv::Mat(cv::Mat1b(120, 160, static_cast<uchar>(255))), cv::Mat()}) {
    const auto per = perceive(img);
    const auto r = searchSelected(per, GraspParams{});
    EXPECT_EQ(r.status, GraspSearchStatus::NoObject);
    EXPECT_EQ(r.selected, -1);
    EXPECT_TRUE(r.grasps.empty());
  }
}

TEST(ImageSearch, NonBimodalImageDoesNotBreakTheSearch) {
  // A horizontal gray ramp plus noise: no two clear modes.
  cv::Mat1b img(240, 320);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) img(y, x) = static_cast<uchar>(x * 255 / (img.cols - 1));
  cv::Mat1b noise(img.size());
  cv::RNG rng(5);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 40);
  img = img + noise;
  PerceptionParams thesis;
  thesis.segmentation.method = SegmentationMethod::Threshold;
  const auto per = perceive(img, thesis);
  // Reported as not bimodal, binarized by the Otsu fallback, and said so.
  EXPECT_TRUE(per.not_bimodal);
  EXPECT_TRUE(per.binarization.fallback);
  EXPECT_NE(per.message.find("warning"), std::string::npos) << per.message;
  // The "object" is the dark half of the ramp, cut by three image borders: its
  // only real edge is the noisy threshold line, so no grasp (in particular none
  // between the top and bottom image borders).
  const auto r = searchSelected(per, GraspParams{});
  expectSane(img, r);
  expectNoPointOnTheBorder(img, r);
  EXPECT_NE(r.status, GraspSearchStatus::Ok) << r.message;
  // `auto` does not keep that threshold: not bimodal, and its object touches the border.
  const auto per_auto = perceive(img);
  EXPECT_TRUE(per_auto.not_bimodal);
  EXPECT_NE(per_auto.segmentation.used, SegmentationMethod::Threshold) << per_auto.message;
  EXPECT_NE(per_auto.message.find("touches the image border"), std::string::npos) << per_auto.message;
  const auto ra = searchSelected(per_auto, GraspParams{});
  expectSane(img, ra);
  expectNoPointOnTheBorder(img, ra);
}

TEST(ImageSearch, ObjectOnANonBimodalBackgroundKeepsItsGrasp) {
  // Fig. 5.8 (thesis 5.2.7, step 3): "as long as the shape of the object is preserved, valid grasps
  // can still be obtained". A 256 x 150 px bar of uniform noise in 0-127 on a
  // background of uniform noise in 128-255, each half of the image: the histogram
  // is flat (no two modes), yet the bar's shape survives Otsu's threshold.
  cv::Mat1b img(240, 320);
  const cv::Rect bar(32, 45, 256, 150);
  cv::RNG rng(8);
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x)
      img(y, x) = static_cast<uchar>(bar.contains({x, y}) ? rng.uniform(0, 128) : rng.uniform(128, 256));
  PerceptionParams pp;
  pp.binarization.threshold_method = ThresholdMethod::Otsu;
  const auto per = perceive(img, pp);
  EXPECT_FALSE(per.binarization.bimodal) << per.binarization.message;
  EXPECT_NEAR(per.binarization.threshold, 127, 3);
  ASSERT_NE(per.selectedObject(), nullptr) << per.message;
  EXPECT_NEAR(per.selectedObject()->moments.area_px2, bar.area(), 0.03 * bar.area());
  const auto r = searchSelected(per, GraspParams{});
  expectSane(img, r);
  ASSERT_EQ(r.status, GraspSearchStatus::Ok) << r.message;
  const Grasp& g = *r.selectedGrasp();
  EXPECT_TRUE(g.eval.stable()) << g.eval.reasons();
  EXPECT_NEAR(g.eval.opening_px, 150, 4.0);
  EXPECT_LT(g.eval.gamma_px, 5.0);
}

// Found by gw_fuzz_image (a 12 s timeout under ASan): a corrupt 218 x 30 JPEG whose
// object has a jagged contour, 138 grasp regions and 4720 compatible pairs. The branch and
// bound covers every pair (no cap), prunes most by their bound and says so, and selects
// what the brute force (exhaustive_refinement) selects.
TEST(ImageSearch, ThousandsOfCompatiblePairsArePrunedByBoundAndSaidSo) {
  const cv::Mat img =
      readImageFile(test::sourceDir() + "/tests/grasp/data/jagged_noise_218x30.jpg", ImageReadMode::Gray8);
  const auto per = perceive(img);
  ASSERT_NE(per.selectedObject(), nullptr) << per.message;
  const auto r = searchSelected(per, GraspParams{});
  expectSane(img, r);
  ASSERT_GT(r.pairs.size(), 1500u);
  EXPECT_EQ(r.grasps.size(), r.pairs.size());
  EXPECT_NE(r.message.find("compatible pairs pruned by bound"), std::string::npos) << r.message;
  ASSERT_EQ(r.status, GraspSearchStatus::Ok) << r.message;
  for (const Grasp& g : r.grasps)
    if (g.eval.stable()) EXPECT_GE(g.eval.quality, r.selectedGrasp()->eval.quality);
  // The brute force over all 4720 pairs is most of this test's time (minutes under ASan): the
  // sanitizer suite (cmake/scripts/run-sanitizer-tests.sh) sets GW_SKIP_LARGE_ORACLES and checks
  // the brute force under the sanitizers on the small shapes of the other search tests.
  if (std::getenv("GW_SKIP_LARGE_ORACLES")) return;
  GraspParams brute;
  brute.exhaustive_refinement = true;
  const auto ex = searchSelected(per, brute);
  ASSERT_EQ(ex.status, GraspSearchStatus::Ok) << ex.message;
  EXPECT_NEAR(r.selectedGrasp()->eval.quality, ex.selectedGrasp()->eval.quality, 1e-12);
}

}  // namespace
}  // namespace gw

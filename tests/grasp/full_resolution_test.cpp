// Large images perceived at a working resolution (perception/working_resolution.hpp) and
// the selected grasp refined on the full image (grasp/full_resolution.hpp): on synthetic
// shapes at 2400 x 1600 px perceived at 0.25 MP (scale 1/4), the refined grasp points are
// within 1 px of those of the full-resolution run where its optimum is sharp (its quality
// within 1.5 % where the quality is nearly flat along the contour); a 6000 x 4000 colour photo of one object
// on a plain floor is perceived at about 1 MP by default and its grasp refined there.
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "grasp/full_resolution.hpp"
#include "grasp/grasp_search.hpp"
#include "perception/working_resolution.hpp"
#include "support/phone_photo.hpp"

namespace gw {
namespace {

/// Shape `which` (dark 40 on bright 200, anti-aliased edges) on a 2400 x 1600 gray image:
/// 0, 3 tilted ellipses, 1 an irregular hexagon, 2 an ellipse with a bar (a key). On 0 the
/// optimum is sharp (the normals turn fast along the contour at its contacts); on 1 and 2
/// the contacts lie on straight edges and on 3 near the flattest vertices: the quality is
/// nearly flat along them, the optimum a near tie that a fraction of a pixel in the moments
/// moves by a few pixels.
cv::Mat1b shapeImage(int which) {
  cv::Mat1b m(1600, 2400, static_cast<uchar>(200));
  const cv::Scalar dark(40);
  if (which == 0) {
    cv::ellipse(m, cv::Point(1150, 820), cv::Size(700, 380), 17, 0, 360, dark, cv::FILLED, cv::LINE_AA);
  } else if (which == 1) {
    const std::vector<cv::Point> poly = {{500, 420},   {1500, 300}, {1900, 700},
                                         {1750, 1250}, {900, 1350}, {420, 900}};
    cv::fillPoly(m, std::vector<std::vector<cv::Point>>{poly}, dark, cv::LINE_AA);
  } else if (which == 3) {
    cv::ellipse(m, cv::Point(1300, 760), cv::Size(560, 300), -35, 0, 360, dark, cv::FILLED, cv::LINE_AA);
  } else {
    cv::ellipse(m, cv::Point(800, 800), cv::Size(420, 330), -10, 0, 360, dark, cv::FILLED, cv::LINE_AA);
    const std::vector<cv::Point> bar = {{1100, 700}, {2000, 760}, {1990, 960}, {1090, 900}};
    cv::fillPoly(m, std::vector<std::vector<cv::Point>>{bar}, dark, cv::LINE_AA);
  }
  return m;
}

/// Largest distance between matched contacts, the pair taken in either order.
double pairDistance(const Grasp& a, const Grasp& b) {
  auto d = [](cv::Point2d p, cv::Point2d q) { return std::hypot(p.x - q.x, p.y - q.y); };
  return std::min(std::max(d(a.p1_px, b.p1_px), d(a.p2_px, b.p2_px)),
                  std::max(d(a.p1_px, b.p2_px), d(a.p2_px, b.p1_px)));
}

class Shapes : public ::testing::TestWithParam<int> {};

// Sharp optimum: the refined points within 1 px of the full-resolution run's; flat ones: the
// quality within 1.5 % of it and the points within 10 px.
TEST_P(Shapes, RefinedGraspMatchesTheFullResolutionRun) {
  const cv::Mat1b img = shapeImage(GetParam());
  PerceptionParams full, work;
  full.working_resolution_mp = 0;
  work.working_resolution_mp = 0.25;
  const GraspParams gp;
  const PerceptionResult per_full = perceive(img, full);
  EXPECT_EQ(per_full.working_scale, 1.0);
  const GraspSearchResult res_full = searchSelected(per_full, gp);
  const PerceptionResult per_work = perceive(img, work);
  EXPECT_EQ(per_work.working_scale, 0.25);  // 1 / round(sqrt(3.84 / 0.25))
  EXPECT_EQ(per_work.image_size, img.size());
  GraspSearchResult res_work = searchSelected(per_work, gp);
  ASSERT_NE(res_full.selectedGrasp(), nullptr) << res_full.message;
  ASSERT_NE(res_work.selectedGrasp(), nullptr) << res_work.message;
  const FullResolutionRefinement fr = refineAtFullResolution(img, per_work, work, gp, res_work);
  ASSERT_TRUE(fr.applied) << fr.message;
  // Unrefined, the working contour's points are up to a few full pixels off.
  const Grasp& g = *res_work.selectedGrasp();
  const bool curved = GetParam() == 0;
  if (!curved) {
    EXPECT_NEAR(g.eval.quality, res_full.selectedGrasp()->eval.quality, 0.015 * g.eval.quality);
    EXPECT_LE(pairDistance(g, *res_full.selectedGrasp()), 10.0);
  }
  if (curved)
    EXPECT_LE(pairDistance(g, *res_full.selectedGrasp()), 1.0)
        << "full (" << res_full.selectedGrasp()->p1_px << ", " << res_full.selectedGrasp()->p2_px
        << ") working (" << g.p1_px << ", " << g.p2_px << "): " << fr.message << "; centroids "
        << per_full.selectedObject()->moments.centroid_px << " / "
        << per_work.selectedObject()->moments.centroid_px;
  EXPECT_TRUE(g.eval.stable());
  // The object maps back to full-resolution pixels: area and centroid.
  const ShapeMoments &mf = per_full.selectedObject()->moments, &mw = per_work.selectedObject()->moments;
  EXPECT_NEAR(mw.area_px2 / mf.area_px2, 1.0, 0.01);
  EXPECT_NEAR(mw.centroid_px.x, mf.centroid_px.x, 1.0);
  EXPECT_NEAR(mw.centroid_px.y, mf.centroid_px.y, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Synthetic, Shapes, ::testing::Values(0, 1, 2, 3));

TEST(WorkingResolution, ScaleFollowsTheParameter) {
  EXPECT_EQ(workingScale({640, 480}, 1.0), 1.0);
  EXPECT_EQ(workingScale({6000, 4000}, 0.0), 1.0);
  EXPECT_EQ(workingScale({6000, 4000}, 1.0), 0.2);  // 1 / round(4.90): 1200 x 800
  EXPECT_EQ(workingScale({2000, 2000}, 1.0), 0.5);
  EXPECT_EQ(workingScale({1024, 1024}, 1.0), 1.0);  // round(1.02) = 1: a Jacquard view stays
  EXPECT_EQ(workingScale({1400, 1400}, 1.0), 1.0);  // round(1.4) = 1
  EXPECT_EQ(workingScale({}, 1.0), 1.0);
}

TEST(WorkingResolution, PhotoIsPerceivedAtAboutOneMegapixelAndItsGraspRefined) {
  const cv::Mat3b img = test::phonePhoto();
  PerceptionParams pp;  // default: working_resolution_mp 1
  // The refinement re-thresholds windows of the full image: the histogram threshold's path
  // (a plain floor); the floor model's grasps stay at the working resolution (below).
  pp.segmentation.method = SegmentationMethod::Threshold;
  const PerceptionResult per = perceive(img, pp);
  EXPECT_EQ(per.working_scale, 0.2);
  EXPECT_EQ(per.binarization.mask.size(), cv::Size(1200, 800));
  ASSERT_NE(per.selectedObject(), nullptr) << per.message;
  const cv::Rect box = per.selectedObject()->bounding_box;
  EXPECT_GT(box.width, 2000);  // full-resolution pixels
  const GraspParams gp;
  GraspSearchResult res = searchSelected(per, gp);
  ASSERT_NE(res.selectedGrasp(), nullptr) << res.message;
  const FullResolutionRefinement fr = refineAtFullResolution(img, per, pp, gp, res);
  EXPECT_TRUE(fr.applied) << fr.message;
  EXPECT_TRUE(res.selectedGrasp()->eval.stable());
}

TEST(WorkingResolution, AFloorModelPhotoSaysItsGraspIsNotRefined) {
  const cv::Mat3b img = test::phonePhoto();
  const PerceptionParams pp;  // auto: a colour image takes the floor model
  const PerceptionResult per = perceive(img, pp);
  ASSERT_EQ(per.segmentation.used, SegmentationMethod::FloorModel);
  EXPECT_EQ(per.working_scale, 0.2);
  ASSERT_NE(per.selectedObject(), nullptr) << per.message;
  GraspSearchResult res = searchSelected(per, GraspParams{});
  ASSERT_NE(res.selectedGrasp(), nullptr) << res.message;
  const FullResolutionRefinement fr = refineAtFullResolution(img, per, pp, GraspParams{}, res);
  EXPECT_FALSE(fr.applied);
  EXPECT_NE(fr.message.find("not refined at full resolution (floor_model"), std::string::npos) << fr.message;
}

}  // namespace
}  // namespace gw

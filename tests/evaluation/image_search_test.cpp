// The search of one perceived image (evaluation/image_search.hpp): the selected object's search
// and ranking at full size, the refinement on an image perceived at a working resolution, and
// the perception's message when nothing is selected.
#include "evaluation/image_search.hpp"

#include <gtest/gtest.h>

#include "grasp/grasp_search.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

TEST(ImageSearch, AFullSizeImageGivesTheSearchOfItsSelectedObject) {
  const cv::Mat1b image = test::drawPolygon({320, 240}, test::rotatedRect({160, 120}, 150, 50, 25), 220, 30);
  const ImageSearchSettings s;
  const PerceptionResult per = perceive(image, s.perception);
  ASSERT_NE(per.selectedObject(), nullptr);
  const GraspSearchResult got = searchPerceived(image, per, s);
  const GraspSearchResult want = GraspSearch(s.grasp).search(*per.selectedObject());
  ASSERT_NE(got.selectedGrasp(), nullptr);
  EXPECT_EQ(got.selectedGrasp()->p1_px, want.selectedGrasp()->p1_px);
  EXPECT_EQ(got.selectedGrasp()->p2_px, want.selectedGrasp()->p2_px);
  EXPECT_EQ(got.message.find("full resolution"), std::string::npos) << got.message;
}

TEST(ImageSearch, AnImageAboveTheWorkingResolutionHasItsGraspPointsRefined) {
  // 2400 x 1600 px: perceived at about 1 MP (scale ~0.65), refined on the full image.
  const cv::Mat1b image =
      test::drawPolygon({2400, 1600}, test::rotatedRect({1150, 820}, 1300, 600, 20), 50, 205);
  const ImageSearchSettings s;
  const PerceptionResult per = perceive(image, s.perception);
  ASSERT_LT(per.working_scale, 1.0);
  const GraspSearchResult got = searchPerceived(image, per, s);
  ASSERT_NE(got.selectedGrasp(), nullptr);
  EXPECT_NE(got.message.find("refined at full resolution"), std::string::npos) << got.message;
}

TEST(ImageSearch, NoObjectCarriesThePerceptionsMessage) {
  const cv::Mat1b image(240, 320, static_cast<unsigned char>(128));
  const ImageSearchSettings s;
  const PerceptionResult per = perceive(image, s.perception);
  ASSERT_EQ(per.selectedObject(), nullptr);
  const GraspSearchResult got = searchPerceived(image, per, s);
  EXPECT_EQ(got.status, GraspSearchStatus::NoObject);
  EXPECT_EQ(got.message, per.message);
  EXPECT_FALSE(got.message.empty());
}

}  // namespace
}  // namespace gw

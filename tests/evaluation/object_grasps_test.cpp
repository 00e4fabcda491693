// Every object with its own grasp (evaluation/object_grasps.hpp): on a colour floor with two
// whole objects and a larger one cut by the border, every object gets a row and a grasp, the
// selected one is whole and takes the selected search's first grasp.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "evaluation/object_grasps.hpp"
#include "grasp/grasp_search.hpp"

namespace gw {
namespace {

TEST(ObjectGrasps, EveryObjectHasItsGraspAndTheCutOneIsNotSelected) {
  cv::Mat3b img(300, 400, cv::Vec3b(180, 182, 186));                                     // a light warm floor
  cv::rectangle(img, cv::Rect(0, 100, 90, 120), cv::Scalar(245, 245, 245), cv::FILLED);  // cut by the border
  cv::rectangle(img, cv::Rect(150, 60, 70, 40), cv::Scalar(245, 245, 245), cv::FILLED);
  cv::circle(img, cv::Point(300, 200), 30, cv::Scalar(40, 40, 40), cv::FILLED);
  const PerceptionResult per = perceive(img, PerceptionParams{});
  ASSERT_EQ(per.objects.size(), 3u) << per.message;
  ASSERT_NE(per.selectedObject(), nullptr);
  const GraspParams gp;
  const GraspSearchResult sel = GraspSearch(gp).search(*per.selectedObject());
  const std::vector<ObjectGrasp> rows =
      graspEveryObject(per, sel, gp, ExecutionParams{}, RobustRankingParams{});
  ASSERT_EQ(rows.size(), 3u);
  int selected = 0, cut = 0;
  for (const ObjectGrasp& r : rows) {
    SCOPED_TRACE(r.index);
    EXPECT_TRUE(r.has_grasp) << r.message;
    if (r.touches_border) {
      ++cut;
      EXPECT_FALSE(r.eligible);
      EXPECT_FALSE(r.selected);
    }
    if (r.selected) {
      ++selected;
      ASSERT_FALSE(sel.grasps.empty());
      EXPECT_EQ(r.grasp.p1_px, sel.grasps.front().p1_px);
    }
  }
  EXPECT_EQ(selected, 1);
  EXPECT_EQ(cut, 1);
}

}  // namespace
}  // namespace gw

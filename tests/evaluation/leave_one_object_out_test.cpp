// Leave-one-object-out (evaluation/leave_one_object_out.hpp): the choice on hand-made rows
// (known answers), the grid parser, and the run on the dev views (skipped without the data).
#include <gtest/gtest.h>

#include <filesystem>

#include "common/error.hpp"
#include "evaluation/leave_one_object_out.hpp"
#include "grasp/grasp.hpp"
#include "perception/perception.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

ViewEvaluation row(const std::string& name, double iou, bool top1) {
  ViewEvaluation v;
  v.name = name;
  v.segmentation_iou = iou;
  v.success_top1 = v.success_topk = top1;
  return v;
}

TEST(LeaveOneObjectOut, EachObjectIsScoredWithTheChoiceOfTheOthers) {
  // Point 0 suits a and b, point 1 suits c. Held out a: b and c give 0.5 at point 0, 0.825 at
  // point 1 -> 1; held out b: a, a, c give 0.667 against 0.65 -> 0; held out c: 0.867 against
  // 0.567 -> 0. All in: 0.7 against 0.6625 -> 0.
  const std::vector<std::vector<ViewEvaluation>> per_point = {
      {row("0_a", 0.9, true), row("1_a", 0.9, true), row("0_b", 0.8, true), row("0_c", 0.2, false)},
      {row("0_a", 0.5, false), row("1_a", 0.5, false), row("0_b", 0.7, true), row("0_c", 0.95, true)},
  };
  const LeaveOneObjectOutResult r = chooseLeaveOneObjectOut(per_point, {"x=0", "x=1"});
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_EQ(r.rows[0].object, "a");
  EXPECT_EQ(r.rows[0].held_out.views, 2);
  EXPECT_EQ(r.rows[0].held_out_choice, 1);
  EXPECT_NEAR(r.rows[0].held_out.iou, 0.5, 1e-12);
  EXPECT_NEAR(r.rows[0].all_in.iou, 0.9, 1e-12);
  EXPECT_EQ(r.rows[1].held_out_choice, 0);
  EXPECT_EQ(r.rows[2].held_out_choice, 0);
  EXPECT_NEAR(r.rows[2].held_out.iou, 0.2, 1e-12);
  for (const auto& x : r.rows) EXPECT_EQ(x.all_in_choice, 0);
  EXPECT_NEAR(r.all_in.iou, 0.7, 1e-12);
  EXPECT_NEAR(r.held_out.iou, 0.5, 1e-12);
  EXPECT_NEAR(r.held_out.top1, 0.25, 1e-12);
  ASSERT_EQ(r.point_scores.size(), 2u);
  EXPECT_NEAR(r.point_scores[1].iou, 0.6625, 1e-12);
}

TEST(LeaveOneObjectOut, ByTopOneTheSuccessRateChoosesAndTopKBreaksTies) {
  // Top-1 of the rows above: held out a: b, c succeed 1 of 2 at point 0, 2 of 2 at point 1 -> 1;
  // held out b: a, a, c 2/3 against 1/3 -> 0; held out c: 3/3 against 1/3 -> 0; all in 0.75
  // against 0.5 -> 0. The IoUs of point 1 are lower for a: by IoU the choices are the same here,
  // so point 0 is given a higher IoU for c to tell the criteria apart.
  const std::vector<std::vector<ViewEvaluation>> per_point = {
      {row("0_a", 0.9, true), row("1_a", 0.9, true), row("0_b", 0.8, true), row("0_c", 0.99, false)},
      {row("0_a", 0.5, false), row("1_a", 0.5, false), row("0_b", 0.7, true), row("0_c", 0.95, true)},
  };
  const LeaveOneObjectOutResult iou = chooseLeaveOneObjectOut(per_point, {"x=0", "x=1"});
  EXPECT_EQ(iou.rows[0].held_out_choice, 0);  // b, c: 0.895 against 0.825
  const LeaveOneObjectOutResult r = chooseLeaveOneObjectOut(per_point, {"x=0", "x=1"}, ChoiceCriterion::Top1);
  EXPECT_EQ(r.rows[0].held_out_choice, 1);
  EXPECT_EQ(r.rows[1].held_out_choice, 0);
  EXPECT_EQ(r.rows[2].held_out_choice, 0);
  EXPECT_EQ(r.rows[0].all_in_choice, 0);
  EXPECT_NEAR(r.held_out.top1, 0.25, 1e-12);  // a 0 of 2 at point 1, b 1 of 1, c 0 of 1
  // Equal top-1, the second point succeeds more often within the first k: it is chosen.
  std::vector<std::vector<ViewEvaluation>> tie = {{row("0_a", 1, false)}, {row("0_a", 1, false)}};
  tie[1][0].success_topk = true;
  EXPECT_EQ(chooseLeaveOneObjectOut(tie, {"x=0", "x=1"}, ChoiceCriterion::Top1).rows[0].all_in_choice, 1);
  EXPECT_EQ(parseEnum<ChoiceCriterion>("top1"), ChoiceCriterion::Top1);
}

TEST(LeaveOneObjectOut, GridTextGivesEveryCombinationFirstAxisSlowest) {
  const auto axes = parseGrid("a=1,2; b=x,y,z");
  ASSERT_EQ(axes.size(), 2u);
  const auto points = gridPoints(axes);
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(gridPointText(points[0]), "a=1, b=x");
  EXPECT_EQ(gridPointText(points[5]), "a=2, b=z");
  EXPECT_THROW(parseGrid("a"), ParameterError);
  EXPECT_THROW(parseGrid("a="), ParameterError);
  EXPECT_THROW(parseGrid(""), ParameterError);
  EXPECT_EQ(viewObject("3_ffe702c0"), "ffe702c0");
  EXPECT_EQ(viewObject("noindex"), "noindex");
}

TEST(LeaveOneObjectOut, DevViewsHeldOutScoresComeFromTheOtherObjectsChoice) {
  GW_REQUIRE_SHARED_DATA();
  const std::string dir = test::sharedDataDir() + "/jacquard_dev";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << "no jacquard_dev folder";
  const std::vector<DatasetView> views = listJacquardViews(dir);
  ParameterSet base(PerceptionParams::specs());
  const auto options = [](const ParameterSet& set) {
    EvaluationOptions eo;
    eo.predictor.perception = PerceptionParams::fromParameters(set);
    eo.predictor.predictor = GraspPredictor::Naive;  // the segmentation is what is chosen here
    return eo;
  };
  const LeaveOneObjectOutResult r =
      leaveOneObjectOut(views, base, parseGrid("shadow_min_ratio=0.6,0.85"), options, 2);
  ASSERT_EQ(r.rows.size(), 5u);
  ASSERT_EQ(r.points.size(), 2u);
  for (const LeaveOneObjectOutRow& x : r.rows) {
    SCOPED_TRACE(x.object);
    EXPECT_EQ(x.held_out.views, 5);
    EXPECT_GE(x.held_out.iou, 0.3);
    if (x.held_out_choice == x.all_in_choice) EXPECT_DOUBLE_EQ(x.held_out.iou, x.all_in.iou);
  }
  EXPECT_GE(r.held_out.iou, 0.6);
}

}  // namespace
}  // namespace gw

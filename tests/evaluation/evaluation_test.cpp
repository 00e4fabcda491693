// The grasp benchmark (evaluation/grasp_evaluation.hpp) on a synthetic
// Jacquard-format dataset with known answers: a bar on a noisy light floor,
// ground-truth grasps across the bar's middle.
#include "evaluation/grasp_evaluation.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "support/jacquard_synthetic.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

using test::barDataset;

TEST(GraspEvaluation, ListsViewsAndReadsTheirFiles) {
  const auto views = listJacquardViews(barDataset(3));
  ASSERT_EQ(views.size(), 3u);
  EXPECT_EQ(views[0].name, "0_bar");
  EXPECT_FALSE(views[2].mask_path.empty());
}

struct PredictorCase {
  GraspPredictor predictor;
  PredictorInput input;
};

class BarBenchmark : public ::testing::TestWithParam<PredictorCase> {};

TEST_P(BarBenchmark, EveryViewSucceedsAtTop1) {
  EvaluationOptions opt;
  opt.predictor.predictor = GetParam().predictor;
  opt.predictor.input = GetParam().input;
  const auto rows = evaluateViews(listJacquardViews(barDataset(2)), opt, 1);
  for (const ViewEvaluation& r : rows) {
    SCOPED_TRACE(r.name + ": " + r.message);
    EXPECT_EQ(r.status, "ok");
    EXPECT_TRUE(r.success_top1);
    EXPECT_TRUE(r.success_topk);
    EXPECT_LT(r.angle_error_deg, 5.0);
    EXPECT_GT(r.segmentation_iou, 0.95);
  }
  const EvaluationSummary s = summarize(rows);
  EXPECT_EQ(s.success_top1, 2);
  EXPECT_DOUBLE_EQ(s.rate_top1, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Predictors, BarBenchmark,
                         ::testing::Values(PredictorCase{GraspPredictor::Workbench, PredictorInput::Rgb},
                                           PredictorCase{GraspPredictor::Workbench, PredictorInput::Mask},
                                           PredictorCase{GraspPredictor::Naive, PredictorInput::Mask}),
                         [](const auto& info) {
                           return std::string(enumName(info.param.predictor)) + "_" +
                                  enumName(info.param.input);
                         });

TEST(GraspEvaluation, TwoThreadsGiveTheSameRowsAsOne) {
  const auto views = listJacquardViews(barDataset(4));
  EvaluationOptions opt;
  const auto one = evaluateViews(views, opt, 1), two = evaluateViews(views, opt, 2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].name, two[i].name);
    EXPECT_EQ(one[i].success_top1, two[i].success_top1);
    EXPECT_DOUBLE_EQ(one[i].iou, two[i].iou);
  }
}

TEST(GraspEvaluation, CancelledBeforeStartEvaluatesNoView) {
  const auto views = listJacquardViews(barDataset(3));
  std::atomic<bool> cancel{true};
  EXPECT_TRUE(evaluateViews(views, EvaluationOptions{}, 2, {}, &cancel).empty());
  int calls = 0;
  cancel = false;
  // Cancelled from the progress callback after the first view: one thread, so exactly one row.
  const auto rows = evaluateViews(
      views, EvaluationOptions{}, 1, [&](int, int) { cancel = ++calls >= 1; }, &cancel);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].name, "0_bar");
}

TEST(GraspEvaluation, ScoresTopKAndTheFirstRankedPrediction) {
  GraspRectangle truth{{100, 100}, 0, 40, 20}, wrong{{300, 300}, 0, 40, 9}, right{{100, 100}, 5, 40, 9};
  EvaluationOptions opt;
  opt.top_k = 2;
  const ViewEvaluation v = scorePredictions({wrong, right}, {truth}, opt);
  EXPECT_FALSE(v.success_top1);
  EXPECT_TRUE(v.success_topk);
  opt.top_k = 1;
  EXPECT_FALSE(scorePredictions({wrong, right}, {truth}, opt).success_topk);
  EXPECT_EQ(scorePredictions({}, {truth}, opt).status, "no_prediction");
}

TEST(GraspEvaluation, UnreadableViewIsAnInputErrorRowNotAnException) {
  const std::string dir = barDataset(1);
  std::ofstream(dir + "/0_bar_grasps.txt") << "garbage\n";
  const ViewEvaluation v = evaluateView(listJacquardViews(dir)[0], EvaluationOptions{});
  EXPECT_EQ(v.status, "input_error");
  EXPECT_NE(v.message.find("0_bar_grasps.txt"), std::string::npos);
}

TEST(GraspEvaluation, MaskIoU) {
  cv::Mat1b a = cv::Mat1b::zeros(10, 10), b = cv::Mat1b::zeros(10, 10);
  a(cv::Rect(0, 0, 4, 10)).setTo(255);
  b(cv::Rect(2, 0, 4, 10)).setTo(255);
  EXPECT_NEAR(maskIoU(a, b), 20.0 / 60.0, 1e-12);
  EXPECT_EQ(maskIoU(a, cv::Mat1b::zeros(5, 5)), -1);
}

}  // namespace
}  // namespace gw

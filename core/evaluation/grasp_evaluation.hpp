#pragma once
// The built-in grasp benchmark: runs a predictor (grasp_predictor.hpp) on
// every view of a Jacquard-format dataset and scores it with the rectangle
// metric (grasp_metric.hpp).
//   success_top1  = the first-ranked rectangle matches a ground truth
//   success_topk  = one of the first top_k rectangles does
//   iou, angle_error_deg: of the first-ranked rectangle against its best
//                   ground truth (matchGrasp)
//   segmentation_iou = |M and T| / |M or T| of the predictor's object mask M
//                   and the view's true mask T (-1 when the view has none)
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "evaluation/grasp_metric.hpp"
#include "evaluation/grasp_predictor.hpp"
#include "evaluation/jacquard_dataset.hpp"

namespace gw {

struct EvaluationOptions {
  PredictorOptions predictor;
  GraspMetricParams metric;
  int top_k = 5;
};

struct ViewEvaluation {
  std::string name;
  bool success_top1 = false, success_topk = false;
  double iou = 0;               ///< first-ranked rectangle vs its best ground truth
  double angle_error_deg = 90;  ///< same
  double segmentation_iou = -1;
  double time_ms = 0;   ///< predictor wall time (reading the files excluded)
  int predictions = 0;  ///< rectangles ranked by the predictor
  std::string status;   ///< "ok", or why nothing was predicted / the view could not be read
  std::string message;
  std::vector<GraspRectangle> top;     ///< the first top_k predictions
  std::vector<GraspRectangle> truths;  ///< the ground truths
};

struct EvaluationSummary {
  int views = 0, success_top1 = 0, success_topk = 0, failed_views = 0;  ///< failed = nothing predicted
  double rate_top1 = 0, rate_topk = 0;                                  ///< fractions of views
  double mean_iou = 0;                                                  ///< of the first-ranked predictions
  double mean_segmentation_iou = -1, min_segmentation_iou = -1;         ///< -1 when no view has a mask
  double median_time_ms = 0;
};

/// Mask IoU (non-zero pixels); 1 when both masks are empty, -1 when sizes differ.
double maskIoU(const cv::Mat1b& a, const cv::Mat1b& b);

/// Scores ranked predictions against ground truths (pure: no file access).
ViewEvaluation scorePredictions(const std::vector<GraspRectangle>& ranked,
                                const std::vector<GraspRectangle>& truths, const EvaluationOptions& options);

/// Reads one view, predicts and scores it. Never throws: an unreadable file
/// gives status "input_error" and the file's message.
ViewEvaluation evaluateView(const DatasetView& view, const EvaluationOptions& options);

/// Every view on `jobs` threads (results in the order of `views`); `progress`
/// (optional) is called after each view with (done, total), from any thread
/// but never concurrently. OpenCV's own threads are disabled meanwhile.
/// `cancel` (optional): once true, no further view starts and the result holds
/// only the views evaluated (still in the order of `views`).
std::vector<ViewEvaluation> evaluateViews(const std::vector<DatasetView>& views,
                                          const EvaluationOptions& options, int jobs,
                                          const std::function<void(int, int)>& progress = {},
                                          const std::atomic<bool>* cancel = nullptr);

EvaluationSummary summarize(const std::vector<ViewEvaluation>& rows);

}  // namespace gw

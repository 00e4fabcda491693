#include "evaluation/grasp_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>

#include "common/error.hpp"
#include "common/image_file.hpp"

namespace gw {

double maskIoU(const cv::Mat1b& a, const cv::Mat1b& b) {
  if (a.size() != b.size()) return -1;
  const int inter = cv::countNonZero(a & b), uni = cv::countNonZero(a | b);
  return uni > 0 ? static_cast<double>(inter) / uni : 1.0;
}

ViewEvaluation scorePredictions(const std::vector<GraspRectangle>& ranked,
                                const std::vector<GraspRectangle>& truths, const EvaluationOptions& opt) {
  ViewEvaluation v;
  v.predictions = static_cast<int>(ranked.size());
  v.truths = truths;
  const std::size_t k = std::min(ranked.size(), static_cast<std::size_t>(std::max(1, opt.top_k)));
  v.top.assign(ranked.begin(), ranked.begin() + static_cast<long>(k));
  for (std::size_t i = 0; i < k; ++i) {
    const GraspMatch m = matchGrasp(ranked[i], truths, opt.metric);
    if (i == 0) {
      v.success_top1 = m.success;
      v.iou = m.iou;
      v.angle_error_deg = m.angle_error_deg;
    }
    v.success_topk = v.success_topk || m.success;
  }
  v.status = ranked.empty() ? "no_prediction" : "ok";
  return v;
}

ViewEvaluation evaluateView(const DatasetView& view, const EvaluationOptions& opt) {
  ViewEvaluation v;
  try {
    const std::vector<GraspRectangle> truths = readJacquardGrasps(view.grasps_path);
    const bool use_mask = opt.predictor.input == PredictorInput::Mask;
    if (use_mask && view.mask_path.empty()) throw InputError(view.rgb_path, "no _mask.png beside the view");
    const cv::Mat image = readImageFile(use_mask ? view.mask_path : view.rgb_path);
    cv::Mat1b truth_mask;
    if (!view.mask_path.empty()) truth_mask = readImageFile(view.mask_path, ImageReadMode::Gray8) > 127;
    const auto t0 = std::chrono::steady_clock::now();
    GraspPrediction pred = predictGrasps(image, opt.predictor);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    v = scorePredictions(pred.ranked, truths, opt);
    v.time_ms = ms;
    v.message = pred.message;
    if (pred.ranked.empty()) v.status = pred.status;
    if (!truth_mask.empty() && !pred.mask.empty()) v.segmentation_iou = maskIoU(pred.mask, truth_mask);
  } catch (const Error& e) {
    v.status = "input_error";
    v.message = e.what();
  }
  v.name = view.name;
  return v;
}

std::vector<ViewEvaluation> evaluateViews(const std::vector<DatasetView>& views, const EvaluationOptions& opt,
                                          int jobs, const std::function<void(int, int)>& progress,
                                          const std::atomic<bool>* cancel) {
  std::vector<ViewEvaluation> rows(views.size());
  std::vector<char> evaluated(views.size(), 0);
  std::atomic<std::size_t> next{0};
  std::mutex report;
  int done = 0;
  const int saved_threads = cv::getNumThreads();
  cv::setNumThreads(jobs > 1 ? 1 : saved_threads);  // parallel over views, not inside one
  auto worker = [&] {
    for (std::size_t i = next++; i < views.size(); i = next++) {
      if (cancel && *cancel) return;
      rows[i] = evaluateView(views[i], opt);
      evaluated[i] = 1;
      const std::lock_guard<std::mutex> lock(report);
      ++done;
      if (progress) progress(done, static_cast<int>(views.size()));
    }
  };
  const int n = std::clamp(jobs, 1, std::max(1, static_cast<int>(views.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  cv::setNumThreads(saved_threads);
  std::vector<ViewEvaluation> done_rows;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (evaluated[i]) done_rows.push_back(std::move(rows[i]));
  return done_rows;
}

EvaluationSummary summarize(const std::vector<ViewEvaluation>& rows) {
  EvaluationSummary s;
  s.views = static_cast<int>(rows.size());
  std::vector<double> times;
  double iou = 0, seg = 0, seg_min = 2;
  int seg_n = 0;
  for (const ViewEvaluation& r : rows) {
    s.success_top1 += r.success_top1;
    s.success_topk += r.success_topk;
    s.failed_views += r.predictions == 0;
    iou += r.iou;
    times.push_back(r.time_ms);
    if (r.segmentation_iou >= 0)
      seg += r.segmentation_iou, seg_min = std::min(seg_min, r.segmentation_iou), ++seg_n;
  }
  if (s.views == 0) return s;
  s.rate_top1 = static_cast<double>(s.success_top1) / s.views;
  s.rate_topk = static_cast<double>(s.success_topk) / s.views;
  s.mean_iou = iou / s.views;
  if (seg_n > 0) s.mean_segmentation_iou = seg / seg_n, s.min_segmentation_iou = seg_min;
  std::nth_element(times.begin(), times.begin() + static_cast<long>(times.size() / 2), times.end());
  s.median_time_ms = times[times.size() / 2];
  return s;
}

}  // namespace gw

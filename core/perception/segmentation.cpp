#include "perception/segmentation.hpp"

#include <opencv2/imgproc.hpp>

#include "common/error.hpp"

namespace gw {

namespace {

void runBorderModel(const cv::Mat& image, const SegmentationParams& sp, const BinarizationParams& bp,
                    bool grabcut, SegmentationOutcome& out, BinarizationResult& bin) {
  BorderModelParams p = sp.border_model;
  p.grabcut = grabcut;
  out.used = grabcut ? SegmentationMethod::BorderModelGrabCut : SegmentationMethod::BorderModel;
  out.border_model = segmentByBorderModel(image, p, bp.polarity);
  bin.mask = out.border_model.mask;
  if (bin.gray.empty()) convertToGray8(image, bin.gray);
  bin.threshold = -1;
  bin.method = toString(out.used);
  bin.polarity = out.border_model.polarity;
  bin.message = out.border_model.message;
}

}  // namespace

SegmentationOutcome segmentImage(const cv::Mat& image, const SegmentationParams& sp,
                                 const BinarizationParams& bp, BinarizationResult& bin) {
  SegmentationOutcome out;
  if (sp.method == SegmentationMethod::BorderModel || sp.method == SegmentationMethod::BorderModelGrabCut) {
    bin = BinarizationResult{};
    runBorderModel(image, sp, bp, sp.method == SegmentationMethod::BorderModelGrabCut, out, bin);
    out.reason = "segmentation " + toString(out.used);
  } else {
    binarizeInto(image, bp, bin);
    out.used = SegmentationMethod::Threshold;
    out.reason = "segmentation threshold";
    if (sp.method == SegmentationMethod::Auto && !bin.mask.empty()) {
      const int w = std::max(
          1, static_cast<int>(sp.border_model.border_fraction * std::min(bin.mask.cols, bin.mask.rows)));
      const double f = borderObjectFraction(bin.mask, w);
      char buf[160];
      if (bin.bimodal && f <= sp.auto_max_border_object_fraction) {
        std::snprintf(buf, sizeof buf, "auto: bimodal histogram, border %.1f%% object -> threshold", 100 * f);
        out.reason = buf;
      } else {
        std::snprintf(buf, sizeof buf, "auto: %s -> border_model",
                      bin.bimodal
                          ? ("border " + std::to_string(static_cast<int>(100 * f)) + "% object").c_str()
                          : "histogram not bimodal");
        out.reason = buf;
        bin = BinarizationResult{};
        runBorderModel(image, sp, bp, false, out, bin);
      }
    }
  }
  out.ignore_border_objects =
      sp.border_objects == BorderObjects::Ignore ||
      (sp.border_objects == BorderObjects::Auto && out.used != SegmentationMethod::Threshold);
  return out;
}

}  // namespace gw

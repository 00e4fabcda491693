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
  if (!bin.gray.empty()) bin.histogram = grayHistogram(bin.gray, bp.histogram_step_px);  // shown, not used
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
    if (sp.method == SegmentationMethod::Auto)
      out.reason = std::string("auto: threshold kept (") + (bin.bimodal ? "bimodal" : "not bimodal") +
                   " histogram, coherent objects)";
  }
  out.ignore_border_objects =
      sp.border_objects == BorderObjects::Ignore ||
      (sp.border_objects == BorderObjects::Auto && out.used != SegmentationMethod::Threshold);
  return out;
}

}  // namespace gw

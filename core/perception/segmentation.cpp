#include "perception/segmentation.hpp"

#include <opencv2/imgproc.hpp>

#include "common/error.hpp"

namespace gw {

namespace {

/// A colour image: 3 or 4 channels that are not all equal (a gray picture saved as BGR is gray).
bool isColourImage(const cv::Mat& image) {
  if (image.channels() != 3 && image.channels() != 4) return false;
  std::vector<cv::Mat> ch;
  cv::split(image, ch);
  return cv::norm(ch[0], ch[1], cv::NORM_INF) > 0 || cv::norm(ch[1], ch[2], cv::NORM_INF) > 0;
}

void runFloorModel(const cv::Mat& image, const SegmentationParams& sp, const BinarizationParams& bp,
                   SegmentationOutcome& out, BinarizationResult& bin) {
  out.used = SegmentationMethod::FloorModel;
  out.floor = segmentByFloorModel(image, sp.floor);
  bin.mask = out.floor.mask;
  if (bin.gray.empty()) convertToGray8(image, bin.gray);
  if (!bin.gray.empty()) bin.histogram = grayHistogram(bin.gray, bp.histogram_step_px);  // shown, not used
  bin.threshold = -1;
  bin.method = toString(out.used);
  bin.polarity = ObjectPolarity::BrightObject;
  bin.message = out.floor.message;
}

}  // namespace

SegmentationOutcome segmentImage(const cv::Mat& image, const SegmentationParams& sp,
                                 const BinarizationParams& bp, BinarizationResult& bin) {
  SegmentationOutcome out;
  const bool colour = sp.method == SegmentationMethod::Auto && isColourImage(image);
  if (sp.method == SegmentationMethod::FloorModel || colour) {
    bin = BinarizationResult{};
    runFloorModel(image, sp, bp, out, bin);
    out.reason = sp.method == SegmentationMethod::Auto ? "auto: colour image -> floor_model"
                                                       : "segmentation floor_model";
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

#include "perception/segmentation.hpp"

#include "perception/segmenter_registry.hpp"

namespace gw {

SegmentationOutcome segmentImage(const cv::Mat& image, const SegmentationParams& sp,
                                 const BinarizationParams& bp, BinarizationResult& bin) {
  SegmentationOutcome out = segmenterFor(sp.method).segment(image, sp, bp, bin);
  out.ignore_border_objects =
      sp.border_objects == BorderObjects::Ignore ||
      (sp.border_objects == BorderObjects::Auto && out.used != SegmentationMethod::Threshold);
  return out;
}

}  // namespace gw

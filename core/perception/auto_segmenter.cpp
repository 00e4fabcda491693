// The default method: a colour image (3 or 4 channels that are not all equal) is a real scene,
// segmented by the floor model; a gray one is the thesis's lab scene, segmented by the
// threshold. perceiveInto() then tests the threshold's objects for coherence and runs the
// floor model when they are not (segmentation.hpp).
#include <opencv2/core.hpp>
#include <vector>

#include "perception/segmenter_registry.hpp"

namespace gw {

namespace {

/// A colour image: 3 or 4 channels that are not all equal (a gray picture saved as BGR is gray).
bool isColourImage(const cv::Mat& image) {
  if (image.channels() != 3 && image.channels() != 4) return false;
  if (image.depth() != CV_8U) {
    std::vector<cv::Mat> ch;
    cv::split(image, ch);
    return cv::norm(ch[0], ch[1], cv::NORM_INF) > 0 || cv::norm(ch[1], ch[2], cv::NORM_INF) > 0;
  }
  // 8-bit: scanned in place up to the first pixel whose channels differ (no copies; a photo's
  // first pixels already differ).
  const int ch = image.channels();
  for (int v = 0; v < image.rows; ++v) {
    const unsigned char* p = image.ptr<unsigned char>(v);
    for (int u = 0; u < image.cols; ++u, p += ch)
      if (p[0] != p[1] || p[1] != p[2]) return true;
  }
  return false;
}

class AutoSegmenter final : public Segmenter {
 public:
  SegmentationMethod method() const override { return SegmentationMethod::Auto; }
  std::string description() const override {
    return "colour image: floor model; gray: threshold unless incoherent";
  }
  SegmentationOutcome segment(const cv::Mat& image, const SegmentationParams& sp,
                              const BinarizationParams& bp, BinarizationResult& bin) const override {
    if (isColourImage(image)) {
      SegmentationOutcome out = segmenterFor(SegmentationMethod::FloorModel).segment(image, sp, bp, bin);
      out.reason = "auto: colour image -> floor_model";
      return out;
    }
    SegmentationOutcome out = segmenterFor(SegmentationMethod::Threshold).segment(image, sp, bp, bin);
    out.reason = std::string("auto: threshold kept (") + (bin.bimodal ? "bimodal" : "not bimodal") +
                 " histogram, coherent objects)";
    return out;
  }
};

}  // namespace

std::unique_ptr<Segmenter> makeAutoSegmenter() { return std::make_unique<AutoSegmenter>(); }

}  // namespace gw

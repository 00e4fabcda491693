// The thesis's segmentation of lab scenes (4.2.1): a gray-level threshold on the image's
// histogram -- the valley between its two modes, Otsu's, or a manual level, as
// BinarizationParams::threshold_method says (binarization.hpp) -- with the object polarity
// read from the image border.
#include "perception/segmenter.hpp"

namespace gw {

namespace {

class ThresholdSegmenter final : public Segmenter {
 public:
  SegmentationMethod method() const override { return SegmentationMethod::Threshold; }
  std::string description() const override { return "histogram threshold (lab scenes)"; }
  SegmentationOutcome segment(const cv::Mat& image, const SegmentationParams&, const BinarizationParams& bp,
                              BinarizationResult& bin) const override {
    binarizeInto(image, bp, bin);
    SegmentationOutcome out;
    out.used = SegmentationMethod::Threshold;
    out.reason = "segmentation threshold";
    return out;
  }
};

}  // namespace

std::unique_ptr<Segmenter> makeThresholdSegmenter() { return std::make_unique<ThresholdSegmenter>(); }

}  // namespace gw

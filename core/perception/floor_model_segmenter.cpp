// Objects on one textured floor (floor_segmentation.hpp): a floor model fitted on the image
// border (colour and texture statistics), a shadow model (darker floor of the same
// chromaticity) and a graph cut over the image; object = not floor, not shadow.
#include "perception/segmenter.hpp"

namespace gw {

namespace {

class FloorModelSegmenter final : public Segmenter {
 public:
  SegmentationMethod method() const override { return SegmentationMethod::FloorModel; }
  std::string description() const override {
    return "floor model + shadow model + graph cut (objects on a textured floor)";
  }
  SegmentationOutcome segment(const cv::Mat& image, const SegmentationParams& sp,
                              const BinarizationParams& bp, BinarizationResult& bin) const override {
    bin = BinarizationResult{};
    SegmentationOutcome out;
    out.used = SegmentationMethod::FloorModel;
    out.reason = "segmentation floor_model";
    out.floor = segmentByFloorModel(image, sp.floor);
    bin.mask = out.floor.mask;
    if (bin.gray.empty()) convertToGray8(image, bin.gray);
    if (!bin.gray.empty()) bin.histogram = grayHistogram(bin.gray, bp.histogram_step_px);  // shown, not used
    bin.threshold = -1;
    bin.method = name();
    bin.polarity = ObjectPolarity::BrightObject;
    bin.message = out.floor.message;
    return out;
  }
};

}  // namespace

std::unique_ptr<Segmenter> makeFloorModelSegmenter() { return std::make_unique<FloorModelSegmenter>(); }

}  // namespace gw

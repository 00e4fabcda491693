#pragma once
// One segmentation method of the primary perception filter behind one interface. Each method
// is one file (<name>_segmenter.cpp) with its factory, and one row of the registry
// (segmenter_registry.cpp) keyed by its SegmentationMethod; the names stay declared once, in
// kSegmentationMethodTable (segmentation.hpp). perceiveInto(), grasp-cli and the workbench all
// reach a method through segmenterFor() / segmentImage().
#include <memory>
#include <string>

#include "perception/segmentation.hpp"

namespace gw {

class Segmenter {
 public:
  virtual ~Segmenter() = default;
  /// The method this segmenter implements (its row of kSegmentationMethodTable).
  virtual SegmentationMethod method() const = 0;
  /// The method's name, as parameter values and JSON write it ("threshold", ...).
  std::string name() const { return enumName(method()); }
  /// One phrase for the parameter's help: what the method models and when it suits.
  virtual std::string description() const = 0;
  /// Segments `image` into `bin` (mask 255 = object class, gray; the threshold method fills
  /// every histogram field, others set threshold = -1 and method = their name). `bin` is
  /// reused between calls (its buffers), never read. SegmentationOutcome::ignore_border_objects
  /// is left to segmentImage(), which applies the border_objects parameter.
  virtual SegmentationOutcome segment(const cv::Mat& image, const SegmentationParams& params,
                                      const BinarizationParams& binarization,
                                      BinarizationResult& bin) const = 0;
};

/// A new segmenter of each method; defined in the method's own file.
std::unique_ptr<Segmenter> makeAutoSegmenter();
std::unique_ptr<Segmenter> makeThresholdSegmenter();
std::unique_ptr<Segmenter> makeFloorModelSegmenter();

}  // namespace gw

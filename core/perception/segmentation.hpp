#pragma once
// Choice of the segmentation method of the primary perception filter:
//  - Threshold: the thesis's bimodal-histogram binarization (4.2.1), for lab scenes
//    (binarization.hpp);
//  - FloorModel: objects on one textured floor (floor_segmentation.hpp): a floor model fitted
//    on the image border, a shadow model and a graph cut; object = not floor, not shadow;
//  - Auto: a colour image is a real scene: FloorModel. A gray image is the thesis's lab scene:
//    Threshold, kept unless its objects are not coherent -- no object at all, or the objects
//    (>= min_object_area_px2) hold less than 80% of the object-class pixels (the rest is
//    speckle of a textured floor), or the histogram is not bimodal and the selected object
//    touches the image border -- and then FloorModel runs on the gray image. The reason is
//    given in SegmentationOutcome::reason and the perception message (perceiveInto() makes
//    the coherence test, segmentImage() the rest).
#include <string>
#include <vector>

#include "common/enum_table.hpp"
#include "perception/binarization.hpp"
#include "perception/floor_segmentation.hpp"

namespace gw {

enum class SegmentationMethod { Auto, Threshold, FloorModel };
inline constexpr auto kSegmentationMethodTable = makeEnumTable<SegmentationMethod>(
    "segmentation_method", {{SegmentationMethod::Auto, "auto"},
                            {SegmentationMethod::Threshold, "threshold"},
                            {SegmentationMethod::FloorModel, "floor_model"}});
constexpr const auto& enumTable(SegmentationMethod) { return kSegmentationMethodTable; }
/// "auto", "threshold", "floor_model".
inline std::string toString(SegmentationMethod m) { return enumName(m); }

/// Whether objects touching the image border may be selected.
enum class BorderObjects {
  Auto,    ///< Ignore with the floor model, Keep with Threshold
  Keep,    ///< every object is a candidate
  Ignore,  ///< objects touching the border are skipped when some object does not touch it
};
inline constexpr auto kBorderObjectsTable = makeEnumTable<BorderObjects>(
    "border_objects",
    {{BorderObjects::Auto, "auto"}, {BorderObjects::Keep, "keep"}, {BorderObjects::Ignore, "ignore"}});
constexpr const auto& enumTable(BorderObjects) { return kBorderObjectsTable; }
inline std::string toString(BorderObjects b) { return enumName(b); }  ///< "auto", "keep", "ignore"

struct SegmentationParams {
  SegmentationMethod method = SegmentationMethod::Auto;
  FloorSegmentationParams floor;
  BorderObjects border_objects = BorderObjects::Auto;
  // Parameters (group "perception", rows of PerceptionParams::table()): segmentation_method,
  // border_objects and FloorSegmentationParams' rows.
};

struct SegmentationOutcome {
  SegmentationMethod used = SegmentationMethod::Threshold;  ///< never Auto
  std::string reason;                                       ///< e.g. "auto: colour image -> floor_model"
  bool ignore_border_objects = false;
  FloorSegmentationResult floor;  ///< filled by the floor model
};

/// Segments `image` into `bin` (mask, gray, and for the threshold method every histogram
/// field; for the floor model method = "floor_model", threshold = -1, polarity BrightObject).
/// Auto runs Threshold on a gray image (perceiveInto() then tests its coherence).
SegmentationOutcome segmentImage(const cv::Mat& image, const SegmentationParams& params,
                                 const BinarizationParams& binarization, BinarizationResult& bin);

}  // namespace gw

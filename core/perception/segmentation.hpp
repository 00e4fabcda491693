#pragma once
// Choice of the segmentation method of the primary perception filter:
//  - Threshold: the thesis's bimodal-histogram binarization (4.2.1), for lab
//    scenes (binarization.hpp);
//  - BorderModel: background model from the image border (background_model.hpp),
//    for uniform-but-textured backgrounds;
//  - BorderModelGrabCut: the same, refined by GrabCut;
//  - Auto: Threshold first (cheap: the lab path pays nothing more); it is kept
//    unless its objects are not coherent -- no object at all, or the objects
//    (>= min_object_area_px2) hold less than 80% of the object-class pixels (the
//    rest is speckle of a textured floor) -- and then BorderModel runs (refined
//    by GrabCut on a colour image, see auto_grabcut_max_px2). The
//    reason is given in SegmentationOutcome::reason and the perception message
//    (perceiveInto() makes the coherence test, segmentImage() the threshold).
#include <string>
#include <vector>

#include "common/enum_table.hpp"
#include "perception/background_model.hpp"
#include "perception/binarization.hpp"

namespace gw {

enum class SegmentationMethod { Auto, Threshold, BorderModel, BorderModelGrabCut };
inline constexpr auto kSegmentationMethodTable = makeEnumTable<SegmentationMethod>(
    "segmentation_method", {{SegmentationMethod::Auto, "auto"},
                            {SegmentationMethod::Threshold, "threshold"},
                            {SegmentationMethod::BorderModel, "border_model"},
                            {SegmentationMethod::BorderModelGrabCut, "border_model_grabcut"}});
constexpr const auto& enumTable(SegmentationMethod) { return kSegmentationMethodTable; }
/// "auto", "threshold", "border_model", "border_model_grabcut".
inline std::string toString(SegmentationMethod m) { return enumName(m); }

/// Whether objects touching the image border may be selected.
enum class BorderObjects {
  Auto,    ///< Ignore with the border-model methods, Keep with Threshold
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
  BorderModelParams border_model;
  /// Auto's border-model fallback on a colour image is refined by GrabCut when GrabCut's
  /// region (object box + margin) is at most this, px2 (0 = never): on the Jacquard caps the
  /// shaded side band, darker than the floor, is otherwise left out. Larger regions: too slow.
  double auto_grabcut_max_px2 = 512.0 * 512.0;
  BorderObjects border_objects = BorderObjects::Auto;
  // Parameters (group "perception", rows of PerceptionParams::table()):
  // segmentation_method, border_fraction, background_blur_sigma_px,
  // background_surface, background_quantile, background_threshold_factor,
  // background_min_threshold_sigma, morph_radius_px, grabcut_iterations,
  // use_colour, border_objects, auto_grabcut_max_px2.
};

struct SegmentationOutcome {
  SegmentationMethod used = SegmentationMethod::Threshold;  ///< never Auto
  std::string reason;  ///< e.g. "auto: histogram not bimodal -> border_model"
  bool ignore_border_objects = false;
  BorderModelResult border_model;  ///< filled by the border-model methods
};

/// Segments `image` into `bin` (mask, gray, and for the threshold method every
/// histogram field; for the border-model methods method = "border_model...",
/// threshold = -1, polarity as found from the border).
SegmentationOutcome segmentImage(const cv::Mat& image, const SegmentationParams& params,
                                 const BinarizationParams& binarization, BinarizationResult& bin);

}  // namespace gw

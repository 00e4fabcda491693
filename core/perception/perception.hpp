#pragma once
// The primary visual perception filter (thesis 4.2, fig. 4.1): image
// binarization -> object extraction (contours with holes, Gaussian smoothing,
// m-sampling) -> object selection. Input: a gray or colour image; output: all
// objects found and the index of the selected one, with the reasons.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "architecture/component.hpp"
#include "common/enum_table.hpp"
#include "common/parameters.hpp"
#include "perception/binarization.hpp"
#include "perception/contour_ops.hpp"
#include "perception/object_description.hpp"
#include "perception/object_extraction.hpp"
#include "perception/object_walls.hpp"
#include "perception/perception_region.hpp"
#include "perception/segmentation.hpp"

namespace gw {

/// Parameters of the whole filter; parameter group "perception".
/// Names: threshold_method, manual_threshold, object_polarity,
/// bimodal_max_valley_ratio, histogram_step_px, smoothing_sigma_px, sampling_m,
/// min_object_area_px2, min_hole_area_px2, object_selection, reference_u_px,
/// reference_v_px, and SegmentationParams::specs().
struct PerceptionParams {
  SegmentationParams segmentation;  ///< method choice and border-model parameters
  BinarizationParams binarization;
  ExtractionParams extraction;
  ObjectSelection selection = ObjectSelection::Largest;
  /// Walls of a thick object added to the selected one (object_walls.hpp); rows object_walls,
  /// walls_min_evidence_ratio, walls_max_offset_px, walls_max_convergence, walls_min_sharpness,
  /// walls_max_edge_on_the_way.
  ObjectWallsParams walls;
  /// Reference point of Closest/Farthest selection, px; a negative coordinate
  /// means the image centre ((width-1)/2, (height-1)/2).
  cv::Point2d reference_px{-1.0, -1.0};
  /// Larger images are perceived reduced to about this many megapixels, the results mapped
  /// back to full-resolution pixels (working_resolution.hpp); 0 = always full resolution.
  double working_resolution_mp = 1.0;

  /// The field table (common/param_table.hpp) behind specs(), fromParameters() and toParameters().
  static const ParamTable<PerceptionParams>& table();
  static std::vector<ParamSpec> specs();
  /// Reads the values of specs() from `p` (names absent from `p` keep their default).
  static PerceptionParams fromParameters(const ParameterSet& p);
  /// Writes these values into `p` (which must hold specs()).
  void toParameters(ParameterSet& p) const;
};

enum class PerceptionStatus {
  Ok,          ///< at least one object, `selected` >= 0
  NoObject,    ///< binarization done but no object of at least min_object_area_px2
  EmptyImage,  ///< the input image is empty (0 pixels)
};
inline constexpr auto kPerceptionStatusTable =
    makeEnumTable<PerceptionStatus>("perception status", {{PerceptionStatus::Ok, "ok"},
                                                          {PerceptionStatus::NoObject, "no_object"},
                                                          {PerceptionStatus::EmptyImage, "empty_image"}});
constexpr const auto& enumTable(PerceptionStatus) { return kPerceptionStatusTable; }
inline std::string toString(PerceptionStatus s) { return enumName(s); }  ///< "ok", "no_object", "empty_image"

struct PerceptionResult {
  BinarizationResult binarization;   ///< mask of whichever segmentation method ran
  SegmentationOutcome segmentation;  ///< method used, why, border model (background, distance image)
  int competing_objects = 0;         ///< eligible objects other than the selected one with >= half its area
  std::vector<ObjectDescription> objects;  ///< all objects found, each with moments and bounding box
  int selected = -1;                       ///< index into objects, -1 if none
  PerceptionStatus status = PerceptionStatus::EmptyImage;
  std::string message;       ///< human-readable reason for the status
  bool not_bimodal = false;  ///< warning: the histogram was not bimodal
  cv::Size image_size;       ///< of the input image
  cv::Point2d reference_px;  ///< reference point actually used for selection
  ObjectWallsResult walls;   ///< the walls search on the selected object (searched = false: not run)
  /// Whole image or tracking window (window_perception.hpp). In a window frame the mask, gray
  /// image and histogram cover region.window_px; contours, boxes and moments are image pixels.
  PerceptionRegionUse region;
  /// Working resolution / full resolution (working_resolution.hpp): 1 = perceived at full
  /// resolution; < 1: the mask, gray image and histogram are of the reduced image, the
  /// contours, moments, boxes and reference point in full-resolution pixels.
  double working_scale = 1.0;

  const ObjectDescription* selectedObject() const {
    return selected >= 0 && selected < static_cast<int>(objects.size())
               ? &objects[static_cast<std::size_t>(selected)]
               : nullptr;
  }
};

/// The objects selection may pick (1) among r.objects: all, or when
/// r.segmentation.ignore_border_objects (the floor model; border_objects) those that do not touch
/// the image border, when one does not.
std::vector<char> eligibleObjects(const PerceptionResult& r);

/// Runs binarization, extraction and selection on `image` (gray or colour,
/// any depth; not copied when 8-bit gray). Never throws on image content.
PerceptionResult perceive(const cv::Mat& image, const PerceptionParams& params = {});
/// Same, writing into `out` and reusing its image buffers (see binarizeInto()):
/// use it in loops over frames. Every field of `out` is overwritten.
void perceiveInto(const cv::Mat& image, const PerceptionParams& params, PerceptionResult& out);

/// The filter component. Input port "image" (cv::Mat), optional input
/// "reference_px" (cv::Point2d, overrides reference_u_px/reference_v_px, e.g.
/// the previous centroid); output port "perception" (PerceptionResult).
/// Parameters: PerceptionParams::specs().
class PrimaryPerceptionFilter : public Filter {
 public:
  static constexpr Port<cv::Mat> kImage{"image"};                   ///< gray or colour image
  static constexpr Port<cv::Point2d> kReferencePx{"reference_px"};  ///< optional reference point, px
  static constexpr Port<PerceptionResult> kPerception{"perception"};
  explicit PrimaryPerceptionFilter(std::string name = "perception");
  std::vector<PortSpec> inputs() const override;
  std::vector<PortSpec> outputs() const override;
  void process(Ports& ports) override;
  void reset() override { last_.reset(); }

 private:
  /// The last result written; its buffers are reused when no consumer holds it.
  std::shared_ptr<PerceptionResult> last_;
};

}  // namespace gw

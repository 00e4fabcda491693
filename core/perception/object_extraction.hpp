#pragma once
// Object extraction and object selection of the primary visual perception
// filter (thesis 4.2.2-4.2.4).
//
// Extraction: border following on the binary mask (followBorders(), the
// output of cv::findContours RETR_CCOMP, CHAIN_APPROX_NONE) gives external contours and holes, two
// levels; each hole is grouped with the external contour that encloses it
// (an object inside a hole is again a separate object). Each contour is
// oriented per object_description.hpp (external clockwise on screen, holes
// counter-clockwise), smoothed by a Gaussian (smoothing_sigma_px) and
// m-sampled (sampling_m -> Contour::reference). Moments (holes subtracted)
// come from the raw pixel-border polygons by Green's theorem, see
// pixelBorderMoments() (polygonMoments() of the smoothed contours agrees to
// well under 1%).
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "common/enum_table.hpp"
#include "perception/object_description.hpp"

namespace gw {

struct ExtractionParams {
  double smoothing_sigma_px = 1.0;     ///< Gaussian sigma along the contour, px (0 = off)
  int sampling_m = 3;                  ///< keep one point in m as reference point (thesis: m = 3)
  double min_object_area_px2 = 100.0;  ///< objects with a smaller area (holes subtracted) are dropped
  /// Holes whose polygon (through the centres of the surrounding object
  /// pixels) encloses less than this are ignored (0 = keep every hole).
  double min_hole_area_px2 = 0.0;
  double moments_boundary_offset_px = 0.5;  ///< see polygonMoments()
};

enum class ObjectSelection { Largest, Smallest, Closest, Farthest };
inline constexpr auto kObjectSelectionTable =
    makeEnumTable<ObjectSelection>("object_selection", {{ObjectSelection::Largest, "largest"},
                                                        {ObjectSelection::Smallest, "smallest"},
                                                        {ObjectSelection::Closest, "closest"},
                                                        {ObjectSelection::Farthest, "farthest"}});
constexpr const auto& enumTable(ObjectSelection) { return kObjectSelectionTable; }
inline std::string toString(ObjectSelection s) { return enumName(s); }  ///< "largest", ...
/// Inverse of toString(); throws ParameterError naming the choices.
inline ObjectSelection objectSelectionFromString(const std::string& s) {
  return parseEnum<ObjectSelection>(s);
}

/// Extracts all objects of a binary mask (non-zero = object). Objects are in
/// the order followBorders() lists the external contours (the one whose first
/// pixel comes last in raster order first). Never throws on mask content; an
/// empty mask gives no object.
std::vector<ObjectDescription> extractObjects(const cv::Mat1b& mask, const ExtractionParams& params = {});
/// extractObjects() of the window of an image of `image_size` whose pixel (0, 0) is `origin_px`
/// (`mask` covers the window): contours, moments and boxes in the image's pixels, equal to those
/// of the same mask pixels extracted from the whole image (the raw borders are shifted before
/// anything is computed from them); touches_border against the image's border.
/// `reaches_window_edge`: some kept object's external border has a pixel on a window edge that
/// lies inside the image (the object may continue outside the window).
std::vector<ObjectDescription> extractObjectsInWindow(const cv::Mat1b& mask, cv::Point origin_px,
                                                      cv::Size image_size, const ExtractionParams& params,
                                                      bool& reaches_window_edge);

/// Index of the selected object, or -1 if `objects` is empty. Largest/Smallest
/// compare moments.area_px2; Closest/Farthest compare the Euclidean distance of
/// moments.centroid_px to `reference_px`. Ties: the first one. With
/// `eligible` (same size as objects), only objects with eligible[i] count.
int selectObject(const std::vector<ObjectDescription>& objects, ObjectSelection criterion,
                 cv::Point2d reference_px, const std::vector<char>* eligible = nullptr);

}  // namespace gw

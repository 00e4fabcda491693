#pragma once
// Segmentation against a background model learnt from the image border, for
// real scenes whose background is uniform but textured (thesis 7.3, future
// work "robust object detection"; e.g. Jacquard's light-grey floor), where
// the gray histogram is not bimodal.
//
//  1. The image is smoothed (Gaussian, blur_sigma_px) against the texture and
//     converted to CIE L*a*b* (colour) or kept gray (L only).
//  2. Background model: each channel c is fitted over the pixels of the border
//     strip (border_fraction of min(width, height) wide) by a surface
//     b_c(u, v) (constant, plane or quadratic; least squares, refitted once
//     without residuals beyond 3 sigma), sigma_c = 1.4826 * MAD of the
//     residuals (floored at min_sigma).
//  3. Polarity from the border model: steps 4-6 run for s = +1 (object
//     brighter than the model) and s = -1 (darker); the polarity kept is the
//     one whose mask scores higher by objectScore() (background_mask.hpp):
//     area of the largest region x mean gray gradient along its outline (an
//     object is a large region with a sharp outline; shadows have soft
//     penumbrae and floor blotches diffuse edges). ObjectPolarity forces it.
//     With both_polarities, the other polarity's regions beside the kept object whose
//     distances are a second colour's (flat, not a shadow's ramp) are added to it.
//  4. Distance image, in sigmas: D = sqrt(max(0, s r_L / sigma_L)^2 +
//     (r_a / sigma_a)^2 + (r_b / sigma_b)^2) (gray: the L term only), so
//     shadows (darker than a bright object's floor) are not object.
//  5. Threshold from the data: t = threshold_factor * q_border, q_border the
//     border_quantile of D over the border strip's background pixels (D <= 6:
//     how far the background itself strays; an object cut by the border is
//     not background), at least min_threshold_sigma.
//  6. Clean-up: opening then closing with a disc of morph_radius_px; regions
//     whose half-contrast core is below min_core_area_px2 are dropped.
//  7. Optional GrabCut (OpenCV, grabcut_iterations) on the object's bounding
//     box plus a margin, seeded by the mask: eroded mask = sure object,
//     mask = probable object, a ring around it = probable background, the
//     rest = sure background.
#include <array>
#include <opencv2/core.hpp>
#include <string>

#include "common/enum_table.hpp"
#include "perception/binarization.hpp"

namespace gw {

enum class BackgroundSurface { Constant, Plane, Quadratic };
inline constexpr auto kBackgroundSurfaceTable =
    makeEnumTable<BackgroundSurface>("background_surface", {{BackgroundSurface::Constant, "constant"},
                                                            {BackgroundSurface::Plane, "plane"},
                                                            {BackgroundSurface::Quadratic, "quadratic"}});
constexpr const auto& enumTable(BackgroundSurface) { return kBackgroundSurfaceTable; }
inline std::string toString(BackgroundSurface s) {
  return enumName(s);
}  ///< "constant", "plane", "quadratic"

struct BorderModelParams {
  double border_fraction = 0.05;  ///< border strip width / min(width, height)
  double blur_sigma_px = 2.0;     ///< Gaussian smoothing against the texture, px (0 = off)
  BackgroundSurface surface = BackgroundSurface::Quadratic;
  double border_quantile = 0.995;  ///< quantile of the border's own distances
  double threshold_factor = 1.5;   ///< t = factor * that quantile
  double min_threshold_sigma = 3;  ///< lower bound of t, sigmas
  double min_sigma = 0.5;          ///< floor of each channel's sigma (L*a*b* units)
  int morph_radius_px = 2;         ///< opening + closing disc radius (0 = off)
  /// Regions whose half-contrast core is smaller are dropped (dropSmallCores();
  /// perception sets it to min_object_area_px2; 0 = off).
  double min_core_area_px2 = 0;
  bool grabcut = false;  ///< refine with GrabCut
  int grabcut_iterations = 3;
  double grabcut_max_roi_px2 = 0;  ///< GrabCut is skipped when its region is larger, px2 (0 = no limit)
  bool use_colour = true;          ///< L*a*b* for colour images (false: gray only)
  /// Auto polarity: also keep the other polarity's regions beside the object that are a second
  /// colour of it (mergeOtherPolarity(), second_colour.hpp), for objects with a part brighter
  /// and a part darker than the floor.
  bool both_polarities = true;
};

struct BorderModelResult {
  cv::Mat1b mask;              ///< 255 = object
  cv::Mat1f distance;          ///< D, sigmas (the "distance image"; merged regions: the larger polarity's)
  cv::Mat3f background;        ///< b_c(u, v) per channel (L*a*b*; gray: L in all channels)
  double threshold_sigma = 0;  ///< t actually used
  double border_quantile_sigma = 0;
  cv::Vec3d sigma{0, 0, 0};                                ///< per channel
  ObjectPolarity polarity = ObjectPolarity::BrightObject;  ///< resolved
  double polarity_score = 0;       ///< objectScore() of the kept polarity (0 when forced)
  int other_polarity_regions = 0;  ///< regions of the other polarity merged (both_polarities)
  bool colour = false;             ///< colour channels were used
  bool grabcut_applied = false;
  std::string grabcut_skipped;  ///< why GrabCut did not run although asked ("" otherwise)
  std::string message;          ///< e.g. "border model (quadratic, L*a*b*): bright object, t = 4.1 sigma"
};

/// Runs steps 1-7 on `image` (8-bit gray or BGR). `polarity` Auto = from the border.
BorderModelResult segmentByBorderModel(const cv::Mat& image, const BorderModelParams& params,
                                       ObjectPolarity polarity = ObjectPolarity::Auto);

/// segmentByBorderModel() forced to each polarity ([0] bright object, [1] dark object) from one
/// background fit: what two forced calls give (test BorderModel.BothPolaritiesEqualTwoForcedRuns),
/// with steps 1-2 done once.
std::array<BorderModelResult, 2> segmentByBorderModelBothPolarities(const cv::Mat& image,
                                                                    const BorderModelParams& params);

/// Fraction (0-1) of the border strip's pixels that `mask` marks as object.
double borderObjectFraction(const cv::Mat1b& mask, int strip_px);

}  // namespace gw

#pragma once
// The floor model of the colour-image segmentation (floor_segmentation.hpp): what the floor
// looks like, learnt from the image border, and how far each pixel is from being floor or a
// shadow on it. For real scenes whose background is one textured surface (thesis 7.3, future
// work "robust object detection"; Jacquard's light-grey floor).
//
//  1. Features per pixel: CIE L*a*b* (OpenCV float scale: L* in 0-100) of the image smoothed by
//     a Gaussian of smoothing_sigma_px, and the texture T = local standard deviation of the
//     unsmoothed L* over a (2 texture_radius_px + 1)^2 box.
//  2. Floor colour with its illumination gradient: each of L*, a*, b* is fitted over the border
//     strip (border_fraction of min(w, h)) by a quadratic polynomial in the normalised image
//     position (x, y in [-1, 1]): f_c(x, y) = c0 + c1 x + c2 y + c3 x^2 + c4 xy + c5 y^2
//     (least squares, refitted once without the samples beyond 3 sigma: an object cut by the
//     border). sigma_c = 1.4826 MAD of the border residuals (at least min_sigma). The floor's
//     texture: median T_f and sigma_T = 1.4826 MAD of T over the strip.
//     Chroma at a window's scale: the local mean (a-bar, b-bar) of a*, b* over a
//     (2 chroma_radius_px + 1)^2 box; its border spread sigma-bar_c = |residual| at the 99th
//     percentile / 2.576 (the floor's tint comes in blotches: a heavy tail), at least
//     min_sigma / (2 chroma_radius_px + 1) (8-bit quantisation noise of a mean).
//  3. Shadow model (luminance ratio with chromaticity constancy; e.g. Cucchiara et al., "Detecting
//     moving objects, ghosts and shadows", PAMI 2003): a shadow is the floor under less light,
//     its L* ratio rho = L* / f_L in [shadow_min_ratio, 1) and its chromaticity that of the
//     floor, chroma distance dC = sqrt(((a - f_a) / sigma_a)^2 + ((b - f_b) / sigma_b)^2) below
//     the object threshold; with a chroma window, dC = the larger of that and the same distance
//     of (a-bar, b-bar) in sigma-bar units (off by default: docs/segmentation.md, "Chroma at a
//     window's scale").
//  4. Distance from "floor or shadow", sigmas: D = sqrt(zL^2 + dC^2 + zT^2) with
//     zL = (L - f_L) / sigma_L above the floor, 0 from f_L down to shadow_min_ratio f_L (a
//     shadow or a darker blotch explains it), (shadow_min_ratio f_L - L) / sigma_L below (too
//     dark for a shadow: a black part); zT = |T - T_f| / sigma_T beyond texture_tolerance
//     sigmas (a smooth wall of the floor's brightness, a textured print), weighted by
//     texture_weight. Object = "not floor, not shadow": D large (the graph cut decides,
//     floor_cut.hpp). Gray images: L* only (dC = 0).
#include <opencv2/core.hpp>
#include <string>

namespace gw {

struct FloorModelParams {
  double border_fraction = 0.05;    ///< border strip width / min(width, height)
  double smoothing_sigma_px = 0.0;  ///< Gaussian smoothing of the colour features, px (0 = off)
  int texture_radius_px = 3;        ///< half side of the texture window, px
  double texture_weight = 0.0;      ///< weight of zT in D (0 = colour only)
  double texture_tolerance = 2.0;   ///< |T - T_f| within this many sigma_T counts as floor texture
  int chroma_radius_px = 0;         ///< half side of the chroma window (local mean of a*, b*), px (0 = off)
  double shadow_min_ratio = 0.75;   ///< darkest shadow, L* / floor L*
  double min_sigma = 0.5;           ///< floor of each sigma (L*a*b* units)
};

/// The fitted model and its per-pixel layers (the viewers draw them).
struct FloorModel {
  cv::Mat3f floor_lab;                           ///< f_c(x, y) per channel, L*a*b*
  cv::Vec3d sigma{0, 0, 0};                      ///< sigma_L, sigma_a, sigma_b
  double texture_median = 0, texture_sigma = 0;  ///< T_f, sigma_T (L* units)
  cv::Vec2d chroma_sigma{0, 0};                  ///< window-mean a*, b* spread (0: off)
  cv::Mat1f distance;                            ///< D, sigmas
  cv::Mat1b shadow;     ///< 255 = the shadow test holds (rho in range, floor chromaticity, below the floor)
  cv::Mat3f lab;        ///< the smoothed features (L*a*b*; segmentByFloorModel() releases them)
  int strip_px = 0;     ///< border strip width used
  bool colour = false;  ///< a*, b* used
  std::string message;  ///< e.g. "floor L* 78.1 +- 0.9, texture 0.6 +- 0.2, shadows >= 0.6"
};

/// Fits the model on `image` (8-bit gray or BGR, other depths normalised) and computes its
/// layers; `object_threshold_sigma` is the chroma bound of the shadow test. Empty image: empty
/// model.
FloorModel fitFloorModel(const cv::Mat& image, const FloorModelParams& params, double object_threshold_sigma);

}  // namespace gw

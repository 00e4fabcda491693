#pragma once
// Mask steps of the border-model segmentation (background_model.hpp):
// clean-up, the polarity score, and the GrabCut refinement.
#include <opencv2/core.hpp>

#include "perception/binarization.hpp"

namespace gw {

/// One polarity's result while the border model decides.
struct PolarityCandidate {
  ObjectPolarity polarity = ObjectPolarity::BrightObject;
  cv::Mat1f distance;
  cv::Mat1b mask;
  double threshold_sigma = 0, border_quantile_sigma = 0;
  double score = 0;
};

/// Morphological opening then closing with a disc of radius r px (r <= 0: nothing).
void morphClean(cv::Mat1b& mask, int radius_px);

/// Gray gradient magnitude (Sobel 3x3, L1 of |dx| and |dy| / 8, gray levels per px).
cv::Mat1f gradientMagnitude(const cv::Mat& image);

/// Object score of a mask: area (px2) of its largest 8-connected region times
/// the mean of `gradient` along that region's outer outline (0 for an empty mask).
double objectScore(const cv::Mat1b& mask, const cv::Mat1f& gradient);

/// Removes from `mask` every 8-connected region whose half-contrast core --
/// its pixels with distance >= half the region's contrast C, where a blurred
/// step edge has its true position; C = the 90th percentile of the region's
/// distances (robust to a few extreme pixels) -- is smaller than min_area_px2:
/// the smoothing spreads a speck of a few pixels into a blob many times its
/// size, which must not pass for an object. Returns the number removed.
int dropSmallCores(cv::Mat1b& mask, const cv::Mat1f& distance, double min_area_px2);

/// Moves the mask's outline inwards to where a blurred step edge really is:
/// a pixel within reach_px of the outside is kept only when its distance is
/// at least half the local object contrast, the largest distance of the mask
/// within reach_px (a Gaussian blur of sigma s spreads a step of contrast C
/// over ~3 s each side, and crosses C / 2 at the step). Pixels deeper inside
/// are kept whatever their contrast (a textured object gets no holes).
/// reach_px <= 0: nothing. Returns the number of pixels removed.
int placeEdgesAtHalfContrast(cv::Mat1b& mask, const cv::Mat1f& distance, int reach_px);

/// GrabCut (OpenCV) on the mask's bounding box plus a margin, seeded by the
/// mask: eroded by ring_px = sure object, mask = probable object, a ring of
/// 2 ring_px around it = probable background, the rest = sure background.
/// False (mask unchanged) for a non-BGR image or an empty mask.
bool grabCutRefine(const cv::Mat& image, cv::Mat1b& mask, int iterations, int ring_px);
/// The region grabCutRefine() works on: the mask's bounding box plus a margin of
/// max(2 ring_px, box side / 5), clipped to the image (empty for an empty mask).
cv::Rect grabCutRegion(const cv::Mat1b& mask, int ring_px);

}  // namespace gw

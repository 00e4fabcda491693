#pragma once
// Perception of a large image (a phone's 6000 x 4000 photo) at a working resolution: the
// image is reduced (cv::INTER_AREA, pixel blocks averaged) by the integer factor
// n = round(sqrt(w h / (working_resolution_mp 1e6))) when n >= 2, s = 1 / n (an integer
// factor takes OpenCV's fast block average; images up to 2.25 working_resolution_mp
// megapixels, a 1024 x 1024 view at the default, stay at full resolution), perceived there, and every
// contour, moment and box is mapped back to the full image's pixels,
//   p_full = (p_work + 1/2) / s - 1/2          (pixel centres; the areas' 1/s^2, the central
//                                               moments' 1/s^4, the axis angle unchanged).
// The parameters in pixels are read in full-resolution pixels and converted to working
// pixels (areas s^2, the reference point and the border model's sizes s), except the
// contour smoothing's sigma, which stays in working pixels: a reduced image's contour is
// jagged at its own pixel size. The binary mask, the gray image and the histogram stay at
// working resolution (PerceptionResult::working_scale says so). The grasp points are then
// refined on the full image (grasp/full_resolution.hpp).
#include <opencv2/core.hpp>

#include "perception/object_description.hpp"

namespace gw {

struct PerceptionParams;

/// s = 1 / n, n = round(sqrt(width height / (working_mp 1e6))), when n >= 2; 1 otherwise,
/// when working_mp <= 0 (off) and for an empty image.
double workingScale(cv::Size image, double working_mp);

/// The parameters to perceive the reduced image with (see above).
PerceptionParams workingParams(const PerceptionParams& full, double s);

/// The image reduced by the integer factor n (n >= 2): each n x n block of pixels averaged,
/// out = round(sum / n^2) per channel, equal to cv::resize with cv::INTER_AREA; 8-bit images
/// whose sides are multiples of n (3 <= n <= 16) in one pass over the rows (the block's rows
/// summed column by column), others by cv::resize (n = 2 takes its vectorised 2 x 2 path).
void reduceByBlocks(const cv::Mat& image, int n, cv::Mat& out);

/// Maps an object perceived at scale s to full-resolution pixels (formula above).
void mapToFullResolution(ObjectDescription& obj, double s, cv::Size full_image);

/// A working-resolution point in full-resolution pixels (p_full above), and back.
inline cv::Point2d fullFromWorking(cv::Point2d p, double s) {
  return (p + cv::Point2d(0.5, 0.5)) / s - cv::Point2d(0.5, 0.5);
}
inline cv::Point2d workingFromFull(cv::Point2d p, double s) {
  return (p + cv::Point2d(0.5, 0.5)) * s - cv::Point2d(0.5, 0.5);
}

}  // namespace gw

#pragma once
// A textured floor with known statistics, for the segmentation tests.
#include <opencv2/core.hpp>

namespace gw::test {

/// Textured floor: gray 170, blotches of +-12 (sigma 40 px), pixel noise sigma 4 (seeded).
cv::Mat1f floorImage(cv::Size size, int seed);

/// `gray` (values 0-255) as an 8-bit BGR photo with `tint_bgr` added to every pixel: a colour
/// photograph, not a gray one saved as BGR.
cv::Mat3b tintedPhoto(const cv::Mat1f& gray, const cv::Scalar& tint_bgr);

}  // namespace gw::test

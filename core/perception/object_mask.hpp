#pragma once
// The pixels of one extracted object, as a mask.
#include <opencv2/core.hpp>

#include "perception/object_description.hpp"

namespace gw {

/// Filled mask (255) of one object: its contours (sub-pixel points rounded to
/// pixels) filled with the even-odd rule, so the external contour minus its
/// holes; all 0 for an empty object. Frame: image px, size `size`.
cv::Mat1b objectMask(const ObjectDescription& object, cv::Size size);

}  // namespace gw

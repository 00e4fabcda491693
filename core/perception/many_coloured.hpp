#pragma once
// Auto segmentation's many-coloured check (perception.cpp): whether the gray threshold took a
// many-coloured object for one of its colours alone.
#include <opencv2/core.hpp>
#include <string>

#include "perception/perception.hpp"

namespace gw {

/// "" when the threshold's selected object `selected` (index in r.objects, -1 = none) is whole,
/// else why it is not. The border model (colour distance from the image border, no GrabCut) has
/// a region that holds the threshold's object or lies beside it (within 5 px, after an opening
/// that cuts necks of 4 px), is with it >= 1.25 times its area, and whose rest is a second colour
/// (second_colour.hpp):
///  - read from the bright-object distance for a dark threshold object (brighter parts and other
///    hues, no shadow): isSecondColour();
///  - for a dark threshold object whose rest is darker than the floor too (a two-tone dark
///    object), read from the dark-object distance, where shadows lie: isFarFromTheFloor(), or
///    isSecondColour() with a median at least kDarkPartMinDropLstar below the floor (median x
///    sigma_L: the L* drop of a gray part);
///  - for a bright threshold object, from the auto-polarity border model: isSecondColour().
/// Only colour images (3 channels); "" for others. Tests: SegmentationAuto.*.
std::string partOfALargerObject(const cv::Mat& image, const SegmentationParams& seg,
                                const PerceptionParams& params, const PerceptionResult& r, int selected);

}  // namespace gw

#pragma once
// A textured floor with known statistics, for the segmentation tests.
#include <opencv2/core.hpp>

namespace gw::test {

/// Textured floor: gray 170, blotches of +-12 (sigma 40 px), pixel noise sigma 4 (seeded).
cv::Mat1f floorImage(cv::Size size, int seed);

}  // namespace gw::test

#pragma once
// Minimal GIF (87a/89a) reader for the MPEG-7 silhouettes in ../shared/data
// (OpenCV 4.6 has no GIF codec): first image, palette mapped to gray.
#include <opencv2/core.hpp>
#include <string>

namespace gw::test {

/// 8-bit gray image of the first frame, empty on any error.
cv::Mat1b readGifGray(const std::string& path);

}  // namespace gw::test

#pragma once
// Minimal GIF reader for the tests (OpenCV 4.6 has no GIF decoder): first
// frame only, palette mapped to gray (BT.601 luma). Returns an empty Mat on
// any malformed input (never throws on content).
#include <opencv2/core.hpp>
#include <string>

namespace gw::test {

cv::Mat1b readGifGray(const std::string& path);

}  // namespace gw::test

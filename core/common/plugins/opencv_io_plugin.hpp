#pragma once
// The C entry points of the OpenCV I/O plugins (common/opencv_io.hpp).
// Both sides are built by this project with the same compiler: C++ types pass.
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace cv {
class VideoCapture;
}

extern "C" {
/// libgw_imgcodecs_io.so: cv::imdecode / cv::imencode.
struct GwImageCodecs {
  int version;  ///< kGwOpenCvIoVersion
  void (*decode)(const std::string& bytes, int flags, cv::Mat& out);
  bool (*encode)(const std::string& ext, const cv::Mat& image, std::vector<uchar>& out,
                 const std::vector<int>& params);
};
const GwImageCodecs* gw_image_codecs();

/// libgw_videoio_io.so: new cv::VideoCapture (deleted through its virtual destructor).
struct GwVideoIo {
  int version;
  cv::VideoCapture* (*create)();
};
const GwVideoIo* gw_video_io();
}

inline constexpr int kGwOpenCvIoVersion = 1;

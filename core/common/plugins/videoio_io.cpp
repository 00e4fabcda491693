// Plugin libgw_videoio_io.so: OpenCV's videoio behind gw_video_io().
#include <opencv2/videoio.hpp>

#include "common/plugins/opencv_io_plugin.hpp"

namespace {

cv::VideoCapture* create() { return new cv::VideoCapture(); }

const GwVideoIo kTable{kGwOpenCvIoVersion, &create};

}  // namespace

extern "C" const GwVideoIo* gw_video_io() { return &kTable; }

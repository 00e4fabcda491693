// Plugin libgw_imgcodecs_io.so: OpenCV's imgcodecs behind gw_image_codecs().
#include <opencv2/imgcodecs.hpp>

#include "common/plugins/opencv_io_plugin.hpp"

namespace {

void decode(const std::string& bytes, int flags, cv::Mat& out) {
  const cv::Mat buf(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
  try {
    out = cv::imdecode(buf, flags);
  } catch (const cv::Exception&) {
    out.release();
  }
}

bool encode(const std::string& ext, const cv::Mat& image, std::vector<uchar>& out,
            const std::vector<int>& params) {
  try {
    return cv::imencode(ext, image, out, params);
  } catch (const cv::Exception&) {
    return false;
  }
}

const GwImageCodecs kTable{kGwOpenCvIoVersion, &decode, &encode};

}  // namespace

extern "C" const GwImageCodecs* gw_image_codecs() { return &kTable; }

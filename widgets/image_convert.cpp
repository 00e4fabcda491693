#include "widgets/image_convert.hpp"

#include <opencv2/imgproc.hpp>

namespace gw::widgets {

QImage toQImage(const cv::Mat& mat) {
  if (mat.empty() || mat.depth() != CV_8U) return {};
  switch (mat.channels()) {
    case 1: {
      QImage img(mat.cols, mat.rows, QImage::Format_Grayscale8);
      for (int r = 0; r < mat.rows; ++r)
        std::memcpy(img.scanLine(r), mat.ptr(r), static_cast<size_t>(mat.cols));
      return img;
    }
    case 3: {
      cv::Mat rgb;
      cv::cvtColor(mat, rgb, cv::COLOR_BGR2RGB);
      QImage img(mat.cols, mat.rows, QImage::Format_RGB888);
      for (int r = 0; r < mat.rows; ++r)
        std::memcpy(img.scanLine(r), rgb.ptr(r), static_cast<size_t>(mat.cols) * 3);
      return img;
    }
    case 4: {
      QImage img(mat.cols, mat.rows, QImage::Format_ARGB32);
      for (int r = 0; r < mat.rows; ++r)
        std::memcpy(img.scanLine(r), mat.ptr(r), static_cast<size_t>(mat.cols) * 4);
      return img;
    }
    default:
      return {};
  }
}

}  // namespace gw::widgets

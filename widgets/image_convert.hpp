#pragma once
#include <QImage>
#include <opencv2/core.hpp>

namespace gw::widgets {

/// Deep-copies an 8-bit gray, BGR or BGRA cv::Mat into a QImage (Grayscale8 /
/// RGB888 / ARGB32). Returns a null QImage for an empty or unsupported Mat.
QImage toQImage(const cv::Mat& mat);

}  // namespace gw::widgets

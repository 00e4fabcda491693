#pragma once
// Synthetic benchmark inputs shared by the benchmark programs.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace gw::bench {

/// 640x480 gray image: a dark tilted ellipse-like blob (perimeter ~1000 px)
/// with a notch, on a bright background with mild noise (seeded).
inline const cv::Mat1b& testImage() {
  static const cv::Mat1b img = [] {
    cv::Mat1b m(480, 640, static_cast<uchar>(200));
    cv::ellipse(m, cv::Point(320, 240), cv::Size(200, 122), 20, 0, 360, cv::Scalar(40), cv::FILLED,
                cv::LINE_AA);
    cv::circle(m, cv::Point(320 + 183, 240 + 67), 30, cv::Scalar(200), cv::FILLED, cv::LINE_AA);
    cv::Mat1s noise(m.size());
    cv::RNG rng(12345);
    rng.fill(noise, cv::RNG::NORMAL, 0, 6);
    cv::Mat1s s;
    m.convertTo(s, CV_16S);
    s += noise;
    s.convertTo(m, CV_8U);
    return m;
  }();
  return img;
}

}  // namespace gw::bench

#pragma once
// Synthetic benchmark inputs shared by the benchmark programs.
#include <cstdlib>
#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "../support/phone_photo.hpp"
#include "../support/seeded_noise.hpp"
#include "common/image_file.hpp"

namespace gw::bench {

/// Adds the benchmarks' seeded noise (normal, sigma 6 grey levels) to `m`.
inline void addBenchNoise(cv::Mat1b& m) { test::addSeededNoise(m, 6, 12345); }

/// 640x480 gray image: a dark tilted ellipse-like blob (perimeter ~1000 px)
/// with a notch, on a bright background with mild noise (seeded).
inline const cv::Mat1b& testImage() {
  static const cv::Mat1b img = [] {
    cv::Mat1b m(480, 640, static_cast<uchar>(200));
    cv::ellipse(m, cv::Point(320, 240), cv::Size(200, 122), 20, 0, 360, cv::Scalar(40), cv::FILLED,
                cv::LINE_AA);
    cv::circle(m, cv::Point(320 + 183, 240 + 67), 30, cv::Scalar(200), cv::FILLED, cv::LINE_AA);
    addBenchNoise(m);
    return m;
  }();
  return img;
}

/// 640x480 gray image of the MPEG-7 silhouette `name` (GW_BENCH_SHARED_DATA/mpeg7/name.gif,
/// white object on black): scaled (nearest) to fit 600 x 440 px, centred, dark (40) on a
/// bright (200) background with testImage()'s noise. Empty when the file is absent. With
/// GW_BENCH_WRITE_SILHOUETTE set, also written to that path as PNG (for grasp-cli).
inline cv::Mat1b silhouetteImage(const std::string& name) {
  const std::string path = std::string(GW_BENCH_SHARED_DATA) + "/mpeg7/" + name + ".gif";
  if (!std::filesystem::exists(path)) return {};
  const cv::Mat1b src = readImageFile(path, ImageReadMode::Gray8);
  const double scale = std::min(600.0 / src.cols, 440.0 / src.rows);
  cv::Mat1b small;
  cv::resize(src, small, cv::Size(), scale, scale, cv::INTER_NEAREST);
  cv::Mat1b m(480, 640, static_cast<uchar>(200));
  cv::Mat1b roi = m(cv::Rect((640 - small.cols) / 2, (480 - small.rows) / 2, small.cols, small.rows));
  roi.setTo(40, small > 127);
  addBenchNoise(m);
  if (const char* out = std::getenv("GW_BENCH_WRITE_SILHOUETTE")) cv::imwrite(out, m);
  return m;
}

/// The 6000 x 4000 photo of tests/support/phone_photo.hpp, made once. With
/// GW_BENCH_WRITE_PHOTO set, also written to that path (for grasp-cli search).
inline const cv::Mat3b& photoImage() {
  static const cv::Mat3b img = [] {
    cv::Mat3b m = test::phonePhoto();
    if (const char* out = std::getenv("GW_BENCH_WRITE_PHOTO")) cv::imwrite(out, m);
    return m;
  }();
  return img;
}

}  // namespace gw::bench

#pragma once
// A 6000 x 4000 colour photo of one object on a plain floor (what a phone takes), for the
// full-size photo tests and benchmarks. Header-only: the benchmarks include it without
// linking the test support library.
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "seeded_noise.hpp"

namespace gw::test {

/// Floor BGR (150, 165, 180) with a lighting gradient of +-8 from top to bottom and noise
/// sigma 3 (seeded, cv::RNG 2026); a dark object (BGR 70, 55, 45) of two overlapping
/// anti-aliased ellipses: centre (2700, 2100) px, semi-axes 1100 x 700 px at 25 deg, and
/// centre (3800, 1500) px, semi-axes 520 x 430 px.
inline cv::Mat3b phonePhoto() {
  cv::Mat3b m(4000, 6000);
  for (int v = 0; v < m.rows; ++v) {
    const double g = 8.0 * (2.0 * v / m.rows - 1.0);
    m.row(v).setTo(cv::Scalar(150 + g, 165 + g, 180 + g));
  }
  cv::ellipse(m, cv::Point(2700, 2100), cv::Size(1100, 700), 25, 0, 360, cv::Scalar(70, 55, 45), cv::FILLED,
              cv::LINE_AA);
  cv::ellipse(m, cv::Point(3800, 1500), cv::Size(520, 430), 0, 0, 360, cv::Scalar(70, 55, 45), cv::FILLED,
              cv::LINE_AA);
  addSeededNoise(m, 3, 2026);
  return m;
}

}  // namespace gw::test

#include "support/floor_scene.hpp"

#include <cstdint>
#include <opencv2/imgproc.hpp>

namespace gw::test {

cv::Mat1f floorImage(cv::Size size, int seed) {
  cv::RNG rng(static_cast<std::uint64_t>(seed));
  cv::Mat1f low(size.height / 16, size.width / 16);
  rng.fill(low, cv::RNG::NORMAL, 0, 12);
  cv::Mat1f blotch;
  cv::resize(low, blotch, size, 0, 0, cv::INTER_CUBIC);
  cv::GaussianBlur(blotch, blotch, cv::Size(), 8);
  cv::Mat1f noise(size);
  rng.fill(noise, cv::RNG::NORMAL, 0, 4);
  return 170.0f + blotch + noise;
}

cv::Mat3b tintedPhoto(const cv::Mat1f& gray, const cv::Scalar& tint_bgr) {
  cv::Mat1b g8;
  gray.convertTo(g8, CV_8U);
  cv::Mat3b bgr;
  cv::cvtColor(g8, bgr, cv::COLOR_GRAY2BGR);
  bgr += tint_bgr;
  return bgr;
}

}  // namespace gw::test

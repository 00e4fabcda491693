#pragma once
// Seeded Gaussian noise on an 8-bit test image. Header-only: the benchmarks include it without
// linking the test support library.
#include <cstdint>
#include <opencv2/core.hpp>

namespace gw::test {

/// Adds normal noise N(0, sigma) grey levels to every channel of the 8-bit image `m`, drawn
/// from cv::RNG(seed) in 16-bit signed and saturated back to 8 bits (reproducible for a seed).
inline void addSeededNoise(cv::Mat& m, double sigma, std::uint64_t seed) {
  CV_Assert(m.depth() == CV_8U);
  cv::Mat noise(m.size(), CV_MAKETYPE(CV_16S, m.channels()));
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0, sigma);
  cv::Mat sum;
  m.convertTo(sum, CV_16S);
  sum += noise;
  sum.convertTo(m, CV_8U);
}

}  // namespace gw::test

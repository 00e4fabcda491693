// smoothClosedContour (contour_ops.hpp) against a point-by-point circular convolution:
// the same sums in the same order, so equal to the last bit, on random 8-connected chains,
// every kernel radius from 1 to one that exceeds the contour (the wrapping path).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "perception/contour_ops.hpp"

namespace gw {
namespace {

std::vector<cv::Point2d> referenceSmoothing(const std::vector<cv::Point2d>& in, double sigma_px) {
  const auto n = static_cast<std::ptrdiff_t>(in.size());
  const int radius = static_cast<int>(std::ceil(3.0 * sigma_px));
  std::vector<double> k(static_cast<std::size_t>(2 * radius + 1));
  double ks = 0;
  for (int j = -radius; j <= radius; ++j)
    ks += k[static_cast<std::size_t>(j + radius)] = std::exp(-0.5 * j * j / (sigma_px * sigma_px));
  for (double& w : k) w /= ks;
  std::vector<cv::Point2d> out(in.size());
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    double su = 0, sv = 0;
    for (int j = -radius; j <= radius; ++j) {
      const std::ptrdiff_t q = ((i + j) % n + n) % n;
      su += k[static_cast<std::size_t>(j + radius)] * in[static_cast<std::size_t>(q)].x;
      sv += k[static_cast<std::size_t>(j + radius)] * in[static_cast<std::size_t>(q)].y;
    }
    out[static_cast<std::size_t>(i)] = {su, sv};
  }
  return out;
}

/// A random 8-connected walk of `n` points (pixel coordinates, as borders are).
std::vector<cv::Point2d> randomChain(std::size_t n, std::mt19937& rng) {
  static const int du[8] = {1, 1, 0, -1, -1, -1, 0, 1}, dv[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  std::uniform_int_distribution<int> turn(-1, 1), start(0, 7);
  std::vector<cv::Point2d> c;
  int dir = start(rng), u = 300, v = 200;
  for (std::size_t i = 0; i < n; ++i) {
    c.emplace_back(u, v);
    dir = (dir + turn(rng) + 8) % 8;
    u += du[dir];
    v += dv[dir];
  }
  return c;
}

TEST(ContourSmoothing, EqualsPointByPointConvolutionBitForBit) {
  std::mt19937 rng(7);
  for (std::size_t n : {3u, 5u, 7u, 8u, 13u, 64u, 255u, 1000u, 4097u}) {
    for (double sigma : {0.3, 1.0, 1.5, 2.0, 3.7, 10.0}) {
      SCOPED_TRACE(testing::Message() << "n " << n << " sigma " << sigma);
      const std::vector<cv::Point2d> c = randomChain(n, rng);
      std::vector<cv::Point2d> got;
      smoothClosedContour(c, sigma, got);
      const std::vector<cv::Point2d> want = referenceSmoothing(c, sigma);
      ASSERT_EQ(got.size(), want.size());
      for (std::size_t i = 0; i < n; ++i) {
        ASSERT_EQ(got[i].x, want[i].x) << "point " << i;
        ASSERT_EQ(got[i].y, want[i].y) << "point " << i;
      }
    }
  }
}

TEST(ContourSmoothing, AStraightLineStaysPutAwayFromItsEnds) {
  // A closed "line" there and back: interior points of each leg keep their v exactly.
  std::vector<cv::Point2d> c;
  for (int u = 0; u < 100; ++u) c.emplace_back(u, 10);
  for (int u = 99; u >= 0; --u) c.emplace_back(u, 11);
  std::vector<cv::Point2d> s;
  smoothClosedContour(c, 1.0, s);
  for (std::size_t i = 10; i < 90; ++i) {
    EXPECT_NEAR(s[i].y, 10.0, 1e-12);
    EXPECT_NEAR(s[i].x, c[i].x, 1e-12);
  }
}

}  // namespace
}  // namespace gw

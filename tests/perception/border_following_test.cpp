// Border following (Suzuki & Abe 1985): known answers on small masks, and a
// differential test against cv::findContours (RETR_CCOMP, CHAIN_APPROX_NONE), the
// reference implementation, on random masks of many sizes, densities and structures.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "perception/border_following.hpp"
#include "perception/chain_code.hpp"

namespace gw {
namespace {

using Contours = std::vector<std::vector<cv::Point>>;

void reference(const cv::Mat1b& mask, Contours& contours, std::vector<cv::Vec4i>& hierarchy) {
  cv::findContours(mask, contours, hierarchy, cv::RETR_CCOMP, cv::CHAIN_APPROX_NONE);
}

/// Equal contours (point for point) and hierarchy; on a difference, says where.
void expectSameAsOpenCv(const cv::Mat1b& mask) {
  Contours want, got;
  std::vector<cv::Vec4i> want_h, got_h;
  reference(mask, want, want_h);
  followBorders(mask, got, got_h);
  ASSERT_EQ(got.size(), want.size());
  ASSERT_EQ(got_h.size(), want_h.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    SCOPED_TRACE("contour " + std::to_string(i));
    ASSERT_EQ(got[i], want[i]);
    ASSERT_EQ(got_h[i], want_h[i]);
  }
}

TEST(ChainCode, StepsAndCodesAreInverseAndTurnCounterClockwiseOnScreen) {
  for (int k = 0; k < 8; ++k) EXPECT_EQ(chainCode(kChainDu[k], kChainDv[k]), k);
  EXPECT_EQ(chainCode(0, 0), -1);
  EXPECT_EQ(chainCode(2, 0), -1);
  EXPECT_EQ(chainCode(1, -1), 1);  // north-east: v points down, so up is v - 1
  EXPECT_EQ(chainCode(0, 1), 6);   // south
}

TEST(BorderFollowing, RectangleStartsTopLeftAndRunsDownFirst) {
  cv::Mat1b m(5, 8, uchar(0));
  m(cv::Rect(2, 1, 3, 2)).setTo(255);  // u 2..4, v 1..2
  Contours c;
  std::vector<cv::Vec4i> h;
  followBorders(m, c, h);
  ASSERT_EQ(c.size(), 1u);
  const std::vector<cv::Point> want{{2, 1}, {2, 2}, {3, 2}, {4, 2}, {4, 1}, {3, 1}};
  EXPECT_EQ(c[0], want);
  EXPECT_EQ(h[0], cv::Vec4i(-1, -1, -1, -1));
}

TEST(BorderFollowing, RingHasItsHoleAsChildAndAnIslandInsideIsOuterAgain) {
  cv::Mat1b m(20, 20, uchar(0));
  m(cv::Rect(2, 2, 16, 16)).setTo(255);
  m(cv::Rect(5, 5, 10, 10)).setTo(0);  // the hole
  m(cv::Rect(9, 9, 2, 2)).setTo(255);  // an island in it
  Contours c;
  std::vector<cv::Vec4i> h;
  followBorders(m, c, h);
  ASSERT_EQ(c.size(), 3u);
  // Last found first: the island, then the ring, then the ring's hole.
  EXPECT_EQ(c[0].front(), cv::Point(9, 9));
  EXPECT_EQ(h[0], cv::Vec4i(1, -1, -1, -1));
  EXPECT_EQ(c[1].front(), cv::Point(2, 2));
  EXPECT_EQ(h[1], cv::Vec4i(-1, 0, 2, -1));
  EXPECT_EQ(c[2].front(), cv::Point(4, 5));  // the foreground pixel left of the hole's first pixel
  EXPECT_EQ(h[2], cv::Vec4i(-1, -1, -1, 1));
  expectSameAsOpenCv(m);
}

TEST(BorderFollowing, DegenerateMasks) {
  EXPECT_NO_FATAL_FAILURE(expectSameAsOpenCv(cv::Mat1b(1, 1, uchar(255))));
  EXPECT_NO_FATAL_FAILURE(expectSameAsOpenCv(cv::Mat1b(1, 7, uchar(255))));
  EXPECT_NO_FATAL_FAILURE(expectSameAsOpenCv(cv::Mat1b(9, 1, uchar(3))));
  EXPECT_NO_FATAL_FAILURE(expectSameAsOpenCv(cv::Mat1b(6, 6, uchar(0))));
  EXPECT_NO_FATAL_FAILURE(expectSameAsOpenCv(cv::Mat1b(33, 47, uchar(1))));
  cv::Mat1b checker(17, 23);
  for (int v = 0; v < checker.rows; ++v)
    for (int u = 0; u < checker.cols; ++u) checker(v, u) = (u + v) % 2 ? 255 : 0;
  EXPECT_NO_FATAL_FAILURE(expectSameAsOpenCv(checker));
  Contours c;
  std::vector<cv::Vec4i> h{{1, 2, 3, 4}};
  followBorders(cv::Mat1b(), c, h);
  EXPECT_TRUE(c.empty());
  EXPECT_TRUE(h.empty());
}

TEST(BorderFollowing, ViewOfALargerImageIsFollowedInItsOwnFrame) {
  cv::Mat1b big(40, 60, uchar(255));
  big(cv::Rect(10, 10, 30, 15)).setTo(0);
  big(cv::Rect(15, 12, 5, 5)).setTo(200);
  const cv::Mat1b view = big(cv::Rect(8, 8, 40, 20));  // not continuous
  expectSameAsOpenCv(view);
}

/// size, foreground density, structure (0: pixel noise, 1: blurred noise = blobs with
/// holes, 2: random shapes with holes and thin lines), seed.
using Case = std::tuple<cv::Size, double, int, int>;

cv::Mat1b randomMask(const Case& c) {
  const auto [size, density, structure, seed] = c;
  std::mt19937 rng(static_cast<unsigned>(seed));
  cv::Mat1b m(size, uchar(0));
  if (structure == 2) {
    std::uniform_int_distribution<int> u(0, size.width - 1), v(0, size.height - 1);
    std::uniform_int_distribution<int> r(1, std::max(2, std::min(size.width, size.height) / 4));
    const int shapes = std::max(1, static_cast<int>(density * 40));
    for (int k = 0; k < shapes; ++k) {
      const cv::Scalar colour(k % 3 == 2 ? 0 : 255);
      if (k % 4 == 3)
        cv::line(m, {u(rng), v(rng)}, {u(rng), v(rng)}, colour, 1, cv::LINE_8);
      else
        cv::circle(m, {u(rng), v(rng)}, r(rng), colour, k % 5 == 4 ? 1 : cv::FILLED, cv::LINE_8);
    }
    return m;
  }
  cv::Mat1f noise(size);
  cv::RNG cv_rng(static_cast<std::uint64_t>(seed));
  cv_rng.fill(noise, cv::RNG::UNIFORM, 0.0, 1.0);
  if (structure == 1) {
    cv::GaussianBlur(noise, noise, cv::Size(), 2.0);
    double lo = 0, hi = 1;
    cv::minMaxLoc(noise, &lo, &hi);
    noise = (noise - lo) / std::max(1e-9, hi - lo);
  }
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x)
      m(y, x) = noise(y, x) < density ? static_cast<uchar>(1 + (x * 7 + y) % 255) : 0;
  return m;
}

class BorderFollowingVsOpenCv : public ::testing::TestWithParam<Case> {};

TEST_P(BorderFollowingVsOpenCv, SameContoursAndHierarchy) {
  const Case c = GetParam();
  SCOPED_TRACE(cv::format("%dx%d density %.2f structure %d seed %d", std::get<0>(c).width,
                          std::get<0>(c).height, std::get<1>(c), std::get<2>(c), std::get<3>(c)));
  expectSameAsOpenCv(randomMask(c));
}

INSTANTIATE_TEST_SUITE_P(RandomMasks, BorderFollowingVsOpenCv,
                         ::testing::Combine(::testing::Values(cv::Size(1, 40), cv::Size(13, 7),
                                                              cv::Size(64, 48), cv::Size(201, 157),
                                                              cv::Size(640, 480)),
                                            ::testing::Values(0.05, 0.3, 0.5, 0.7, 0.95),
                                            ::testing::Values(0, 1, 2), ::testing::Values(1, 2)));

}  // namespace
}  // namespace gw

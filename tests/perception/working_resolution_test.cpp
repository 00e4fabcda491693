// Perception at reduced resolutions: the coarse-to-fine graph cut (perception/floor_cut_coarse.hpp)
// against the one-level cut of the same energy, and the block reduction of large images
// (perception/working_resolution.hpp) against OpenCV's area interpolation.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "perception/floor_cut_coarse.hpp"
#include "perception/floor_model.hpp"
#include "perception/working_resolution.hpp"
#include "support/floor_scene.hpp"

namespace gw::coarse_cut_test {

double iouOf(const cv::Mat1b& a, const cv::Mat1b& b) {
  return static_cast<double>(cv::countNonZero(a & b)) / std::max(1, cv::countNonZero(a | b));
}

/// 800 x 600 textured floor (floor_scene.hpp, tinted) with a dark ellipse, a white bar 3 px wide
/// and a small bright disc; BGR.
cv::Mat3b scene() {
  cv::Mat1f gray = test::floorImage(cv::Size(800, 600), 11);
  cv::ellipse(gray, cv::Point(300, 280), cv::Size(150, 80), 25, 0, 360, cv::Scalar(60), cv::FILLED);
  cv::rectangle(gray, cv::Rect(520, 100, 3, 380), cv::Scalar(250), cv::FILLED);
  cv::circle(gray, cv::Point(650, 480), 9, cv::Scalar(245), cv::FILLED);
  return test::tintedPhoto(gray, cv::Scalar(0, 2, 5));
}

struct Cut {
  cv::Mat1b one_level, coarse;
};

Cut cutBoth(const cv::Mat3b& image, double coarse_mp) {
  const FloorModel m = fitFloorModel(image, FloorModelParams{}, 2.5);
  FloorCutParams p;
  p.coarse_resolution_mp = 0;
  Cut c;
  c.one_level = cutObjects(m.distance, m.lab, p);
  p.coarse_resolution_mp = coarse_mp;
  c.coarse = cutObjects(m.distance, m.lab, p);
  return c;
}

class CoarseToFine : public ::testing::TestWithParam<double> {};

TEST_P(CoarseToFine, MatchesTheOneLevelCutOnTheObjectsOutlines) {
  const Cut c = cutBoth(scene(), GetParam());
  ASSERT_GT(cv::countNonZero(c.one_level), 15000);
  EXPECT_GT(iouOf(c.one_level, c.coarse), 0.99) << "coarse level " << GetParam() << " MP";
  // The 3 px bar and the 9 px disc are kept.
  EXPECT_GT(cv::countNonZero(c.coarse(cv::Rect(518, 120, 7, 340))), 900);
  EXPECT_GT(cv::countNonZero(c.coarse(cv::Rect(640, 470, 20, 20))), 200);
}

// 800 x 600 = 0.48 MP: blocks of 2, 3 and 4 px.
INSTANTIATE_TEST_SUITE_P(Levels, CoarseToFine, ::testing::Values(0.12, 0.05, 0.03));

TEST(CoarseToFine, BlockSideFollowsTheCoarseResolution) {
  EXPECT_EQ(cutCoarseFactor(cv::Size(1024, 1024), 0.0625), 4);
  EXPECT_EQ(cutCoarseFactor(cv::Size(1200, 800), 0.0625), 4);
  EXPECT_EQ(cutCoarseFactor(cv::Size(400, 300), 0.0625), 1);  // below 2.25 x the coarse level
  EXPECT_EQ(cutCoarseFactor(cv::Size(1024, 1024), FloorCutParams{}.coarse_resolution_mp), 2);  // the default
  EXPECT_EQ(cutCoarseFactor(cv::Size(1024, 1024), 0), 1);
}

TEST(CoarseToFine, AnImageWithoutObjectsGivesAnEmptyMask) {
  cv::Mat1f gray = test::floorImage(cv::Size(640, 480), 3);
  cv::Mat1b g8;
  gray.convertTo(g8, CV_8U);
  cv::Mat3b bgr;
  cv::cvtColor(g8, bgr, cv::COLOR_GRAY2BGR);
  const Cut c = cutBoth(bgr, 0.02);
  EXPECT_LT(cv::countNonZero(c.coarse), 200);
}

struct Reduction {
  int factor, channels;
};

class BlockReduction : public ::testing::TestWithParam<Reduction> {};

TEST_P(BlockReduction, EqualsOpenCvsAreaInterpolation) {
  const auto [n, ch] = GetParam();
  cv::Mat image(n * 37, n * 53, CV_8UC(ch));
  cv::RNG rng(5);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  cv::Mat ours, theirs;
  reduceByBlocks(image, n, ours);
  cv::resize(image, theirs, cv::Size(), 1.0 / n, 1.0 / n, cv::INTER_AREA);
  ASSERT_EQ(ours.size(), theirs.size());
  EXPECT_EQ(cv::norm(ours, theirs, cv::NORM_INF), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Factors, BlockReduction,
                         ::testing::Values(Reduction{2, 1}, Reduction{3, 3}, Reduction{5, 3}, Reduction{5, 4},
                                           Reduction{8, 1}, Reduction{16, 3}, Reduction{17, 3}));

}  // namespace gw::coarse_cut_test

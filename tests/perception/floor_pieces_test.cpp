// The object assembly after the cut (perception/floor_pieces.hpp) on masks with known answers:
// pieces within the gap g become one silhouette through bridges as wide as the thinner piece;
// pieces farther apart, or g = 0, leave the mask as it was.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "perception/floor_pieces.hpp"

namespace gw {
namespace {

int piecesOf(const cv::Mat1b& mask) {
  cv::Mat1i labels;
  return cv::connectedComponents(mask, labels, 8, CV_32S) - 1;
}

/// A bar 10 px wide (rows 95-104) from u = 20 to 119, a gap of `gap` px, then from 120 + gap on.
cv::Mat1b brokenBar(int gap) {
  cv::Mat1b m = cv::Mat1b::zeros(200, 300);
  cv::rectangle(m, cv::Rect(20, 95, 100, 10), cv::Scalar(255), cv::FILLED);
  cv::rectangle(m, cv::Rect(120 + gap, 95, 100, 10), cv::Scalar(255), cv::FILLED);
  return m;
}

TEST(FloorPieces, ABarBrokenByLessThanTheGapComesOutWholeAndAsWideAsTheBar) {
  cv::Mat1b m = brokenBar(6);
  const std::vector<PieceBridge> b = pieceBridges(m, {.join_gap_px = 8});
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0].gap_px, 7.0, 1e-9);  // from u = 119 to u = 126
  EXPECT_EQ(b[0].width_px, 8);          // 2 r, r = 5 (the bar's half width), capped at g = 8
  EXPECT_EQ(joinNearbyPieces(m, {.join_gap_px = 16}), 1);
  EXPECT_EQ(piecesOf(m), 1);
  // The bridge fills the gap and stays within the bar's rows (square ends, no spill).
  cv::Mat1b whole = cv::Mat1b::zeros(m.size());
  cv::rectangle(whole, cv::Rect(20, 95, 206, 10), cv::Scalar(255), cv::FILLED);
  EXPECT_EQ(cv::countNonZero(m != whole), 0);
}

TEST(FloorPieces, PiecesFartherApartThanTheGapStaySeparate) {
  for (const int g : {0, 4, 6}) {
    cv::Mat1b m = brokenBar(6);
    const cv::Mat1b before = m.clone();
    EXPECT_EQ(joinNearbyPieces(m, {.join_gap_px = g}), 0) << "g = " << g;
    EXPECT_EQ(cv::countNonZero(m != before), 0) << "g = " << g;
    EXPECT_EQ(piecesOf(m), 2);
  }
}

TEST(FloorPieces, AGroupIsJoinedAlongItsShortestLinksOnly) {
  // Three discs in a row, 10 px gaps, and a fourth 60 px away: one chain of two bridges (not
  // the long link from the first disc to the third), the far disc untouched.
  cv::Mat1b m = cv::Mat1b::zeros(200, 400);
  for (const int u : {40, 90, 140}) cv::circle(m, cv::Point(u, 100), 20, cv::Scalar(255), cv::FILLED);
  cv::circle(m, cv::Point(260, 100), 20, cv::Scalar(255), cv::FILLED);
  const std::vector<PieceBridge> b = pieceBridges(m, {.join_gap_px = 20});
  ASSERT_EQ(b.size(), 2u);
  for (const PieceBridge& x : b) EXPECT_LT(x.gap_px, 12.0);
  joinNearbyPieces(m, {.join_gap_px = 20});
  EXPECT_EQ(piecesOf(m), 2);
}

TEST(FloorPieces, AThinPieceGetsAThinBridge) {
  // A 2 px wire ending 5 px from a disc of radius 30: the bridge is the wire's width, not the disc's.
  cv::Mat1b m = cv::Mat1b::zeros(200, 300);
  cv::circle(m, cv::Point(200, 100), 30, cv::Scalar(255), cv::FILLED);
  cv::rectangle(m, cv::Rect(60, 100, 105, 2), cv::Scalar(255), cv::FILLED);  // u 60-164, disc from 170
  const std::vector<PieceBridge> b = pieceBridges(m, {.join_gap_px = 30});
  ASSERT_EQ(b.size(), 1u);
  EXPECT_LE(b[0].width_px, 2);
  const int before = cv::countNonZero(m);
  joinNearbyPieces(m, {.join_gap_px = 30});
  EXPECT_EQ(piecesOf(m), 1);
  EXPECT_LE(cv::countNonZero(m) - before, 40);  // a 60 px disc's bridge would add hundreds
}

TEST(FloorPieces, APieceCutByTheBorderIsNotJoinedToAWholeOne) {
  // A block cut by the left border 10 px from a whole disc: both stay; two pieces both cut by
  // the border and 6 px apart are joined.
  cv::Mat1b m = cv::Mat1b::zeros(200, 300);
  cv::rectangle(m, cv::Rect(0, 20, 60, 40), cv::Scalar(255), cv::FILLED);
  cv::circle(m, cv::Point(90, 40), 20, cv::Scalar(255), cv::FILLED);  // from u = 70
  EXPECT_TRUE(pieceBridges(m, {.join_gap_px = 20}).empty());
  cv::rectangle(m, cv::Rect(0, 120, 60, 40), cv::Scalar(255), cv::FILLED);
  cv::rectangle(m, cv::Rect(0, 166, 60, 34), cv::Scalar(255), cv::FILLED);
  EXPECT_EQ(pieceBridges(m, {.join_gap_px = 20}).size(), 1u);
}

}  // namespace
}  // namespace gw

// FrameHistory: the byte estimate of a result, trimming by frame count and byte
// budget, re-runs replacing their frame, revisions.
#include <gtest/gtest.h>

#include "pipeline/frame_history.hpp"

namespace gw {
namespace {

/// A result of frame `index` holding a rows x cols gray left image (1 byte per pixel).
FramePtr frame(int index, int rows = 10, int cols = 10, bool reprocessed = false) {
  auto f = std::make_shared<FrameResult>();
  f->frame_index = index;
  f->reprocessed = reprocessed;
  f->left_gray = cv::Mat(rows, cols, CV_8U, cv::Scalar(0));
  return f;
}

TEST(FrameHistoryBytes, CountsImagesContoursCurvatureAndGrasps) {
  FrameResult f;
  EXPECT_EQ(estimateFrameBytes(f), sizeof(FrameResult));
  f.left_gray = cv::Mat(50, 100, CV_8U);
  f.right_gray = cv::Mat(50, 100, CV_16U);
  EXPECT_EQ(estimateFrameBytes(f), sizeof(FrameResult) + 5000 + 10000);
  ObjectDescription o;
  Contour c;
  c.points.assign(10, cv::Point2d(1, 2));
  c.reference = {0, 5};
  o.contours.push_back(c);
  f.left_perception.objects.push_back(o);
  f.left_perception.binarization.mask = cv::Mat(50, 100, CV_8U);
  f.left_perception.binarization.histogram.assign(256, 0);
  f.left_search.curvature_deg.push_back(std::vector<double>(7, 1.0));
  f.left_search.grasps.resize(3);
  const std::size_t expected = sizeof(FrameResult) + 5000 + 10000 + 10 * sizeof(cv::Point2d) +
                               2 * sizeof(int) + 5000 + 256 * 12 + 7 * sizeof(double) + 3 * sizeof(Grasp);
  EXPECT_EQ(estimateFrameBytes(f), expected);
}

TEST(FrameHistoryBytes, CountsTheColourImageAndTheFloorModelsImages) {
  FrameResult f;
  f.left_colour = cv::Mat(50, 100, CV_8UC3);
  FloorModel& fm = f.left_perception.segmentation.floor.model;
  fm.distance = cv::Mat1f(50, 100);
  fm.floor_lab = cv::Mat3f(50, 100);
  f.left_perception.walls.top_outline_px.assign(4, cv::Point2d(1, 1));
  EXPECT_EQ(estimateFrameBytes(f), sizeof(FrameResult) + 15000 + 20000 + 60000 + 4 * sizeof(cv::Point2d));
}

TEST(FrameHistory, KeepsAtMostMaxFramesDroppingTheOldest) {
  FrameHistory h;
  h.setBudget(1u << 30, 3);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(h.add(frame(i), 0), std::min(i, 2));
  ASSERT_EQ(h.size(), 3);
  EXPECT_EQ(h.front()->frame_index, 2);
  EXPECT_EQ(h.back()->frame_index, 4);
  EXPECT_EQ(h.find(3), 1);
  EXPECT_EQ(h.find(1), -1);
  EXPECT_EQ(h.bytes(), 3 * estimateFrameBytes(*frame(0)));
}

TEST(FrameHistory, ByteBudgetDropsOldFramesButKeepsTheNewest) {
  const std::size_t one = estimateFrameBytes(*frame(0, 100, 100));
  FrameHistory h;
  h.setBudget(2 * one + one / 2, 100);  // room for two such frames
  for (int i = 0; i < 4; ++i) h.add(frame(i, 100, 100), 0);
  EXPECT_EQ(h.size(), 2);
  EXPECT_EQ(h.front()->frame_index, 2);
  // A single frame over the whole budget is still kept (the newest always is).
  h.add(frame(4, 400, 400), 0);
  EXPECT_EQ(h.size(), 1);
  EXPECT_EQ(h.back()->frame_index, 4);
  EXPECT_EQ(h.bytes(), estimateFrameBytes(*frame(4, 400, 400)));
}

TEST(FrameHistory, ReRunReplacesItsFrameAndRecordsTheRevision) {
  FrameHistory h;
  for (int i = 0; i < 4; ++i) h.add(frame(i), 1);
  const FramePtr rerun = frame(1, 20, 20, true);
  EXPECT_EQ(h.add(rerun, 2), 1);
  ASSERT_EQ(h.size(), 4);
  EXPECT_EQ(h.at(1), rerun);
  EXPECT_EQ(h.revisionAt(1), 2);
  EXPECT_EQ(h.revisionAt(2), 1);
  EXPECT_EQ(h.bytes(), 3 * estimateFrameBytes(*frame(0)) + estimateFrameBytes(*rerun));
  // A re-run of a frame that is no longer kept is appended.
  EXPECT_EQ(h.add(frame(9, 10, 10, true), 2), 4);
  h.clear();
  EXPECT_TRUE(h.empty());
  EXPECT_EQ(h.bytes(), 0u);
}

TEST(FrameHistory, MaxFramesIsAtLeastOne) {
  FrameHistory h;
  h.setBudget(1u << 20, 0);
  EXPECT_EQ(h.maxFrames(), 1);
  h.add(frame(0), 0);
  h.add(frame(1), 0);
  EXPECT_EQ(h.size(), 1);
}

}  // namespace
}  // namespace gw

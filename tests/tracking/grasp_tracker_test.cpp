// Tracking along synthetic rasterized sequences (algorithm 5.2).
#include <gtest/gtest.h>

#include <random>

#include "support/test_support.hpp"
#include "tracking/grasp_tracker.hpp"
#include "tracking/method_case_name.hpp"
#include "tracking_fixtures.hpp"

namespace gw {
namespace {

// A bar with a bump on one side: asymmetric, with flat parallel sides to grasp.
std::vector<cv::Point2d> bar() {
  return {{-100, -25}, {-20, -25}, {-10, -40}, {20, -40}, {30, -25}, {100, -25}, {100, 25}, {-100, 25}};
}

cv::Matx33d pose(double x, double y, double angle_deg, double s = 1.0) {
  const double a = angle_deg * CV_PI / 180;
  return {s * std::cos(a), -s * std::sin(a), x, s * std::sin(a), s * std::cos(a), y, 0, 0, 1};
}

ObjectDescription render(const cv::Matx33d& t, const std::vector<cv::Point2d>& shape = bar()) {
  return test::describeMask(test::drawPolygon({640, 480}, test::apply(t, shape)));
}

struct Counts {
  int new_grasp = 0, tracked = 0, from_window = 0, unstable = 0, lost = 0;
  void add(TrackingStatus s) {
    switch (s) {
      case TrackingStatus::NewGrasp:
        ++new_grasp;
        break;
      case TrackingStatus::Tracked:
        ++tracked;
        break;
      case TrackingStatus::FromWindow:
        ++from_window;
        break;
      case TrackingStatus::Unstable:
        ++unstable;
        break;
      case TrackingStatus::Lost:
        ++lost;
        break;
    }
  }
};

class TrackerMethods : public ::testing::TestWithParam<std::pair<TranslationMethod, HomographyReference>> {};

TEST_P(TrackerMethods, FollowsAMovingObject) {
  TrackingParams tp;
  tp.method = GetParam().first;
  tp.homography_reference = GetParam().second;
  GraspTracker tracker(tp);
  Counts n;
  GraspPoints first;
  cv::Matx33d t0 = pose(300, 240, 10);
  std::vector<double> err;
  for (int f = 0; f < 12; ++f) {
    SCOPED_TRACE(f);
    const auto t = pose(300 + 6 * f, 240 - 3 * f, 10 + 4 * f, 1.0 + 0.01 * f);
    GraspSearchResult search;
    const auto r = tracker.update(render(t), &search);
    n.add(r.status);
    ASSERT_TRUE(r.has_grasp) << r.message;
    if (f == 0) {
      ASSERT_EQ(r.status, TrackingStatus::NewGrasp) << r.message;
      EXPECT_TRUE(r.searched);
      EXPECT_FALSE(search.grasps.empty());
      first = GraspPoints{r.grasp.p1_loc, r.grasp.p2_loc, r.grasp.p1_px, r.grasp.p2_px};
      continue;
    }
    // The grasp follows the object: the first grasp moved by the known motion.
    const auto m = t * t0.inv();
    err.push_back(cv::norm(r.grasp.p1_px - test::apply(m, first.p1_px)));
    err.push_back(cv::norm(r.grasp.p2_px - test::apply(m, first.p2_px)));
    if (r.status != TrackingStatus::Tracked) std::cout << "  frame " << f << ": " << r.message << "\n";
    EXPECT_LE(r.window.size(), 2u);
  }
  std::cout << name(tp.method) << "/" << name(tp.homography_reference) << ": tracked " << n.tracked
            << ", new " << n.new_grasp << ", unstable " << n.unstable << ", median error "
            << test::median(err) << " px\n";
  EXPECT_GE(n.tracked, 9);
  EXPECT_LT(test::median(err), 3.0);
}

INSTANTIATE_TEST_SUITE_P(
    Methods, TrackerMethods,
    ::testing::Values(std::pair{TranslationMethod::Moments, HomographyReference::First},
                      std::pair{TranslationMethod::Homography, HomographyReference::First},
                      std::pair{TranslationMethod::Homography, HomographyReference::Previous}),
    test::methodCaseName);

TEST(GraspTracker, NoObjectIsLostAndTheWindowSurvives) {
  GraspTracker tracker;
  EXPECT_EQ(tracker.update(render(pose(300, 240, 0))).status, TrackingStatus::NewGrasp);
  const auto lost = tracker.update(ObjectDescription{});
  EXPECT_EQ(lost.status, TrackingStatus::Lost);
  EXPECT_FALSE(lost.has_grasp);
  EXPECT_EQ(lost.window.size(), 1u);
  EXPECT_EQ(tracker.update(render(pose(305, 240, 3))).status, TrackingStatus::Tracked);
  tracker.reset();
  EXPECT_TRUE(tracker.window().empty());
}

TEST(GraspTracker, KeepsTheLastGraspFlaggedUnstableWhenNothingApplies) {
  TrackingParams tp;
  tp.grasp_tolerance = 0;
  GraspTracker tracker(tp);
  ASSERT_EQ(tracker.update(render(pose(300, 240, 0))).status, TrackingStatus::NewGrasp);
  // An equilateral triangle: no parallel sides, so no stable grasp anywhere.
  const std::vector<cv::Point2d> tri{{0, -80}, {69.3, 40}, {-69.3, 40}};
  const auto r = tracker.update(render(pose(300, 240, 0), tri));
  EXPECT_TRUE(r.searched);
  EXPECT_EQ(r.status, TrackingStatus::Unstable) << r.message;
  EXPECT_TRUE(r.has_grasp);
  EXPECT_GT(r.grasp.eval.failed_count, 0);
  EXPECT_NE(r.message.find("unstable"), std::string::npos);
}

TEST(GraspTracker, FirstObjectWithoutStableGraspIsLost) {
  GraspTracker tracker;
  const std::vector<cv::Point2d> tri{{0, -80}, {69.3, 40}, {-69.3, 40}};
  const auto r = tracker.update(render(pose(300, 240, 0), tri));
  EXPECT_EQ(r.status, TrackingStatus::Lost);
  EXPECT_TRUE(r.searched);
  EXPECT_TRUE(tracker.window().empty());
}

TEST(ExternalTracking, TranslatesTheLeftGraspToTheRightImage) {
  GraspTracker tracker;
  const auto left = tracker.update(render(pose(320, 240, 15)));
  ASSERT_TRUE(left.has_grasp);
  const auto right_obj = render(pose(280, 240, 15));  // disparity of 40 px
  MomentsTranslator tr;
  const auto ext = trackExternal(left, right_obj, tr, GraspParams{}, 1);
  ASSERT_TRUE(ext.has_grasp) << ext.message;
  EXPECT_EQ(ext.status, TrackingStatus::Tracked);
  EXPECT_LT(cv::norm(ext.grasp.p1_px - (left.grasp.p1_px - cv::Point2d(40, 0))), 2.0);
  EXPECT_LT(cv::norm(ext.grasp.p2_px - (left.grasp.p2_px - cv::Point2d(40, 0))), 2.0);
  EXPECT_EQ(trackExternal(TrackingResult{}, right_obj, tr, GraspParams{}, 1).status, TrackingStatus::Lost);
}

}  // namespace
}  // namespace gw

namespace gw {
namespace {

TEST(GraspTracker, CopiesAreIndependentSnapshots) {
  GraspTracker a;
  a.update(render(pose(300, 240, 0)));
  GraspTracker b = a;  // snapshot
  a.update(ObjectDescription{});
  a.reset();
  EXPECT_TRUE(a.window().empty());
  ASSERT_EQ(b.window().size(), 1u);
  EXPECT_EQ(b.update(render(pose(304, 242, 2))).status, TrackingStatus::Tracked);
}

}  // namespace
}  // namespace gw

// GraspTracker::reselectNext: the next update searches anew instead of applying the window,
// and the grasps of the window (the one applied last, found unfit by the caller, and those
// left before it) leave it: the new grasp is the only entry.
#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "tracking/grasp_tracker.hpp"
#include "tracking_fixtures.hpp"

namespace gw {
namespace {

ObjectDescription bumpedBar() {
  const std::vector<cv::Point2d> shape = {{200, 215}, {280, 215}, {290, 200}, {320, 200},
                                          {330, 215}, {400, 215}, {400, 265}, {200, 265}};
  return test::describeMask(test::drawPolygon({640, 480}, shape));
}

TEST(Reselect, TheNextUpdateSearchesAnewAndTheUnfitGraspLeavesTheWindow) {
  const ObjectDescription obj = bumpedBar();
  GraspTracker tracker;
  const TrackingResult first = tracker.update(obj);
  ASSERT_EQ(first.status, TrackingStatus::NewGrasp) << first.message;
  const TrackingResult tracked = tracker.update(obj);
  EXPECT_EQ(tracked.status, TrackingStatus::Tracked);
  EXPECT_FALSE(tracked.searched);
  ASSERT_EQ(tracker.window().size(), 1u);

  tracker.reselectNext();
  const TrackingResult again = tracker.update(obj);
  EXPECT_TRUE(again.searched);
  EXPECT_EQ(again.status, TrackingStatus::NewGrasp) << again.message;
  EXPECT_NE(again.window_entry_id, first.window_entry_id);
  ASSERT_EQ(tracker.window().size(), 1u);  // the window's entry replaced, not appended to
  EXPECT_EQ(tracker.window().back().id, again.window_entry_id);

  const TrackingResult after = tracker.update(obj);  // one frame only: tracking resumes
  EXPECT_EQ(after.status, TrackingStatus::Tracked);
  EXPECT_FALSE(after.searched);
  EXPECT_EQ(after.window_entry_id, again.window_entry_id);
}

}  // namespace
}  // namespace gw

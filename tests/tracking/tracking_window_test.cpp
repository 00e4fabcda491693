// Algorithm 5.2's tracking window (thesis 5.4), tested directly: a grasp
// resolved from the window (FromWindow), the search order from the window's end,
// the window-size cap and the grasp evaluation tolerance.
//
// Which window grasp applies is steered through the gripper limits (min/max
// opening, two of the seven evaluated criteria): a three-step bar has three
// stable squeezing grasps of openings 40, 70 and 100 px (one across each step),
// and an opening interval picks which of them are stable.
#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "tracking/grasp_tracker.hpp"
#include "tracking_fixtures.hpp"

namespace gw {
namespace {

/// Three slabs side by side, 100 px long each, 40, 70 and 100 px tall.
std::vector<cv::Point2d> staircase() {
  return {{-150, -20}, {-50, -20}, {-50, -35}, {50, -35}, {50, -50}, {150, -50},
          {150, 50},   {50, 50},   {50, 35},   {-50, 35}, {-50, 20}, {-150, 20}};
}

/// The staircase, moved a little every frame (so every translation does some work).
ObjectDescription frame(int f) {
  const double a = (2.0 * f) * CV_PI / 180;
  const cv::Matx33d t{std::cos(a), -std::sin(a), 320.0 + 2 * f, std::sin(a), std::cos(a), 240.0 + f, 0, 0, 1};
  return test::describeMask(test::drawPolygon({640, 480}, test::apply(t, staircase())));
}

/// Grasp parameters under which only grasps of opening in [lo, hi] px are stable.
/// gamma is relaxed: the steps' grasp lines pass 80 px or more from the centroid.
GraspParams openings(double lo, double hi) {
  GraspParams g;
  g.gamma_px = 1000;
  g.min_opening_px = lo;
  g.max_opening_px = hi;
  return g;
}
const GraspParams kStepA = openings(30, 50), kStepB = openings(60, 80), kStepC = openings(90, 110);

TrackingParams window(int size, int tolerance = 0) {
  TrackingParams t;
  t.tracking_window = size;
  t.grasp_tolerance = tolerance;
  return t;
}

std::vector<int> ids(const TrackingResult& r) {
  std::vector<int> v;
  for (const auto& e : r.window) v.push_back(e.id);
  return v;
}

/// One update under `g`; the result must carry a grasp.
TrackingResult step(GraspTracker& t, const GraspParams& g, int f) {
  t.setParams(t.trackingParams(), g);
  TrackingResult r = t.update(frame(f));
  EXPECT_TRUE(r.has_grasp) << "frame " << f << ": " << r.message;
  return r;
}

/// Fills the window with the grasps across steps A, B and C (ids 0, 1, 2), in that order.
void fillWithThreeSteps(GraspTracker& t) {
  int f = 0;
  for (const GraspParams* g : {&kStepA, &kStepB, &kStepC}) {
    const TrackingResult r = step(t, *g, f);
    ASSERT_EQ(r.status, TrackingStatus::NewGrasp) << "frame " << f << ": " << r.message;
    EXPECT_EQ(r.window_entry_id, f);
    EXPECT_NEAR(r.grasp.eval.opening_px, 40 + 30 * f, 3.0) << "frame " << f;
    EXPECT_TRUE(r.searched);
    EXPECT_EQ(r.attempts, f);  // every earlier grasp was tried (and failed) first
    ++f;
  }
}

TEST(TrackingWindow, AnEarlierGraspIsResolvedFromTheWindow) {
  GraspTracker t(window(5));
  fillWithThreeSteps(t);
  ASSERT_EQ(t.window().size(), 3u);
  // Back to step A's limits: C (last) and B fail, A (oldest) applies.
  const TrackingResult r = step(t, kStepA, 3);
  EXPECT_EQ(r.status, TrackingStatus::FromWindow) << r.message;
  EXPECT_EQ(r.window_entry_id, 0);
  EXPECT_EQ(r.window_position, 0);
  EXPECT_EQ(r.attempts, 3);
  EXPECT_FALSE(r.searched);  // no search when the window resolves the frame
  EXPECT_EQ(r.grasp.eval.failed_count, 0);
  EXPECT_NEAR(r.grasp.eval.opening_px, 40, 3.0);
  // The applied grasp moves to the end of the window (thesis 5.4: "copied at the end").
  EXPECT_EQ(ids(r), (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(r.window.back().last_frame, 3);
  // Next frame, same limits: now it is the last entry, so plainly Tracked.
  const TrackingResult next = step(t, kStepA, 4);
  EXPECT_EQ(next.status, TrackingStatus::Tracked) << next.message;
  EXPECT_EQ(next.window_entry_id, 0);
  EXPECT_EQ(next.attempts, 1);
}

TEST(TrackingWindow, IsSearchedFromItsEndMostRecentFirst) {
  GraspTracker t(window(5));
  fillWithThreeSteps(t);
  // Limits where A and B are both stable, C not: B (the more recent) wins after
  // C failed; A is never tried.
  const TrackingResult r = step(t, openings(30, 80), 3);
  EXPECT_EQ(r.status, TrackingStatus::FromWindow) << r.message;
  EXPECT_EQ(r.window_entry_id, 1);
  EXPECT_EQ(r.window_position, 1);
  EXPECT_EQ(r.attempts, 2);
  EXPECT_EQ(ids(r), (std::vector<int>{0, 2, 1}));
  // Every step stable: the last entry (B now) is taken at the first attempt.
  const TrackingResult all = step(t, openings(30, 110), 4);
  EXPECT_EQ(all.status, TrackingStatus::Tracked) << all.message;
  EXPECT_EQ(all.window_entry_id, 1);
  EXPECT_EQ(all.attempts, 1);
}

TEST(TrackingWindow, SizeIsCappedOldestDropped) {
  GraspTracker t(window(2));
  fillWithThreeSteps(t);
  ASSERT_EQ(t.window().size(), 2u);
  EXPECT_EQ(t.window().front().id, 1);  // A (id 0) was dropped when C came in
  EXPECT_EQ(t.window().back().id, 2);
  // A's limits again: A is no longer in the window, so C and B fail and a new
  // search finds the step-A grasp again, as a new entry.
  const TrackingResult r = step(t, kStepA, 3);
  EXPECT_EQ(r.status, TrackingStatus::NewGrasp) << r.message;
  EXPECT_EQ(r.attempts, 2);
  EXPECT_TRUE(r.searched);
  EXPECT_EQ(r.window_entry_id, 3);
  EXPECT_EQ(ids(r), (std::vector<int>{2, 3}));
  // Shrinking the window through the parameters drops the oldest entries at once.
  t.setParams(window(1), kStepA);
  ASSERT_EQ(t.window().size(), 1u);
  EXPECT_EQ(t.window().front().id, 3);
  // A window of 0 still keeps the grasp being tracked.
  t.setParams(window(0), kStepA);
  EXPECT_EQ(t.window().size(), 1u);
  EXPECT_EQ(t.update(frame(4)).status, TrackingStatus::Tracked);
}

struct ToleranceCase {
  const char* name;
  int tolerance;
  bool two_failures;  ///< false: only OpeningMax fails; true: OpeningMin too
  bool accepted;
};
void PrintTo(const ToleranceCase& c, std::ostream* os) { *os << c.name; }

class EvaluationTolerance : public ::testing::TestWithParam<ToleranceCase> {};

TEST_P(EvaluationTolerance, AcceptsUpToToleranceFailedCriteria) {
  const ToleranceCase& c = GetParam();
  SCOPED_TRACE(c.name);
  GraspTracker t(window(5, c.tolerance));
  ASSERT_EQ(step(t, kStepA, 0).status, TrackingStatus::NewGrasp);
  // The 40 px grasp exceeds a 20 px maximum opening (1 failed criterion); with a
  // 1000 px minimum as well it fails 2. Nothing else changes.
  const TrackingResult r = step(t, openings(c.two_failures ? 1000 : 0, 20), 1);
  const int failed = c.two_failures ? 2 : 1;
  EXPECT_EQ(r.grasp.eval.failed_count, failed) << r.grasp.eval.reasons();
  EXPECT_EQ(r.window_entry_id, 0);
  if (c.accepted) {
    EXPECT_EQ(r.status, TrackingStatus::Tracked) << r.message;
    EXPECT_FALSE(r.searched);
    EXPECT_EQ(t.window().back().last_failed, failed);
  } else {
    // Rejected: a search runs, finds no stable grasp under these limits, and the
    // last grasp is kept flagged unstable (alg. 5.2, last branch).
    EXPECT_EQ(r.status, TrackingStatus::Unstable) << r.message;
    EXPECT_TRUE(r.searched);
    EXPECT_NE(r.message.find("opening_max"), std::string::npos) << r.message;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, EvaluationTolerance,
                         ::testing::Values(ToleranceCase{"Tol1OneFailedAccepted", 1, false, true},
                                           ToleranceCase{"Tol1TwoFailedRejected", 1, true, false},
                                           ToleranceCase{"Tol0OneFailedRejected", 0, false, false},
                                           ToleranceCase{"Tol2TwoFailedAccepted", 2, true, true}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace gw

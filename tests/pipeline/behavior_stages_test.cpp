// The behavior's tracking and external stages run on their ports alone (thesis 3.1.2):
// a DataStore with the perceptions in, the grasps out; no other stage present.
#include <gtest/gtest.h>

#include "pipeline/behavior_stages.hpp"
#include "support/test_support.hpp"

namespace gw {
namespace {

PerceptionResult rectangleAt(cv::Point2d centre) {
  return perceive(test::drawPolygon({320, 240}, test::rotatedRect(centre, 150, 60, 0), 255, 0));
}

struct StagesOnPorts : ::testing::Test {
  DataStore store;
  BehaviorState state;
  StageTimings timings;
  TrackingStage tracking{state, timings};
  ExternalStage external{state, timings};
  Ports tracking_ports{
      store,
      {{"left_perception", "lp"}},
      {{"left_grasp", "lg"}, {"left_tracking", "lt"}, {"search", "search"}, {"search_ran", "ran"}}};
  Ports external_ports{
      store,
      {{"right_perception", "rp"}, {"left_grasp", "lg"}, {"left_tracking", "lt"}, {"calibration", "calib"}},
      {{"right_grasp", "rg"}}};

  void SetUp() override {
    store.put<PerceptionResult>("lp", rectangleAt({160, 120}));
    store.put<PerceptionResult>("rp", rectangleAt({130, 120}));  // 30 px disparity
  }
};

TEST_F(StagesOnPorts, TrackingSearchesThenTracksAndExternalFollowsIntoTheRightImage) {
  EXPECT_TRUE(tracking.parameters().has("alpha_deg"));
  EXPECT_TRUE(tracking.parameters().has("translation_method"));
  EXPECT_TRUE(tracking.parameters().has("closed_loop_tracker"));
  EXPECT_TRUE(external.parameters().specs().empty());  // everything it needs comes through its ports
  tracking.process(tracking_ports);
  const auto lg = store.require<TrackedGrasp>("lg");
  ASSERT_TRUE(lg->valid) << lg->status;
  EXPECT_EQ(lg->state, FollowStatus::NewGrasp);
  EXPECT_TRUE(*store.require<bool>("ran"));
  ASSERT_TRUE(store.require<LeftTracking>("lt")->alg52);
  EXPECT_EQ(store.require<LeftTracking>("lt")->alg52->status, TrackingStatus::NewGrasp);
  const auto search_stamp = store.stamp("search");

  external.process(external_ports);
  const auto rg = store.require<TrackedGrasp>("rg");
  ASSERT_TRUE(rg->valid) << rg->status;
  EXPECT_EQ(rg->state, FollowStatus::Tracked);
  EXPECT_LT(cv::norm(rg->p1_px - (lg->p1_px - cv::Point2d(30, 0))), 2.0);
  EXPECT_LT(cv::norm(rg->p2_px - (lg->p2_px - cv::Point2d(30, 0))), 2.0);

  tracking.process(tracking_ports);
  EXPECT_EQ(store.require<TrackedGrasp>("lg")->state, FollowStatus::Tracked);
  EXPECT_FALSE(*store.require<bool>("ran"));
  EXPECT_EQ(store.require<GraspSearchResult>("search")->grasps.size(),
            state.last_search.grasps.size());  // the last search is repeated, not rerun
  EXPECT_GT(store.stamp("search"), search_stamp);
}

TEST_F(StagesOnPorts, TheStageSearchesWithItsOwnGraspParameters) {
  tracking.parameters().set("gamma_px", 5.0);
  tracking.process(tracking_ports);
  const auto search = store.require<GraspSearchResult>("search");
  ASSERT_EQ(search->status, GraspSearchStatus::Ok) << search->message;
  EXPECT_NEAR(search->selectedGrasp()->eval.opening_px, 60, 2.0);
  EXPECT_EQ(search->selectedGrasp()->eval.checks[static_cast<int>(Criterion::Gamma)].threshold, 5.0);
  EXPECT_EQ(store.require<LeftTracking>("lt")->grasp.gamma_px, 5.0);
}

TEST_F(StagesOnPorts, TheMomentsFollowerPassesItsRelativeGraspToTheExternalStage) {
  tracking.parameters().set("closed_loop_tracker", std::string("moments_follow"));
  tracking.process(tracking_ports);
  const auto lt = store.require<LeftTracking>("lt");
  EXPECT_FALSE(lt->alg52);
  ASSERT_TRUE(lt->relative);
  external.process(external_ports);
  const auto rg = store.require<TrackedGrasp>("rg");
  ASSERT_TRUE(rg->valid) << rg->status;
  EXPECT_EQ(rg->state, FollowStatus::Translated);
}

TEST_F(StagesOnPorts, NoRightObjectIsLostAndSaysWhy) {
  store.put<PerceptionResult>("rp", perceive(cv::Mat1b(240, 320, uchar{0})));
  tracking.process(tracking_ports);
  external.process(external_ports);
  const auto rg = store.require<TrackedGrasp>("rg");
  EXPECT_FALSE(rg->valid);
  EXPECT_EQ(rg->state, FollowStatus::Lost);
  EXPECT_EQ(rg->status.rfind("lost: no object in the right image", 0), 0u) << rg->status;
}

}  // namespace
}  // namespace gw

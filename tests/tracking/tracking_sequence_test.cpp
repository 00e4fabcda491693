// Tracking along rendered noisy sequences of the simulated world (scene
// samples/scenes/wrench_moving.json: sensor noise, blur, scripted motion):
// counts of tracked / re-searched / unstable frames per translation method.
#include <gtest/gtest.h>

#include "perception/perception.hpp"
#include "sources/open_source.hpp"
#include "support/test_support.hpp"
#include "tracking/grasp_tracker.hpp"
#include "tracking/method_case_name.hpp"

namespace gw {
namespace {

class RenderedSequence : public ::testing::TestWithParam<std::pair<TranslationMethod, HomographyReference>> {
};

TEST_P(RenderedSequence, MostFramesAreTracked) {
  auto source = openSource(test::sourceDir() + "/samples/scenes/wrench_moving.json");
  TrackingParams tp;
  tp.method = GetParam().first;
  tp.homography_reference = GetParam().second;
  GraspTracker tracker(tp);
  std::map<TrackingStatus, int> n;
  int right_tracked = 0, frames = 0;
  const auto ext = makeTranslator(TrackingParams{});
  for (; frames < 30; ++frames) {
    auto f = source->next();
    ASSERT_TRUE(f && f->usable());
    const auto per = perceive(f->left);
    ASSERT_TRUE(per.selectedObject()) << per.message;
    const auto r = tracker.update(*per.selectedObject());
    ++n[r.status];
    if (f->stereo()) {
      const auto pr = perceive(f->right);
      if (pr.selectedObject() &&
          trackExternal(r, *pr.selectedObject(), *ext, GraspParams{}, 1).status == TrackingStatus::Tracked)
        ++right_tracked;
    }
  }
  std::cout << name(tp.method) << "/" << name(tp.homography_reference) << " over " << frames
            << " frames: new grasp " << n[TrackingStatus::NewGrasp] << ", tracked "
            << n[TrackingStatus::Tracked] << ", from window " << n[TrackingStatus::FromWindow]
            << ", unstable " << n[TrackingStatus::Unstable] << ", lost " << n[TrackingStatus::Lost]
            << "; right image tracked " << right_tracked << "\n";
  EXPECT_EQ(n[TrackingStatus::Lost], 0);
  EXPECT_GE(n[TrackingStatus::Tracked] + n[TrackingStatus::FromWindow], 20);
  EXPECT_GE(right_tracked, 20);
}

INSTANTIATE_TEST_SUITE_P(
    Methods, RenderedSequence,
    ::testing::Values(std::pair{TranslationMethod::Moments, HomographyReference::First},
                      std::pair{TranslationMethod::Homography, HomographyReference::First},
                      std::pair{TranslationMethod::Homography, HomographyReference::Previous}),
    test::methodCaseName);

}  // namespace
}  // namespace gw

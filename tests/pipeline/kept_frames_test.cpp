// The frame history the workbench steps back through: it keeps the last N frames, drops
// the oldest first, finds a frame by index, replaces a frame kept again under the same
// index, and keeps nothing at capacity 0.
#include <gtest/gtest.h>

#include "pipeline/kept_frames.hpp"

namespace {

using namespace gw;

KeptFrame frame(int index, int last_entry_id = -1) {
  KeptFrame k;
  k.frame.index = index;
  k.before.last_entry_id = last_entry_id;
  return k;
}

TEST(KeptFrames, KeepsNothingAtCapacityZero) {
  KeptFrames kept;
  kept.keep(frame(0));
  EXPECT_TRUE(kept.empty());
  EXPECT_EQ(kept.find(0), nullptr);
  kept.setCapacity(-3);
  EXPECT_EQ(kept.capacity(), 0);
  kept.keep(frame(1));
  EXPECT_TRUE(kept.empty());
}

class KeptFramesCapacity : public ::testing::TestWithParam<int> {};

TEST_P(KeptFramesCapacity, KeepsTheLastNFramesOldestFirst) {
  const int n = GetParam();
  KeptFrames kept;
  kept.setCapacity(n);
  for (int i = 0; i < 10; ++i) kept.keep(frame(i, 100 + i));
  const int first = std::max(0, 10 - n);
  std::vector<int> want;
  for (int i = first; i < 10; ++i) want.push_back(i);
  EXPECT_EQ(kept.indices(), want);
  for (int i = 0; i < 10; ++i) {
    const KeptFrame* k = kept.find(i);
    if (i < first) {
      EXPECT_EQ(k, nullptr) << i;
    } else {
      ASSERT_NE(k, nullptr) << i;
      EXPECT_EQ(k->before.last_entry_id, 100 + i);  // the state kept with that frame
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Capacities, KeptFramesCapacity, ::testing::Values(1, 3, 10, 25));

TEST(KeptFrames, ShrinkingTheCapacityDropsTheOldest) {
  KeptFrames kept;
  kept.setCapacity(5);
  for (int i = 0; i < 5; ++i) kept.keep(frame(i));
  kept.setCapacity(2);
  EXPECT_EQ(kept.indices(), (std::vector<int>{3, 4}));
  kept.setCapacity(4);  // growing does not bring dropped frames back
  EXPECT_EQ(kept.indices(), (std::vector<int>{3, 4}));
}

TEST(KeptFrames, AFrameKeptAgainUnderItsIndexReplacesTheEarlierOneAndIsTheNewest) {
  KeptFrames kept;
  kept.setCapacity(3);
  kept.keep(frame(0, 1));
  kept.keep(frame(1, 2));
  kept.keep(frame(0, 3));
  EXPECT_EQ(kept.indices(), (std::vector<int>{1, 0}));
  ASSERT_NE(kept.find(0), nullptr);
  EXPECT_EQ(kept.find(0)->before.last_entry_id, 3);
  kept.keep(frame(2));
  kept.keep(frame(3));  // drops 1, the oldest, not 0
  EXPECT_EQ(kept.indices(), (std::vector<int>{0, 2, 3}));
}

TEST(KeptFrames, ClearForgetsEveryFrameButKeepsTheCapacity) {
  KeptFrames kept;
  kept.setCapacity(2);
  kept.keep(frame(7));
  kept.clear();
  EXPECT_TRUE(kept.empty());
  EXPECT_EQ(kept.capacity(), 2);
  kept.keep(frame(8));
  EXPECT_EQ(kept.size(), 1u);
}

}  // namespace

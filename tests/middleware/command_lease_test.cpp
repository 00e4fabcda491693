// CommandLease (core/middleware/command_lease.hpp): the first controller holds the robot,
// the others are refused and counted, a release frees it for the next one.
#include <gtest/gtest.h>

#include "middleware/command_lease.hpp"

namespace command_lease_test {

using gw::dds::CommandLease;

TEST(CommandLease, TheFirstControllerHoldsItAndTheOthersAreRefused) {
  CommandLease l;
  EXPECT_FALSE(l.held());
  EXPECT_TRUE(l.admit("guid-a", "CN=/a"));
  EXPECT_TRUE(l.admit("guid-a", "CN=/a"));
  EXPECT_FALSE(l.admit("guid-b", "CN=/b"));
  EXPECT_FALSE(l.admit("guid-b", "CN=/b"));
  EXPECT_EQ(l.holder(), "CN=/a");
  EXPECT_EQ(l.refused(), 2);
  EXPECT_EQ(l.lastRefused(), "CN=/b");
}

TEST(CommandLease, AReleaseLetsTheNextControllerTakeIt) {
  CommandLease l;
  ASSERT_TRUE(l.admit("guid-a", "CN=/a"));
  l.release("watchdog");
  EXPECT_FALSE(l.held());
  EXPECT_EQ(l.holder(), "");
  EXPECT_EQ(l.lastRelease(), "watchdog");
  EXPECT_TRUE(l.admit("guid-b", "CN=/b"));
  EXPECT_FALSE(l.admit("guid-a", "CN=/a"));
  EXPECT_EQ(l.holder(), "CN=/b");
}

TEST(CommandLease, AWriterNoLongerMatchedNeverTakesIt) {
  CommandLease l;
  EXPECT_FALSE(l.admit("", "participant ?"));
  EXPECT_FALSE(l.held());
}

}  // namespace command_lease_test

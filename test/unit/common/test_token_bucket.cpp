// The token bucket that bounds rfgo_node's IMU-rate output: full at the start, refilled at its rate up to
// one second's worth, and a spend beyond the tokens takes nothing.
#include <gtest/gtest.h>

#include "rfgo/common/token_bucket.h"

namespace rfgo {
namespace {

TEST(TokenBucket, SpendsUpToItsRatePerSecond) {
  TokenBucket bucket(100.0);
  int spent = 0;
  for (int i = 0; i < 1000; ++i) spent += bucket.spend(10.0, 1.0);  // a burst at one instant
  EXPECT_EQ(spent, 100);
  EXPECT_FALSE(bucket.spend(10.0, 1.0));
  spent = 0;
  for (int i = 0; i < 1000; ++i) spent += bucket.spend(10.25, 1.0);  // 0.25 s refill 25 tokens
  EXPECT_EQ(spent, 25);
}

TEST(TokenBucket, RefillIsCappedAndACostlyActionWaits) {
  TokenBucket bucket(10.0);
  EXPECT_TRUE(bucket.spend(0.0, 10.0));
  EXPECT_FALSE(bucket.spend(100.0, 10.5));  // a long pause refills one second's worth, not more
  EXPECT_NEAR(bucket.tokens(), 10.0, 1e-12);
  EXPECT_TRUE(bucket.spend(100.0, 10.0));
  EXPECT_FALSE(bucket.spend(99.0, 1.0));    // a clock going back refills nothing
}

}  // namespace
}  // namespace rfgo

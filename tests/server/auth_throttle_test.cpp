// AuthThrottle alone, on a synthetic clock: free first attempt, exponential back-off per address
// after failures (shared by every connection from it), the cap, forgetting on success, and the
// bound on the addresses remembered.
#include "server/auth_throttle.h"

#include <gtest/gtest.h>

namespace tgf::server {
namespace {

using namespace std::chrono_literals;
using Clock = AuthThrottle::Clock;

const Clock::time_point t0 = Clock::time_point{} + 1000s;

TEST(AuthThrottle, BackoffDoublesFromTheBaseUpToTheCap) {
  AuthThrottle t({.base = 100ms, .max = 1s, .max_addresses = 8});
  EXPECT_EQ(t.backoff(0), 0ms);
  EXPECT_EQ(t.backoff(1), 100ms);
  EXPECT_EQ(t.backoff(2), 200ms);
  EXPECT_EQ(t.backoff(4), 800ms);
  EXPECT_EQ(t.backoff(5), 1s);
  EXPECT_EQ(t.backoff(64), 1s);
}

TEST(AuthThrottle, FailuresDelayEveryLaterAttemptFromThatAddressOnly) {
  AuthThrottle t({.base = 100ms, .max = 30s, .max_addresses = 8});
  EXPECT_EQ(t.admit("10.0.0.1", t0), t0);  // never failed: judged at once
  EXPECT_EQ(t.failure("10.0.0.1", t0), 1u);
  EXPECT_EQ(t.admit("10.0.0.2", t0), t0);  // another address is not affected
  // Two attempts at once (two connections): the second waits one more step.
  EXPECT_EQ(t.admit("10.0.0.1", t0 + 10ms), t0 + 100ms);
  EXPECT_EQ(t.admit("10.0.0.1", t0 + 10ms), t0 + 200ms);
  EXPECT_EQ(t.failure("10.0.0.1", t0 + 200ms), 2u);
  EXPECT_EQ(t.admit("10.0.0.1", t0 + 210ms), t0 + 400ms);
  EXPECT_EQ(t.total_failures(), 2u);
  t.success("10.0.0.1");
  EXPECT_EQ(t.admit("10.0.0.1", t0 + 500ms), t0 + 500ms);
}

TEST(AuthThrottle, ManyAddressesStayBounded) {
  AuthThrottle t({.base = 100ms, .max = 30s, .max_addresses = 4});
  for (int i = 0; i < 100; ++i) t.failure("10.0.1." + std::to_string(i), t0 + i * 1ms);
  EXPECT_EQ(t.addresses(), 4u);
  EXPECT_EQ(t.total_failures(), 100u);
  EXPECT_GT(t.admit("10.0.1.99", t0 + 100ms), t0 + 100ms);  // the newest is still remembered
}

}  // namespace
}  // namespace tgf::server

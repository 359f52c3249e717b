// LogThrottle: one line per period, the held-back ones counted and handed to the next line.
#include "server/log_throttle.h"

#include <gtest/gtest.h>

namespace tgf::server {
namespace {

using namespace std::chrono_literals;

TEST(LogThrottle, OneLinePerPeriodAndTheHeldBackCountInTheNext) {
  LogThrottle t(1s);
  const auto t0 = LogThrottle::Clock::time_point{} + 100s;
  std::uint64_t held = 99;
  EXPECT_TRUE(t.allow(t0, held));
  EXPECT_EQ(held, 0u);
  int let_through = 0;
  for (int i = 1; i <= 20000; ++i)  // 20,000 events in 1.2 s, as in the flood
    if (t.allow(t0 + i * 60us, held)) ++let_through;
  EXPECT_EQ(let_through, 1);  // the one at t0 + 1 s
  EXPECT_EQ(held, 16666u);  // the events before it (i = 1..16666), after the first line
  EXPECT_FALSE(t.allow(t0 + 1500ms, held));
  EXPECT_TRUE(t.allow(t0 + 2500ms, held));
  EXPECT_EQ(held, 3334u);  // i = 16668..20000 and the one at 1.5 s
}

}  // namespace
}  // namespace tgf::server

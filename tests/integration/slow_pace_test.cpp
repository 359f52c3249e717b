// Commands at a slow pace (issue 13 item 3): at RATE 0.01 a tick comes every 10 s of wall time,
// yet queries and the simulation-control verbs are answered within a fraction of a second,
// while simulated time still moves only with the ticks.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "server_process_support.h"

namespace tgf::itest {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// Round-trip times of `line` sent `n` times [ms], sorted.
std::vector<double> round_trips_ms(ControlClient& c, const std::string& line, int n,
                                   std::vector<std::string>& replies) {
  std::vector<double> ms;
  for (int i = 0; i < n; ++i) {
    const auto start = Clock::now();
    replies.push_back(c.request(line));
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  std::sort(ms.begin(), ms.end());
  return ms;
}

TEST(SlowPace, StatusAtRate001IsAnsweredWithinAFractionOfATick) {
  RigOptions o = rig_at(10.0);
  o.scenario_yaml =
      "name: slow\naircraft:\n  - {callsign: SLOW1, type: A320, lat: 40.0, lon: -73.0, "
      "heading_deg: 90, alt: 10000, speed: 250}\n";
  ServerRig rig(o);
  ASSERT_TRUE(rig.ok()) << rig.failure;
  ASSERT_EQ(rig.control->request("RATE 0.01"), "OK rate 0.01");
  std::vector<std::string> replies;
  // A tick every 0.1 s / 0.01 = 10 s: before the fix each reply waited for the next tick.
  const auto ms = round_trips_ms(*rig.control, "STATUS", 7, replies);
  for (const auto& r : replies) EXPECT_THAT(r, HasSubstr("rate=0.01")) << r;
  EXPECT_LT(ms[ms.size() / 2], 200.0) << "median STATUS round trip at RATE 0.01";
  EXPECT_LT(ms.back(), 2000.0) << "slowest STATUS round trip at RATE 0.01";
  // A state change is answered as quickly and applied between two steps, and RATE too.
  const auto start = Clock::now();
  EXPECT_THAT(rig.control->request("ALT SLOW1 FL120"), StartsWith("OK"));
  EXPECT_THAT(rig.control->request("POS SLOW1"), StartsWith("OK"));
  EXPECT_EQ(rig.control->request("RATE 1"), "OK rate 1.00");
  EXPECT_LT(std::chrono::duration<double>(Clock::now() - start).count(), 2.0);
}

TEST(SlowPace, FirstStatusAtSpeed001IsAnsweredAtOnce) {
  ServerRig rig(rig_at(0.01));
  ASSERT_TRUE(rig.ok()) << rig.failure;
  std::vector<std::string> replies;
  const auto ms = round_trips_ms(*rig.control, "STATUS", 3, replies);
  for (const auto& r : replies) EXPECT_THAT(r, StartsWith("OK t=")) << r;
  EXPECT_LT(ms[1], 200.0) << "median STATUS round trip at --speed 0.01";
  EXPECT_LT(ms.back(), 2000.0);
}

}  // namespace
}  // namespace tgf::itest

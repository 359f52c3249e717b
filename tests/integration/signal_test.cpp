// Every catchable terminating signal ends tgf-server the clean way (issue 13 item 6): SIGHUP,
// SIGINT, SIGQUIT and SIGTERM each deactivate every aircraft on the wire and exit 0, and a
// signal that comes during loading stops the server before its first tick instead of killing it.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>

#include <string>
#include <vector>

#include "server_process_support.h"

namespace tgf::itest {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// Twelve aircraft, as in the probe (0 of 12 deactivated at SIGHUP before the fix).
std::string twelve_aircraft(std::vector<std::string>& callsigns) {
  std::string yaml = "name: twelve\naircraft:\n";
  for (int i = 0; i < 12; ++i) {
    const std::string cs = "SG" + std::to_string(i);
    callsigns.push_back(cs);
    yaml += "  - {callsign: " + cs + ", type: A320, lat: " + std::to_string(40.0 + 0.05 * i) +
            ", lon: -73.0, heading_deg: 90, alt: 10000, speed: 250}\n";
  }
  return yaml;
}

class StopSignal : public ::testing::TestWithParam<int> {};

TEST_P(StopSignal, DeactivatesEveryAircraftAndExitsZero) {
  const int sig = GetParam();
  std::vector<std::string> all;
  RigOptions o;
  o.scenario_yaml = twelve_aircraft(all);
  o.connect = false;
  ServerRig rig(o);
  ASSERT_TRUE(rig.ok()) << rig.failure;
  ASSERT_TRUE(eventually([&] {
    for (const auto& cs : all)
      if (rig.dis.count(cs) == 0) return false;
    return true;
  })) << "not every aircraft was heard";
  rig.server->send_signal(sig);
  const auto st = rig.server->wait_exit();
  ASSERT_TRUE(st) << rig.server->log();
  ASSERT_TRUE(st->exited) << "killed by signal " << st->signal << "\n" << rig.server->log();
  EXPECT_EQ(st->code, 0) << rig.server->log();
  for (const auto& cs : all) {
    EXPECT_TRUE(eventually(
        [&] {
          const auto v = rig.dis.latest(cs);
          return v && v->deactivated();
        },
        10s))
        << cs << " was not deactivated on the wire";
  }
  EXPECT_THAT(rig.server->log(), AllOf(HasSubstr("12 aircraft deactivated"),
                                       HasSubstr("stopped by SIG" + std::string(sigabbrev_np(sig))),
                                       HasSubstr("clean stop")));
}

INSTANTIATE_TEST_SUITE_P(Signals, StopSignal, ::testing::Values(SIGHUP, SIGINT, SIGQUIT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string("SIG") + sigabbrev_np(i.param);
                         });

// The child starts with the signals blocked and SIGHUP is sent at once: it is pending when
// main() starts, so it arrives exactly when the server unblocks it, before anything is loaded.
// Before the fix the default action killed the process there.
TEST(StopSignalDuringLoading, StopsBeforeTheFirstTickAndExitsZero) {
  TempDir dir;
  DisReceiver dis;
  std::vector<std::string> all;
  const auto args = ServerRig::base_args(dir, dis, dir.write("scenario.yaml", twelve_aircraft(all)));
  ServerProcess server(args, dir.path() / "server.log", {SIGHUP, SIGINT, SIGQUIT, SIGTERM});
  server.send_signal(SIGHUP);
  const auto st = server.wait_exit();
  ASSERT_TRUE(st) << server.log();
  ASSERT_TRUE(st->exited) << "killed by signal " << st->signal << "\n" << server.log();
  EXPECT_EQ(st->code, 0) << server.log();
  EXPECT_THAT(server.log(), AllOf(HasSubstr("SIGHUP during loading: stopping before the first tick"),
                                  HasSubstr("clean stop")));
  EXPECT_THAT(server.log(), ::testing::Not(HasSubstr("control socket on")));
}

}  // namespace
}  // namespace tgf::itest

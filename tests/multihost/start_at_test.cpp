// The shared clock (--start-at, server/shared_clock.h) through the real tgf-server on loopback:
// a process started before t = 0 waits for it; one started later (a restart after a failure)
// catches up in fast time without publishing and then flies exactly the states, tick for tick,
// of a process that ran from t = 0; STATUS shows the offset from the shared clock.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>

#include "../integration/server_process_support.h"

namespace tgf::itest {
namespace {

std::string unix_text(std::chrono::system_clock::time_point t) {
  char b[40];
  std::snprintf(b, sizeof b, "%.3f",
                std::chrono::duration<double>(t.time_since_epoch()).count());
  return b;
}

/// The number after `key` in a STATUS line ("t=12.3s" -> 12.3).
double field(const std::string& status, const std::string& key) {
  const auto at = status.find(key);
  return at == std::string::npos ? -1e9 : std::strtod(status.c_str() + at + key.size(), nullptr);
}

std::vector<std::string> server_args(const TempDir& dir, const DisReceiver& dis,
                                     const std::string& start_at, const std::string& trace) {
  auto args = ServerRig::base_args(dir, dis, TGF_SOURCE_DIR "/config/scenarios/default.yaml");
  args.insert(args.end(), {"--start-at", start_at, "--trace", trace, "--seed", "7"});
  return args;
}

std::map<std::string, std::string> rows_by_time_and_callsign(const std::filesystem::path& p) {
  std::map<std::string, std::string> out;
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto a = line.find(','), b = line.find(',', a + 1);
    if (b != std::string::npos) out[line.substr(0, b)] = line;
  }
  return out;
}

TEST(StartAt, ALateProcessCatchesUpAndFliesTheSameStatesAsOneOnTime) {
  TempDir dir;
  DisReceiver on_time_dis, late_dis;
  const auto zero = std::chrono::system_clock::now() + 2s;
  ServerProcess on_time(server_args(dir, on_time_dis, unix_text(zero),
                                    (dir.path() / "on_time.csv").string()),
                        dir.path() / "on_time.log");
  ASSERT_TRUE(on_time.wait_for_log("t = 0 in")) << on_time.log();
  // The late one starts 10 s after t = 0, as a restart after a failure would.
  std::this_thread::sleep_until(zero + 10s);
  ServerProcess late(server_args(dir, late_dis, unix_text(zero),
                                 (dir.path() / "late.csv").string()),
                     dir.path() / "late.log");
  ASSERT_TRUE(late.wait_for_log("caught up")) << late.log();
  EXPECT_NE(late.log().find("catching up from t=0.0s"), std::string::npos) << late.log();

  // On the shared clock: both at the same simulated time, within a tick or two of the wall's.
  const auto port = late.control_port();
  ASSERT_TRUE(port);
  ControlClient control(*port);
  const std::string status = control.request("STATUS");
  const double t = field(status, "t="), offset = field(status, "clock_offset=");
  const double wall =
      std::chrono::duration<double>(std::chrono::system_clock::now() - zero).count();
  EXPECT_GT(t, 9.0) << status;
  EXPECT_NEAR(t, wall, 1.0) << status;
  EXPECT_GT(offset, -1.0) << status;
  EXPECT_LT(offset, 0.5) << status;

  // Nothing was published while catching up: the first ESPDU of DAL401 the late process sent
  // came after the catch-up, at the aircraft's present state.
  ASSERT_TRUE(eventually([&] { return late_dis.latest("DAL401").has_value(); }, 30s));

  // Let both fly on, stop them, and compare every trace row both wrote.
  ASSERT_TRUE(eventually([&] { return field(control.request("STATUS"), "t=") > t + 3.0; }, 60s));
  on_time.terminate();
  late.terminate();
  ASSERT_TRUE(on_time.wait_exit() && late.wait_exit());
  const auto a = rows_by_time_and_callsign(dir.path() / "on_time.csv");
  const auto b = rows_by_time_and_callsign(dir.path() / "late.csv");
  std::size_t common = 0, differ = 0;
  for (const auto& [key, row] : b) {
    const auto it = a.find(key);
    if (it == a.end()) continue;
    ++common;
    if (it->second != row && ++differ <= 3)
      ADD_FAILURE() << "on time: " << it->second << "\nlate:    " << row;
  }
  EXPECT_GT(common, 17u * 10u) << "too few common rows to compare";
  EXPECT_EQ(differ, 0u);
}

TEST(StartAt, AnEarlyProcessWaitsForTheSharedZero) {
  TempDir dir;
  DisReceiver dis;
  const auto zero = std::chrono::system_clock::now() + 6s;
  ServerProcess server(server_args(dir, dis, unix_text(zero), (dir.path() / "t.csv").string()),
                       dir.path() / "server.log");
  const auto port = server.control_port();
  ASSERT_TRUE(port) << server.log();
  ControlClient control(*port);
  const std::string before = control.request("STATUS");
  if (std::chrono::system_clock::now() + 500ms < zero) {  // not overtaken by a slow start-up
    EXPECT_EQ(field(before, "t="), 0.0) << before;
    // t = 0 while the shared clock is still negative: ahead of it by the time left.
    EXPECT_GT(field(before, "clock_offset="), 0.5) << before;
    EXPECT_FALSE(dis.latest("DAL401").has_value()) << "published before t = 0";
  }
  ASSERT_TRUE(eventually([&] { return field(control.request("STATUS"), "t=") > 1.0; }, 60s));
  const std::string after = control.request("STATUS");
  EXPECT_GT(field(after, "clock_offset="), -1.0) << after;
}

TEST(StartAt, ARestartAfterAPauseTakesThePeersTimeWithJoin) {
  TempDir dir;
  DisReceiver a_dis, b_dis;
  const auto zero = std::chrono::system_clock::now() + 2s;
  ServerProcess a(server_args(dir, a_dis, unix_text(zero), (dir.path() / "a.csv").string()),
                  dir.path() / "a.log");
  const auto a_port = a.control_port();
  ASSERT_TRUE(a_port) << a.log();
  ControlClient a_control(*a_port);
  ASSERT_TRUE(eventually([&] { return field(a_control.request("STATUS"), "t=") > 1.0; }, 60s));
  // The exercise pauses for 3 s: it is now 3 s behind the wall clock.
  ASSERT_EQ(a_control.request("PAUSE").rfind("OK", 0), 0u);
  std::this_thread::sleep_for(3s);
  ASSERT_EQ(a_control.request("OP").rfind("OK", 0), 0u);
  EXPECT_LT(field(a_control.request("STATUS"), "clock_offset="), -2.5);

  auto b_args = server_args(dir, b_dis, unix_text(zero), (dir.path() / "b.csv").string());
  b_args.insert(b_args.end(), {"--join", "127.0.0.1:" + std::to_string(*a_port)});
  ServerProcess b(b_args, dir.path() / "b.log");
  ASSERT_TRUE(b.wait_for_log("caught up")) << b.log();
  EXPECT_NE(b.log().find("--join 127.0.0.1:" + std::to_string(*a_port) + ": the exercise is at"),
            std::string::npos)
      << b.log();
  const auto b_port = b.control_port();
  ASSERT_TRUE(b_port);
  ControlClient b_control(*b_port);
  const std::string sa = a_control.request("STATUS"), sb = b_control.request("STATUS");
  EXPECT_NEAR(field(sa, "t="), field(sb, "t="), 0.5) << sa << "\n" << sb;
  EXPECT_LT(field(sb, "clock_offset="), -2.5) << "it followed the wall clock, not the peer: " << sb;
}

TEST(StartAt, BadValuesAndFastTimeAreRefused) {
  TempDir dir;
  for (const std::vector<std::string>& extra :
       {std::vector<std::string>{"--start-at", "tomorrow"},
        std::vector<std::string>{"--start-at", "2026-02-30T00:00:00Z"},
        std::vector<std::string>{"--start-at", "1797084000", "--fast-time"}}) {
    std::vector<std::string> args{"--no-dis", "--no-control", "--duration", "1"};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = run_server(args, dir, 60s);
    ASSERT_TRUE(r.status && r.status->exited) << r.output;
    EXPECT_EQ(r.status->code, 2) << r.output;
    EXPECT_NE(r.output.find("start-at"), std::string::npos) << r.output;
  }
}

}  // namespace
}  // namespace tgf::itest

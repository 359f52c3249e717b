// tgf-bench end to end (the built binary, DIS only to its own 127.0.0.1 sink): the two
// last-line formats scripts rely on, the same state digest for the same seed at 1 and 2 worker
// threads (the traffic mix and the tick are deterministic in fast time), a different one for
// another seed, the memory line, and a clean error exit on bad arguments.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <regex>
#include <string>
#include <vector>

namespace {

struct BenchRun {
  int status = -1;
  std::vector<std::string> lines;
  std::string value(const std::string& key) const {
    for (const auto& l : lines) {
      const auto at = l.find(key + "=");
      if (at == 0 || (at != std::string::npos && l[at - 1] == ' ')) {
        const auto begin = at + key.size() + 1;
        return l.substr(begin, l.find(' ', begin) - begin);
      }
    }
    return {};
  }
};

BenchRun bench(const std::string& args) {
  const std::string cmd = std::string(TGF_BIN_DIR) + "/tgf-bench " + args + " 2>/dev/null";
  BenchRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::string line;
  while (std::fgets(buf.data(), buf.size(), p)) {
    line += buf.data();
    if (!line.empty() && line.back() == '\n') {
      line.pop_back();
      r.lines.push_back(line);
      line.clear();
    }
  }
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

TEST(BenchTool, FastTimeEndsWithAircraftStepsPerSecond) {
  const BenchRun r = bench("--aircraft 120 --duration 5 --threads 1");
  ASSERT_EQ(r.status, 0);
  ASSERT_FALSE(r.lines.empty());
  EXPECT_TRUE(
      std::regex_match(r.lines.back(), std::regex(R"(aircraft_steps_per_s=[0-9]+(\.[0-9]+)?)")))
      << r.lines.back();
  EXPECT_GT(std::stod(r.value("aircraft_steps_per_s")), 0.0);
  EXPECT_EQ(r.value("ticks"), "50");
  EXPECT_EQ(r.value("non_finite"), "0");
  EXPECT_EQ(r.value("rejected"), "0");
  // Every aircraft sends its first ESPDU, so the sink saw at least one datagram each.
  EXPECT_GE(std::stoull(r.value("sink_datagrams")), 120u);
  // The mix is a mix: some aircraft climb, some descend, some turn.
  EXPECT_GT(std::stoi(r.value("climbing")), 0);
  EXPECT_GT(std::stoi(r.value("descending")), 0);
  EXPECT_GT(std::stoi(r.value("turning")), 0);
}

// The memory line: RSS of the empty process and per aircraft over it. 2000 aircraft are 5-6 MB,
// far above the page granularity and the allocator's slack. The bound is issue 12's budget
// with room (docs/performance.md: 2.8 KB measured; 12.5 KB before the cold state moved out).
TEST(BenchTool, ReportsResidentMemoryPerAircraft) {
  const BenchRun r = bench("--aircraft 2000 --duration 1 --threads 1 --no-dis");
  ASSERT_EQ(r.status, 0);
  const double empty_mb = std::stod(r.value("rss_empty_mb"));
  const double fleet_mb = std::stod(r.value("rss_fleet_mb"));
  EXPECT_GT(empty_mb, 1.0);
  EXPECT_GT(fleet_mb, empty_mb + 2000 * 1024 / 1048576.0);  // more than 1 KB per aircraft
  const double per_aircraft = std::stod(r.value("bytes_per_aircraft_created"));
  EXPECT_GT(per_aircraft, 1024.0);
  EXPECT_LT(per_aircraft, 4096.0);
  EXPECT_GE(std::stod(r.value("bytes_per_aircraft")), per_aircraft * 0.99);
}

TEST(BenchTool, RealTimeEndsWithLatenessAndCpu) {
  const BenchRun r = bench("--aircraft 40 --duration 1 --real-time --threads 1");
  ASSERT_EQ(r.status, 0);
  ASSERT_FALSE(r.lines.empty());
  EXPECT_TRUE(std::regex_match(
      r.lines.back(),
      std::regex(R"(lateness_p99_ms=[0-9]+(\.[0-9]+)? cpu_percent=[0-9]+(\.[0-9]+)?)")))
      << r.lines.back();
}

TEST(BenchTool, SameSeedGivesTheSameStateAtOneAndTwoThreads) {
  const std::string base = "--aircraft 300 --duration 40 ";
  const BenchRun one = bench(base + "--threads 1 --seed 7");
  const BenchRun two = bench(base + "--threads 2 --seed 7");
  const BenchRun other = bench(base + "--threads 1 --seed 8");
  ASSERT_EQ(one.status, 0);
  ASSERT_EQ(two.status, 0);
  ASSERT_EQ(other.status, 0);
  ASSERT_FALSE(one.value("state_digest").empty());
  EXPECT_EQ(one.value("state_digest"), two.value("state_digest"));
  EXPECT_EQ(one.value("pdus_per_sim_s"), two.value("pdus_per_sim_s"));
  EXPECT_NE(one.value("state_digest"), other.value("state_digest"));
}

// Past one DIS application's 65,533 entities (issue 12 target 4): the fleet is spread over two
// application IDs, the sink hears Entity State PDUs from both, every datagram sent arrives (no
// drop at the sink's large buffer) and none failed to send.
TEST(BenchTool, MoreThanOneApplicationOfAircraftGoesOutUnderTwoApplicationIds) {
  const BenchRun r = bench("--aircraft 65600 --duration 0.2 --threads 1");
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(r.value("dis_applications"), "2");
  EXPECT_EQ(r.value("sink_applications"), "2");
  EXPECT_EQ(r.value("send_errors"), "0");
  EXPECT_EQ(r.value("sink_drops"), "0");
  EXPECT_EQ(r.value("sink_datagrams"), r.value("datagrams"));
  // The first tick: the first ESPDU and IFF PDU of every aircraft, in batches of 1,024 at most.
  EXPECT_GE(std::stoull(r.value("datagrams")), 2u * 65600u);
  EXPECT_LE(std::stoull(r.value("send_calls")), std::stoull(r.value("datagrams")) / 1024 + 4);
}

TEST(BenchTool, WithoutDisNothingIsSent) {
  const BenchRun r = bench("--aircraft 50 --duration 2 --no-dis");
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(r.value("pdus_per_s"), "0");
}

TEST(BenchTool, BadArgumentsExitWithAnErrorAndNoResult) {
  for (const char* args :
       {"--aircraft 0 --duration 1", "--aircraft 10", "--aircraft 1000001 --duration 1",
        "--aircraft 10 --duration 1 --dis-dest nonsense",
        "--aircraft 10 --duration 1 --dis-bundle 5"}) {
    const BenchRun r = bench(args);
    EXPECT_NE(r.status, 0) << args;
    for (const auto& l : r.lines)
      EXPECT_EQ(l.find("aircraft_steps_per_s="), std::string::npos) << args;
  }
}

}  // namespace

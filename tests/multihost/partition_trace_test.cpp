// N partitions fly exactly what one process flies (issue 16 evidence): the union of the
// partitions' --trace CSVs equals the single-process trace of the same scenario and seed, row for
// row at the printed precision. The default scenario has route flights, vectors, departures,
// ILS arrivals that land and leave, timed commands for aircraft of every partition, and every
// aircraft's navigation error processes (seeded per callsign, so they must not depend on N). Fast
// time, no DIS, no control socket: loopback only, nothing on the network at all.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "../integration/server_process_support.h"
#include "server/partition.h"

namespace tgf::itest {
namespace {

std::vector<std::string> rows_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::string> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line))
    if (!line.empty()) rows.push_back(line);
  return rows;
}

std::string callsign_of(const std::string& row) {
  const auto a = row.find(',');
  return row.substr(a + 1, row.find(',', a + 1) - a - 1);
}

/// The default scenario with every aircraft's navigation errors on (GPS, piloted FTE, ILS beam
/// bends), so each aircraft's random streams shape its trace: with a different --seed on one
/// partition the union differs from the single run in hundreds of rows.
std::filesystem::path noisy_scenario(const TempDir& dir) {
  std::ifstream in(TGF_SOURCE_DIR "/config/scenarios/default.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "\nenvironment:\n";
  const auto at = text.find(key);
  EXPECT_NE(at, std::string::npos);
  text.insert(at + key.size(), "  navigation: {source: gps, fte: piloted, ils: true}\n");
  return dir.write("noisy.yaml", text);
}

std::vector<std::string> run_trace(const TempDir& dir, const std::string& name,
                                   const std::vector<std::string>& extra) {
  const auto trace = dir.path() / (name + ".csv");
  std::vector<std::string> args{"--scenario", noisy_scenario(dir).string(),
                                "--fast-time", "--duration",   "400",  "--no-dis",
                                "--no-control", "--seed",      "7",    "--threads",
                                "1",            "--trace",     trace.string(),
                                "--trace-interval", "2"};
  args.insert(args.end(), extra.begin(), extra.end());
  const RunResult r = run_server(args, dir, 120s);
  EXPECT_TRUE(r.status && r.status->exited && r.status->code == 0) << r.output;
  return rows_of(trace);
}

TEST(PartitionTrace, UnionOfThreePartitionsEqualsOneProcess) {
  TempDir dir;
  auto single = run_trace(dir, "single", {});
  ASSERT_GT(single.size(), 17u * 150u) << "the single run flew too little to compare";
  std::vector<std::string> all;
  for (unsigned k = 1; k <= 3; ++k) {
    const auto part = run_trace(dir, "part" + std::to_string(k),
                                {"--partition", std::to_string(k) + "/3"});
    ASSERT_FALSE(part.empty()) << "partition " << k << " flew nothing";
    std::set<std::string> callsigns;
    for (const auto& row : part) {
      callsigns.insert(callsign_of(row));
      ASSERT_EQ(server::partition_of(callsign_of(row), 3), k) << row;
    }
    EXPECT_GE(callsigns.size(), 4u) << "partition " << k;
    all.insert(all.end(), part.begin(), part.end());
  }
  // The same multiset of rows: sorted, element by element (a difference prints both rows).
  std::sort(single.begin(), single.end());
  std::sort(all.begin(), all.end());
  ASSERT_EQ(all.size(), single.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < all.size() && differ < 5; ++i)
    if (all[i] != single[i]) {
      ++differ;
      ADD_FAILURE() << "single: " << single[i] << "\nunion:  " << all[i];
    }
  EXPECT_EQ(differ, 0u);
}

TEST(PartitionTrace, OnePartitionOfOneIsTheWholeRun) {
  TempDir dir;
  const auto single = run_trace(dir, "single", {});
  const auto one = run_trace(dir, "one", {"--partition", "1/1"});
  EXPECT_EQ(single, one);
}

TEST(PartitionTrace, ABadPartitionIsRefusedAtStartUp) {
  TempDir dir;
  for (const char* bad : {"0/3", "4/3", "three", "1/0"}) {
    const RunResult r = run_server({"--fast-time", "--duration", "1", "--no-dis", "--no-control",
                                    "--partition", bad},
                                   dir, 60s);
    ASSERT_TRUE(r.status && r.status->exited) << r.output;
    EXPECT_EQ(r.status->code, 2) << r.output;
    EXPECT_NE(r.output.find("partition: '" + std::string(bad) + "' is not K/N"),
              std::string::npos)
        << r.output;
  }
}

}  // namespace
}  // namespace tgf::itest

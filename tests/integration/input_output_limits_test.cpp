// Issue 13 items 4 and 5 through the real tgf-server: input files are bounded and checked
// (/dev/zero, duplicate keys, a second document, errors naming the file and the field, a
// log file in a missing directory, an incomplete BADA directory), and output files report
// their write errors (--trace to /dev/full refused, a trace that hits the file-size limit
// logged once with whole rows kept).

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "server_process_support.h"

namespace tgf::itest {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

std::vector<std::string> head_args(const TempDir& dir, const fs::path& scenario) {
  const auto config = dir.write("server.yaml", "logging:\n  stats_interval_s: 0\n");
  return {"--config",   config.string(),  "--fleet",      TGF_SOURCE_DIR "/config/aircraft",
          "--scenario", scenario.string(), "--no-control", "--no-dis"};
}

void expect_refused(std::vector<std::string> args, const TempDir& dir,
                    const std::vector<std::string>& needles) {
  const auto r = run_server(args, dir);
  ASSERT_TRUE(r.status && r.status->exited) << r.output;
  EXPECT_NE(r.status->code, 0) << r.output;
  for (const auto& n : needles) EXPECT_THAT(r.output, HasSubstr(n));
  EXPECT_THAT(r.output, Not(HasSubstr("running: dt="))) << "it started the simulation anyway";
}

std::string aircraft(const std::string& callsign, const std::string& extra = "") {
  return "  - {callsign: " + callsign +
         ", type: A320, lat: 40.6, lon: -73.8, heading_deg: 90, alt: 9000, speed: 250" + extra +
         "}\n";
}

TEST(InputLimits, AScenarioThatIsDevZeroIsRefusedAtOnce) {
  // It grew the server to 3 GB in 19 s (issue 13); a link named .yaml is no way round.
  TempDir dir;
  fs::create_symlink("/dev/zero", dir.path() / "zero.yaml");
  expect_refused(head_args(dir, dir.path() / "zero.yaml"), dir,
                 {"zero.yaml: scenario file: not a regular file"});
}

TEST(InputLimits, DuplicateKeysAndASecondDocumentAreRefused) {
  TempDir dir;
  // `lat: 40.6, lat: 95` flew at 40.6 (issue 13).
  const auto dup = dir.write("dup.yaml", "aircraft:\n" + aircraft("D1", ", lat: 95"));
  expect_refused(head_args(dir, dup), dir, {"dup.yaml:2:", "aircraft[0].lat: duplicate key"});
  const auto two = dir.write("two.yaml", "aircraft:\n" + aircraft("T1") + "---\naircraft: []\n");
  expect_refused(head_args(dir, two), dir, {"two.yaml:4:1: a second YAML document"});
  const auto config = dir.write("dup-config.yaml", "speed: 1\nspeed: 50\n");
  auto args = head_args(dir, dir.write("ok.yaml", "aircraft:\n" + aircraft("C1")));
  args[1] = config.string();
  expect_refused(args, dir, {"dup-config.yaml:2:1: speed: duplicate key"});
}

TEST(InputLimits, AScenarioErrorNamesTheFileAndTheFieldNotTheScenarioName) {
  // It said `probe:4: DUPLICATE T1` (issue 13).
  TempDir dir;
  const auto s = dir.write("dups.yaml", "name: probe\naircraft:\n" + aircraft("T1") + aircraft("T1"));
  const auto r = run_server(head_args(dir, s), dir);
  ASSERT_TRUE(r.status && r.status->exited) << r.output;
  EXPECT_NE(r.status->code, 0);
  EXPECT_THAT(r.output, HasSubstr("dups.yaml:4:5: aircraft[1]: DUPLICATE"));
  EXPECT_THAT(r.output, Not(HasSubstr("probe:")));
}

TEST(InputLimits, BinaryInAScenarioIsEscapedInTheMessage) {
  TempDir dir;
  const auto s = dir.write("bin.yaml", "aircraft:\n" + aircraft("B1", ", squawk: \"\\x01\\x7f\"") );
  const auto r = run_server(head_args(dir, s), dir);
  ASSERT_TRUE(r.status && r.status->exited) << r.output;
  EXPECT_NE(r.status->code, 0);
  EXPECT_THAT(r.output, HasSubstr("bin.yaml:2:"));
  EXPECT_THAT(r.output, HasSubstr("\\x01\\x7f"));
  EXPECT_EQ(r.output.find('\x01'), std::string::npos) << "raw control byte in the output";
}

TEST(InputLimits, ALogFileInAMissingDirectoryIsAnErrorNotANewDirectory) {
  TempDir dir;
  auto args = head_args(dir, dir.write("ok.yaml", "aircraft:\n" + aircraft("L1")));
  const auto log = dir.path() / "no-such-dir" / "tgf.log";
  args.insert(args.end(), {"--log-file", log.string()});
  expect_refused(args, dir, {"logging.file", "no-such-dir", "does not exist"});
  EXPECT_FALSE(fs::exists(dir.path() / "no-such-dir"));
}

TEST(InputLimits, ABadaDirectoryWithoutSynonymsIsRefusedWithTheReason) {
  // An empty, missing or binary SYNONYM.NEW was ignored: exit 0, BADA unused (issue 13).
  TempDir dir;
  const fs::path bada = dir.path() / "bada";
  fs::create_directories(bada);
  for (const auto& e : fs::directory_iterator(TGF_SOURCE_DIR "/tests/data/bada3-dummy"))
    if (e.path().extension() != ".NEW") fs::copy_file(e.path(), bada / e.path().filename());
  auto args = head_args(dir, dir.write("ok.yaml", "aircraft:\n" + aircraft("S1")));
  args.insert(args.end(), {"--bada", bada.string()});
  expect_refused(args, dir, {"holds no SYNONYM.NEW file"});
  { std::ofstream(bada / "SYNONYM.NEW") << ""; }
  expect_refused(args, dir, {"SYNONYM.NEW: no synonym line"});
  { std::ofstream(bada / "SYNONYM.NEW", std::ios::binary) << std::string("CD \0\0\x7f", 6); }
  expect_refused(args, dir, {"SYNONYM.NEW: byte 3 is \\x00: not a BADA text file"});
}

TEST(OutputErrors, TraceToDevFullIsRefused) {
  // It exited 0 with no warning (issue 13).
  TempDir dir;
  auto args = head_args(dir, dir.write("ok.yaml", "aircraft:\n" + aircraft("F1")));
  args.insert(args.end(), {"--fast-time", "--duration", "10", "--trace", "/dev/full"});
  expect_refused(args, dir, {"--trace /dev/full: not a regular file (refused)"});
  // --record needs DIS on; loopback only.
  args.erase(std::find(args.begin(), args.end(), "--no-dis"));
  args[args.size() - 2] = "--record";
  args.insert(args.end(), {"--dis-dest", "127.0.0.1:9"});
  expect_refused(args, dir, {"pcap /dev/full: not a regular file (refused)"});
}

TEST(OutputErrors, ATraceThatCannotBeWrittenIsLoggedOnceAndEndsWithAWholeRow) {
  // RLIMIT_FSIZE (inherited by the child, SIGXFSZ ignored) fails the trace's writes with
  // EFBIG at 200 kB, as a full disk fails them with ENOSPC.
  TempDir dir;
  std::string yaml = "aircraft:\n";
  for (int i = 0; i < 10; ++i) yaml += aircraft("W" + std::to_string(i));
  const auto trace = dir.path() / "trace.csv";
  auto args = head_args(dir, dir.write("ten.yaml", yaml));
  args.insert(args.end(), {"--fast-time", "--duration", "600", "--trace", trace.string(),
                           "--trace-interval", "0.1"});
  constexpr rlim_t kLimit = 200 * 1024;
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  rlimit lim = old;
  lim.rlim_cur = kLimit;
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &lim), 0);
  const auto r = run_server(args, dir);
  ::setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);

  ASSERT_TRUE(r.status && r.status->exited) << r.output;
  EXPECT_EQ(r.status->code, 0) << r.output;  // the run goes on; the trace is what failed
  const std::string warn = "--trace " + trace.string() + ": write failed: File too large";
  const auto first = r.output.find(warn);
  ASSERT_NE(first, std::string::npos) << r.output;
  // Logged once during the run (rate-limited to a minute; the run takes seconds) and once at
  // the end with the totals.
  const auto second = r.output.find(warn, first + 1);
  if (second != std::string::npos) {
    EXPECT_EQ(r.output.find(warn, second + 1), std::string::npos) << r.output;
  }
  EXPECT_THAT(r.output, HasSubstr("rows lost so far"));

  std::ifstream in(trace, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  ASSERT_FALSE(text.empty());
  EXPECT_LE(text.size(), kLimit);
  EXPECT_EQ(text.back(), '\n') << "the trace ends mid-row";
  std::istringstream lines(text);
  std::size_t rows = 0;
  for (std::string line; std::getline(lines, line); ++rows)
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), 22)  // 23 columns (trace_writer.cpp)
        << "row " << rows << ": " << line;
  EXPECT_GT(rows, 100u);
}

}  // namespace
}  // namespace tgf::itest

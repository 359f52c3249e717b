// The journal (server/journal.h): every verb's table example, journaled at a tick of a small
// simulation and replayed from the journal file, gives the same state bit for bit (so to_text
// loses nothing the replay needs, for verbs added later too); the format's lines read back; a
// bad line is refused with FILE:LINE; the writer's time records; the configuration check
// (journal_config.h) and the content fingerprints (file_fingerprint.h).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "server/command_parser.h"
#include "server/command_spec.h"
#include "server/file_fingerprint.h"
#include "server/journal.h"
#include "server/journal_config.h"
#include "server/journal_writer.h"
#include "server/simulation.h"
#include "server/state_digest.h"
#include "tests/server/flight_support.h"
#include "tests/server/simulation_support.h"

namespace tgf::server {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  TempDir() {
    path =
        fs::temp_directory_path() /
        ("tgf_journal_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(path / name, std::ios::binary) << text;
    return path / name;
  }
  fs::path path;
};

using test::parsed;

std::unique_ptr<Simulation> small_simulation() {
  SimulationConfig c;
  c.as_fast_as_possible = true;
  c.threads = 1;
  c.dis_enabled = false;
  c.stats_interval_s = 0.0;
  c.navdata_dir = TGF_SOURCE_DIR "/config/navdata";
  return std::make_unique<Simulation>(c, test::shipped_fleet(), perf::GlobalParams{});
}

constexpr int kTicksBefore = 7, kTicksAfter = 60;

TEST(JournalReplay, EveryJournaledExampleReplaysToTheSameStateBitForBit) {
  TempDir dir;
  int replayed = 0;
  for (const CommandSpec& spec : command_table()) {
    if (spec.scope != Scope::simulation) continue;
    SCOPED_TRACE(std::string(spec.example));
    const fs::path file = dir.path / (std::string(spec.verb) + ".journal");
    std::uint64_t digest = 0;
    {
      auto sim = small_simulation();
      sim->set_journal(std::make_unique<JournalWriter>(file, JournalHeader{}));
      std::vector<std::string> setup = {"DEFWPT SPY 52.54 4.85", "DEFWPT EEL 53.16 6.67",
                                        "DEFWPT TOPPA 53.3 7.5",
                                        // more decimals than to_text keeps: the journaled run
                                        // applies the line as journaled, so the replay agrees
                                        "CRE KLM9 B738 52.123456789012345 4.9876543210987 77.7 "
                                        "FL231 263.123456789"};
      if (spec.verb != "CRE") {
        setup.push_back("CRE KLM123 A320 52.3 4.76 90 FL240 280");
        setup.push_back("ROUTE KLM123 SPY EEL TOPPA");
      }
      // As command_table_test.cpp prepares them: GOAROUND needs an approach, TAKEOFF a runway.
      if (spec.verb == "GOAROUND") setup.push_back("ILS KLM123 KJFK/04L");
      if (spec.verb == "TAKEOFF") setup.push_back("CRE DAL12 B738 KJFK/22R");
      for (const auto& line : setup) EXPECT_TRUE(sim->apply(parsed(line)).ok) << line;
      for (int i = 0; i < kTicksBefore; ++i) sim->tick();
      // The example at tick kTicksBefore: a replay that applied it one tick off would differ.
      const Reply applied = sim->apply(parsed(spec.example));
      EXPECT_TRUE(applied.ok) << spec.example << ": " << applied.message;
      for (int i = 0; i < kTicksAfter; ++i) sim->tick();
      digest = state_digest(sim->flights());
    }
    const Journal journal = read_journal(file);
    ASSERT_FALSE(journal.records.empty());
    EXPECT_EQ(journal.records.back().tick, static_cast<std::uint64_t>(kTicksBefore));
    auto replay = small_simulation();
    replay->set_replay(journal);
    for (int i = 0; i < kTicksBefore + kTicksAfter; ++i) replay->tick();
    EXPECT_EQ(digest_hex(state_digest(replay->flights())), digest_hex(digest));
    EXPECT_FALSE(replay->replay_diverged());
    EXPECT_EQ(replay->aircraft_count(),
              spec.verb == "RESET" ? 0u
              : spec.verb == "DEL" ? 1u
              : spec.verb == "TAKEOFF" ? 3u
                                       : 2u);
    ++replayed;
  }
  EXPECT_GE(replayed, 21);
}

TEST(JournalReplay, AReplayThatAnswersOtherwiseThanTheRunIsReportedAsDiverged) {
  const std::string text =
      "tgf-journal 1\nclock fast\n"
      "cmd 0 api OK HDG NOSUCH 90\n";  // no such aircraft: UNKNOWN_CALLSIGN
  auto replay = small_simulation();
  replay->set_replay(parse_journal(text, "j"));
  replay->tick();
  EXPECT_TRUE(replay->replay_diverged());
}

TEST(JournalFormat, TheWrittenLinesReadBack) {
  JournalHeader h;
  h.settings = {{"dt_s", "0.1", 0}, {"bada_dir", "", 0}};
  h.inputs = {{"scenario", "fnv1a64:0123456789abcdef:1", "/a b/c.yaml", 0},
              {"bada", "none", "", 0}};
  h.clock = JournalClock::paced;
  const std::string text =
      journal_header_text(h) +
      journal_command_line(0, "scenario", "OK", "CRE A1 A320 52 4 90 FL100 250") +
      journal_dis_line(3, true) + journal_time_line(3, -512, 100000000) +
      journal_command_line(4, "control", "UNKNOWN_CALLSIGN", "HDG X1 90") +
      journal_dis_line(9, false) + journal_end_line(12, 0xfedcba9876543210ull);
  const Journal j = parse_journal(text, "t");
  ASSERT_EQ(j.header.settings.size(), 2u);
  EXPECT_EQ(j.header.settings[0].key, "dt_s");
  EXPECT_EQ(j.header.settings[0].value, "0.1");
  EXPECT_EQ(j.header.settings[1].value, "");
  ASSERT_EQ(j.header.inputs.size(), 2u);
  EXPECT_EQ(j.header.inputs[0].path, "/a b/c.yaml");
  EXPECT_EQ(j.header.inputs[1].fingerprint, "none");
  EXPECT_EQ(j.header.clock, JournalClock::paced);
  ASSERT_EQ(j.records.size(), 5u);
  EXPECT_EQ(j.records[0].source, "scenario");
  EXPECT_EQ(j.records[0].text, "CRE A1 A320 52 4 90 FL100 250");
  EXPECT_EQ(j.records[1].kind, JournalRecord::Kind::dis_freeze);
  EXPECT_EQ(j.records[2].kind, JournalRecord::Kind::time);
  EXPECT_EQ(j.records[2].offset_ns, -512);
  EXPECT_EQ(j.records[2].step_ns, 100000000);
  EXPECT_EQ(j.records[3].reply, "UNKNOWN_CALLSIGN");
  EXPECT_EQ(j.records[3].tick, 4u);
  EXPECT_EQ(j.records[4].kind, JournalRecord::Kind::dis_resume);
  ASSERT_TRUE(j.end);
  EXPECT_EQ(j.end->tick, 12u);
  EXPECT_EQ(j.end->digest, 0xfedcba9876543210ull);
}

TEST(JournalFormat, ABadLineIsRefusedWithFileAndLine) {
  const std::string head = "tgf-journal 1\n# comment\n\nclock fast\n";  // 4 lines
  struct Case {
    std::string text, line, why;
  };
  const std::vector<Case> cases = {
      {"tgf-journal 2\n", "j:1:", "version 2 is not supported"},
      {"# x\nhello\n", "j:2:", "not a tgf journal"},
      {head + "bogus 1 2\n", "j:5:", "unknown record 'bogus'"},
      {head + "cmd 0 control OK HDG KLM1\n", "j:5:", "ARG_COUNT"},
      {head + "cmd 0 control OK FLY KLM1 90\n", "j:5:", "UNKNOWN_VERB"},
      {head + "cmd 0 control OK AUTH secret\n", "j:5:", "session command"},
      {head + "cmd x control OK LIST\n", "j:5:", "tick 'x'"},
      {head + "cmd 3 control OK LIST\ncmd 2 control OK LIST\n", "j:6:", "before the previous"},
      {head + "cmd 0 socket OK LIST\n", "j:5:", "source 'socket'"},
      {head + "cmd 0 control MAYBE LIST\n", "j:5:", "reply 'MAYBE'"},
      {head + "time 0 5 100\n", "j:5:", "clock is fast"},
      {head + "dis 0 thaw\n", "j:5:", "not freeze or resume"},
      {head + "end 1 state_digest=12345\n", "j:5:", "16 hex digits"},
      {head + "end 1 state_digest=0123456789abcdef\ncmd 1 api OK LIST\n",
       "j:6:", "nothing may follow"},
      {head + "cmd 0 api OK LIST\nsetting seed 1\n", "j:6:", "header lines come first"},
      {"tgf-journal 1\ncmd 0 api OK LIST\n", "j:2:", "before the 'clock' line"},
      {"tgf-journal 1\nclock slow\n", "j:2:", "not paced or fast"},
      {"tgf-journal 1\nsetting seed 1\nsetting seed 2\nclock fast\n", "j:3:", "given twice"},
      {"tgf-journal 1\ninput fleet md5:abc /x\nclock fast\n", "j:2:", "fingerprint"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.text);
    try {
      parse_journal(c.text, "j");
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(c.line, 0), 0u) << what;
      EXPECT_NE(what.find(c.why), std::string::npos) << what;
    }
  }
  EXPECT_THROW(parse_journal("", "j"), Error);
  EXPECT_THROW(read_journal("/nonexistent/tgf.journal"), Error);
}

TEST(JournalWriter, TimeRecordsOnlyWhereTheStepDoesNotPredictTheTick) {
  TempDir dir;
  const fs::path file = dir.path / "w.journal";
  {
    JournalHeader h;
    h.clock = JournalClock::paced;
    JournalWriter w(file, h);
    w.clock(0, -700, 100);  // first: always
    w.clock(1, -600, 100);  // predicted
    w.clock(2, -500, 100);  // predicted
    w.clock(3, 5000, 50);   // re-anchored: recorded
    w.clock(4, 5050, 50);   // predicted
    w.command(4, "control", "OK", "PAUSE");
    w.end(5, 0x1234);
  }
  const Journal j = read_journal(file);
  ASSERT_EQ(j.records.size(), 3u);
  EXPECT_EQ(j.records[0].tick, 0u);
  EXPECT_EQ(j.records[0].offset_ns, -700);
  EXPECT_EQ(j.records[1].tick, 3u);
  EXPECT_EQ(j.records[1].step_ns, 50);
  EXPECT_EQ(j.records[2].text, "PAUSE");
  ASSERT_TRUE(j.end);
  EXPECT_EQ(j.end->digest, 0x1234u);
  EXPECT_THROW(JournalWriter(dir.path / "no" / "such" / "dir.journal", JournalHeader{}), Error);
}

TEST(FileFingerprint, ContentDecidesNotPlaceOrOrder) {
  TempDir dir;
  // An empty folder hashes nothing: the FNV-1a 64 offset basis (Fowler, Noll, Vo; IETF
  // draft-eastlake-fnv), 0xcbf29ce484222325.
  fs::create_directories(dir.path / "empty");
  EXPECT_EQ(file_fingerprint(dir.path / "empty"), "fnv1a64:cbf29ce484222325:0");
  EXPECT_EQ(file_fingerprint(""), "none");
  EXPECT_THROW(file_fingerprint(dir.path / "missing"), Error);

  fs::create_directories(dir.path / "a" / "sub");
  fs::create_directories(dir.path / "b" / "sub");
  dir.write("a/x.yaml", "one");
  dir.write("a/sub/y.yaml", "two");
  dir.write("b/sub/y.yaml", "two");  // the other order of creation
  dir.write("b/x.yaml", "one");
  EXPECT_EQ(file_fingerprint(dir.path / "a"), file_fingerprint(dir.path / "b"));
  EXPECT_NE(file_fingerprint(dir.path / "a").find(":2"), std::string::npos);
  EXPECT_EQ(file_fingerprint(dir.path / "a" / "x.yaml"),
            file_fingerprint(dir.path / "b" / "x.yaml"));
  dir.write("b/sub/y.yaml", "twO");
  EXPECT_NE(file_fingerprint(dir.path / "a"), file_fingerprint(dir.path / "b"));
  fs::rename(dir.path / "b" / "sub" / "y.yaml", dir.path / "b" / "sub" / "z.yaml");
  dir.write("b/sub/z.yaml", "two");  // same bytes, another name
  EXPECT_NE(file_fingerprint(dir.path / "a"), file_fingerprint(dir.path / "b"));
}

TEST(JournalConfig, DifferencesNameTheSettingOrInputAndTheJournalLine) {
  ServerConfig c = default_server_config();
  c.scenario = fs::path(TGF_CONFIG_DIR) / "scenarios" / "default.yaml";
  const JournalHeader original = journal_header(c);
  // Round trip through the text, as a replay reads it.
  const Journal j = parse_journal(journal_header_text(original), "run.journal");
  for (const auto& s : j.header.settings) {
    const Setting* found = nullptr;
    for (const Setting& t : server_settings())
      if (journal_key(t) == s.key) found = &t;
    ASSERT_NE(found, nullptr) << s.key;
    EXPECT_FALSE(journal_run_local(*found)) << s.key;
  }
  for (const Setting& t : server_settings()) {
    if (journal_key(t) == "threads" || journal_key(t) == "trace.record_pcap") {
      EXPECT_TRUE(journal_run_local(t)) << journal_key(t);
    }
  }
  EXPECT_TRUE(journal_differences(j, journal_header(c)).empty());

  ServerConfig adopted = default_server_config();
  adopted.sim.seed = 77;
  adopted.sim.threads = 3;  // run-local: free
  EXPECT_TRUE(adopt_journal_settings(j.header, adopted).empty());
  EXPECT_EQ(adopted.sim.seed, c.sim.seed);
  EXPECT_EQ(adopted.sim.threads, 3u);

  ServerConfig other = c;
  other.sim.seed = 77;
  other.sim.threads = 3;
  other.unknown_type = "refuse";  // and so no type stand-in table
  const auto d = journal_differences(j, journal_header(other));
  ASSERT_EQ(d.size(), 3u);
  EXPECT_NE(d[0].find("setting seed: the journal (line "), std::string::npos) << d[0];
  EXPECT_NE(d[0].find("has '1', this run '77'"), std::string::npos) << d[0];
  EXPECT_NE(d[1].find("setting unknown_type"), std::string::npos) << d[1];
  EXPECT_NE(d[2].find("input type_standins"), std::string::npos) << d[2];
  EXPECT_NE(d[2].find("other content"), std::string::npos) << d[2];

  const Journal unknown = parse_journal("tgf-journal 1\nsetting warp_factor 9\nclock fast\n", "j");
  ServerConfig x = default_server_config();
  const auto p = adopt_journal_settings(unknown.header, x);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NE(p[0].find("line 2: setting 'warp_factor'"), std::string::npos) << p[0];
}

}  // namespace
}  // namespace tgf::server

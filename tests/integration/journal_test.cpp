// tgf-server --journal / --replay-journal end to end (issue 14 item 3): a paced run of the
// default scenario takes pilot commands on the control socket at random instants (PAUSE/OP and
// RATE among them) and a DIS Stop/Freeze and Start/Resume from an exercise manager; its
// journal, replayed as fast as possible at 1 and at 2 worker threads and once paced, ends with
// the same state_digest on the last log line, and the DIS PDUs the runs recorded (--record) are
// byte-identical apart from their timestamps. A journal edited by hand with a bad line is
// refused with FILE:LINE, and a replay that would load other data or settings says what
// differs. 127.0.0.1 only; the paced runs last a few seconds each.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "dis/pcap_reader.h"
#include "dis/simulation_management_pdu.h"
#include "server_process_support.h"

namespace tgf::itest {
namespace {

namespace fs = std::filesystem;
const std::string kSrc = TGF_SOURCE_DIR;

std::vector<std::string> data_args(const DisReceiver& dis) {
  return {"--fleet",          kSrc + "/config/aircraft",
          "--navdata",        kSrc + "/config/navdata",
          "--dis-dest",       dis.endpoint(),
          "--stats-interval", "0"};
}

/// The digest of the last log line "tgf-server: clean stop state_digest=<16 hex>", "" if none.
std::string last_line_digest(const std::string& log) {
  std::istringstream in(log);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  const std::string key = "clean stop state_digest=";
  const auto at = last.find(key);
  return at == std::string::npos ? std::string() : last.substr(at + key.size());
}

/// Every DIS PDU of a capture, in order, with its timestamp (header bytes 4-7) zeroed.
std::vector<std::vector<std::byte>> pdus_without_timestamps(const fs::path& pcap) {
  std::vector<std::vector<std::byte>> out;
  dis::PcapReader reader(pcap.string());
  dis::PcapRecord r;
  while (reader.next(r)) {
    EXPECT_TRUE(r.udp);
    const auto p = r.payload;
    for (std::size_t at = 0; at < p.size();) {
      if (p.size() - at < 12) {
        ADD_FAILURE() << pcap << " record " << r.index << ": a PDU header cut short";
        break;
      }
      const std::size_t length =
          (std::to_integer<std::size_t>(p[at + 8]) << 8) | std::to_integer<std::size_t>(p[at + 9]);
      if (length < 12 || length > p.size() - at) {
        ADD_FAILURE() << pcap << " record " << r.index << ": PDU length " << length;
        break;
      }
      std::vector<std::byte> pdu(p.begin() + static_cast<std::ptrdiff_t>(at),
                                 p.begin() + static_cast<std::ptrdiff_t>(at + length));
      for (std::size_t i = 4; i < 8; ++i) pdu[i] = std::byte{0};
      out.push_back(std::move(pdu));
      at += length;
    }
  }
  return out;
}

void expect_same_pdus(const fs::path& a, const fs::path& b) {
  const auto x = pdus_without_timestamps(a), y = pdus_without_timestamps(b);
  EXPECT_GT(x.size(), 100u) << a;
  EXPECT_EQ(x.size(), y.size()) << a << " vs " << b;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
    if (x[i] != y[i]) {
      ADD_FAILURE() << "PDU " << i << " of " << x.size() << " differs (type "
                    << std::to_integer<int>(x[i][2]) << " vs " << std::to_integer<int>(y[i][2])
                    << ")";
      return;
    }
}

/// Sends a Stop/Freeze (or Start/Resume) to site 1 application 1 (the defaults) until it is
/// acknowledged; false after the deadline.
bool exercise_control(UdpSocket& manager, std::uint16_t port, bool freeze, std::uint32_t id) {
  std::array<std::byte, 64> bytes{};
  std::size_t n = 0;
  if (freeze) {
    dis::StopFreezePdu p;
    p.originating = {42, 7, 0};
    p.receiving = {1, 1, 0};
    p.request_id = id;
    p.reason = 1;
    n = dis::encode(p, bytes);
  } else {
    dis::StartResumePdu p;
    p.originating = {42, 7, 0};
    p.receiving = {1, 1, 0};
    p.request_id = id;
    n = dis::encode(p, bytes);
  }
  const auto deadline = Clock::now() + kLongWait;
  while (Clock::now() < deadline) {
    manager.send_to(port, bytes.data(), n);
    if (auto reply = manager.receive(500ms)) {
      dis::AcknowledgePdu ack;
      if (dis::decode(*reply, ack) == dis::DecodeStatus::ok && ack.request_id == id) return true;
    }
  }
  return false;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct JournaledRun {
  TempDir dir;
  DisReceiver dis;
  fs::path journal, pcap;
  std::uint16_t listen_port = free_udp_port();
  std::string digest, log;
  std::vector<std::string> commands;
};

/// The paced run, once for the whole suite (it is the slow part).
void record(JournaledRun& r) {
  r.journal = r.dir.path() / "run.journal";
  r.pcap = r.dir.path() / "run.pcap";
  {
    auto args = data_args(r.dis);
    args.insert(args.end(),
                {"--scenario", kSrc + "/config/scenarios/default.yaml", "--control", "127.0.0.1:0",
                 "--threads", "2", "--duration", "7", "--dis-listen", std::to_string(r.listen_port),
                 "--journal", r.journal.string(), "--record", r.pcap.string()});
    ServerProcess server(args, r.dir.path() / "run.log");
    const auto port = server.control_port();
    if (!port) {
      ADD_FAILURE() << "no control port: " << server.log();
      return;
    }
    ControlClient control(*port);
    // Random instants: reproducible from the test's seed (--gtest_random_seed).
    std::mt19937 rng(static_cast<unsigned>(::testing::UnitTest::GetInstance()->random_seed()));
    std::uniform_int_distribution<int> pause_ms(30, 300);
    r.commands = {"HDG DAL401 180",
                  "ALT AAL212 FL200",
                  "RATE 2",
                  "SPD BAW117 M0.80",
                  "CRE TST1 A320 40.8 -73.5 90 FL120 250",
                  "PAUSE",
                  "SQUAWK EDV515 7000",
                  "OP",
                  "RATE 1",
                  "VS JBU618 1500",
                  "IDENT EDV515",
                  "DIRECT DAL401 JFK090020",
                  "DEL N172SP",
                  "HDG TST1 45 L"};
    UdpSocket manager;
    for (const auto& c : r.commands) {
      std::this_thread::sleep_for(std::chrono::milliseconds(pause_ms(rng)));
      const std::string reply = control.request(c);
      EXPECT_EQ(reply.rfind("OK", 0), 0u) << c << ": " << reply;
      if (c.rfind("IDENT", 0) == 0) {  // an exercise manager's freeze between two commands
        EXPECT_TRUE(exercise_control(manager, r.listen_port, true, 7001));
        std::this_thread::sleep_for(std::chrono::milliseconds(pause_ms(rng)));
        EXPECT_TRUE(exercise_control(manager, r.listen_port, false, 7002));
      }
    }
    const auto exit = server.wait_exit();
    r.log = server.log();
    EXPECT_TRUE(exit && exit->exited && exit->code == 0) << r.log;
    r.digest = last_line_digest(r.log);
  }
}

const JournaledRun& journaled_run() {
  static JournaledRun run;
  static const bool recorded = (record(run), true);
  (void)recorded;
  return run;
}

TEST(Journal, APacedRunRecordsItsCommandsWithTheirTicksAndItsClock) {
  const auto& run = journaled_run();
  ASSERT_EQ(run.digest.size(), 16u) << "last line: " << run.log;
  const std::string j = read_text(run.journal);
  EXPECT_EQ(j.rfind("tgf-journal 1\n", 0), 0u);
  EXPECT_NE(j.find("\nclock paced\n"), std::string::npos);
  EXPECT_NE(j.find("\ninput scenario fnv1a64:"), std::string::npos);
  EXPECT_NE(j.find("\nsetting seed 1\n"), std::string::npos);
  for (const auto& c : run.commands) {
    // Canonical text: FL200 is written in feet, the left turn as L.
    const std::string verb = c.substr(0, c.find(' '));
    EXPECT_NE(j.find(" control OK " + verb), std::string::npos) << c;
  }
  EXPECT_NE(j.find(" control OK ALT AAL212 20000\n"), std::string::npos);
  EXPECT_NE(j.find("cmd 0 scenario OK CRE DAL401 "), std::string::npos);
  EXPECT_NE(j.find(" freeze\n"), std::string::npos);
  EXPECT_NE(j.find(" resume\n"), std::string::npos);
  // RATE and OP re-anchor the schedule: more than the first tick's time record.
  std::size_t times = 0;
  for (auto at = j.find("\ntime "); at != std::string::npos; at = j.find("\ntime ", at + 1))
    ++times;
  EXPECT_GE(times, 3u);
  EXPECT_NE(j.find("\nend "), std::string::npos);
  EXPECT_NE(j.find(" state_digest=" + run.digest + "\n"), std::string::npos);
}

TEST(Journal, ReplayedInFastTimeAtOneAndTwoThreadsItEndsInTheSameStateWithTheSamePdus) {
  const auto& run = journaled_run();
  ASSERT_EQ(run.digest.size(), 16u) << run.log;
  for (const std::string threads : {"1", "2"}) {
    SCOPED_TRACE("threads " + threads);
    const fs::path pcap = run.dir.path() / ("replay" + threads + ".pcap");
    auto args = data_args(run.dis);
    args.insert(args.end(), {"--replay-journal", run.journal.string(), "--fast-time", "--threads",
                             threads, "--record", pcap.string()});
    const auto r = run_server(args, run.dir);
    ASSERT_TRUE(r.status && r.status->exited) << r.output;
    EXPECT_EQ(r.status->code, 0) << r.output;
    EXPECT_EQ(last_line_digest(r.output), run.digest) << r.output;
    EXPECT_NE(r.output.find("state_digest=" + run.digest + " as in"), std::string::npos)
        << r.output;
    expect_same_pdus(run.pcap, pcap);
  }
}

TEST(Journal, ReplayedPacedItEndsInTheSameStateWithTheSamePdus) {
  const auto& run = journaled_run();
  ASSERT_EQ(run.digest.size(), 16u) << run.log;
  const fs::path pcap = run.dir.path() / "paced.pcap";
  auto args = data_args(run.dis);
  args.insert(args.end(), {"--replay-journal", run.journal.string(), "--record", pcap.string()});
  const auto r = run_server(args, run.dir);
  ASSERT_TRUE(r.status && r.status->exited) << r.output;
  EXPECT_EQ(r.status->code, 0) << r.output;
  EXPECT_EQ(last_line_digest(r.output), run.digest) << r.output;
  expect_same_pdus(run.pcap, pcap);
}

TEST(Journal, AHandEditedJournalWithABadLineIsRefusedWithFileAndLine) {
  const auto& run = journaled_run();
  std::istringstream in(read_text(run.journal));
  std::string text, line;
  std::size_t n = 0, bad = 0;
  while (std::getline(in, line)) {
    ++n;
    if (!bad && line.find(" control OK HDG DAL401 ") != std::string::npos) {
      line = line.substr(0, line.find("HDG")) + "HDG DAL401 north";
      bad = n;
    }
    text += line + "\n";
  }
  ASSERT_NE(bad, 0u);
  TempDir dir;
  const auto edited = dir.write("edited.journal", text);
  const auto r = run_server({"--replay-journal", edited.string(), "--fast-time"}, dir);
  ASSERT_TRUE(r.status && r.status->exited) << r.output;
  EXPECT_EQ(r.status->code, 2) << r.output;
  EXPECT_NE(
      r.output.find(edited.string() + ":" + std::to_string(bad) + ": command 'HDG DAL401 north'"),
      std::string::npos)
      << r.output;
  EXPECT_EQ(r.output.find("running:"), std::string::npos) << "refused before it starts";
}

TEST(Journal, AReplayThatWouldLoadOtherDataOrSettingsSaysWhatDiffers) {
  const auto& run = journaled_run();
  TempDir dir;
  std::string scenario = read_text(kSrc + "/config/scenarios/default.yaml");
  const auto at = scenario.find("heading_deg: 225");
  ASSERT_NE(at, std::string::npos);
  scenario.replace(at, 16, "heading_deg: 226");
  const auto changed = dir.write("changed.yaml", scenario);
  const auto r = run_server({"--replay-journal", run.journal.string(), "--fast-time", "--seed", "9",
                             "--scenario", changed.string()},
                            dir);
  ASSERT_TRUE(r.status && r.status->exited) << r.output;
  EXPECT_EQ(r.status->code, 2) << r.output;
  EXPECT_NE(r.output.find("does not match the journaled run"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("setting seed: the journal (line "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("has '1', this run '9'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("input scenario: the journal"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(changed.string() + "): other content"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace tgf::itest

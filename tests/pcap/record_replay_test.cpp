// Recording and replay end to end, 127.0.0.1 only: tgf-monitor --record captures a real
// tgf-server run of the default scenario; tshark (Wireshark's dissectors, an independent
// decoder) reads the file and decodes every frame as a DIS PDU with good IP and UDP checksums;
// tgf-replay sends the capture into a second tgf-monitor, which shows the same entities at the
// same positions; a corrupt capture is refused by tgf-replay before anything is sent.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../dis/test_support.h"
#include "dis/pcap_writer.h"
#include "../integration/server_process_support.h"

namespace tgf::dis {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kBin = TGF_BIN_DIR;
const std::string kSrc = TGF_SOURCE_DIR;

struct Seen {
  std::map<std::string, json> last;  // by callsign: the last entity_state line
  json summary;
  std::uint64_t entity_states = 0, iffs = 0;
};

// Starts tgf-monitor (JSON lines) and returns its stream after the "listening" line.
FILE* start_monitor(const std::string& args, std::uint16_t& port) {
  FILE* m = ::popen((kBin + "/tgf-monitor --bind 127.0.0.1 --json " + args).c_str(), "r");
  std::string line;
  if (!m || !test::read_line(m, line)) return nullptr;
  port = json::parse(line).at("port").get<std::uint16_t>();
  return m;
}

Seen drain(FILE* m) {
  Seen s;
  std::string line;
  while (test::read_line(m, line)) {
    const json j = json::parse(line);
    if (j.value("event", "") == "summary") s.summary = j;
    if (j.value("pdu", "") == "entity_state") {
      ++s.entity_states;
      s.last[j.at("callsign").get<std::string>()] = j;
    }
    if (j.value("pdu", "") == "iff") ++s.iffs;
  }
  return s;
}

std::string run(const std::string& cmd, int& status) {
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) {
    status = -1;
    return "";
  }
  std::string out = test::read_all(p);
  status = ::pclose(p);
  return out;
}

TEST(RecordReplay, MonitorRecordsAServerRunThatTsharkAndReplayRead) {
  itest::TempDir dir;
  const fs::path pcap = dir.path() / "run.pcap";
  // The server first (its start-up may be slow on a loaded machine), then the monitor on the
  // port the server sends to: with a 1 s heartbeat every aircraft is heard within the 6 s.
  const std::uint16_t dis_port = itest::free_udp_port();
  const auto config = dir.write("server.yaml", "dis:\n  heartbeat_s: 1.0\nlogging:\n  stats_interval_s: 0\n");
  itest::ServerProcess server(
      {"--config", config.string(), "--fleet", kSrc + "/config/aircraft", "--navdata",
       kSrc + "/config/navdata", "--scenario", kSrc + "/config/scenarios/default.yaml",
       "--control", "127.0.0.1:0", "--dis-dest", "127.0.0.1:" + std::to_string(dis_port),
       "--threads", "1", "--speed", "1"},
      dir.path() / "server.log");
  ASSERT_TRUE(server.control_port()) << server.log();
  std::uint16_t port = 0;
  FILE* mon = start_monitor("--port " + std::to_string(dis_port) + " --duration 6 --record " + pcap.string(), port);
  ASSERT_NE(mon, nullptr);
  ASSERT_EQ(port, dis_port);
  const Seen rec = drain(mon);  // the monitor stops after 6 s
  EXPECT_EQ(::pclose(mon), 0);
  ASSERT_EQ(rec.last.size(), 17u) << "the default scenario's seventeen aircraft";
  const auto recorded = rec.summary.at("recorded").get<std::uint64_t>();
  EXPECT_EQ(recorded, rec.summary.at("pdus").get<std::uint64_t>())  // one PDU per datagram
      << rec.summary.dump();
  ASSERT_GT(recorded, 24u);

  if (!test::have_program("tshark")) {
    ADD_FAILURE() << "tshark not installed (tools/setup installs it)";
  } else {
    int st = 0;
    const std::string out = run("tshark -r " + pcap.string() + " -d udp.port==" + std::to_string(port) +
                                    ",dis -o ip.check_checksum:TRUE -o udp.check_checksum:TRUE"
                                    " -T fields -E separator=, -e frame.number -e dis.pdu_type"
                                    " -e ip.checksum.status -e udp.checksum.status -e "
                                    "dis.entity_marking 2>/dev/null",
                                st);
    ASSERT_EQ(st, 0) << out;
    std::istringstream lines(out);
    std::string line;
    std::uint64_t frames = 0, espdus = 0, iffs = 0;
    std::set<std::string> markings;
    while (std::getline(lines, line)) {
      ++frames;
      std::vector<std::string> f;
      std::stringstream ls(line);
      for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
      ASSERT_GE(f.size(), 4u) << line;
      EXPECT_EQ(f[0], std::to_string(frames));
      EXPECT_TRUE(f[1] == "1" || f[1] == "28") << "not decoded as Entity State or IFF: " << line;
      espdus += f[1] == "1";
      iffs += f[1] == "28";
      EXPECT_EQ(f[2], "1") << "IP checksum status (1 = good): " << line;
      EXPECT_EQ(f[3], "1") << "UDP checksum status (1 = good): " << line;
      if (f.size() > 4 && f[1] == "1") markings.insert(f[4]);
    }
    EXPECT_EQ(frames, recorded);
    EXPECT_EQ(espdus, rec.entity_states);
    EXPECT_EQ(iffs, rec.iffs);
    std::set<std::string> callsigns;
    for (const auto& [c, j] : rec.last) callsigns.insert(c);
    EXPECT_EQ(markings, callsigns);
  }

  // Replay (4x) into a second monitor that stops after exactly the recorded PDUs.
  std::uint16_t port2 = 0;
  FILE* mon2 = start_monitor("--port 0 --duration 30 --count " + std::to_string(recorded), port2);
  ASSERT_NE(mon2, nullptr);
  int st = 0;
  const std::string out = run(kBin + "/tgf-replay " + pcap.string() + " --speed 4 --dis-dest 127.0.0.1:" +
                                  std::to_string(port2) + " 2>&1",
                              st);
  EXPECT_EQ(st, 0) << out;
  EXPECT_NE(out.find("sent=" + std::to_string(recorded) + " skipped=0 send_errors=0"), std::string::npos) << out;
  const Seen rep = drain(mon2);
  EXPECT_EQ(::pclose(mon2), 0);
  EXPECT_EQ(rep.summary.at("pdus").get<std::uint64_t>(), recorded);
  ASSERT_EQ(rep.last.size(), rec.last.size());
  for (const auto& [callsign, j] : rec.last) {
    ASSERT_TRUE(rep.last.count(callsign)) << callsign;
    const json& r = rep.last.at(callsign);
    for (const char* k : {"id", "type", "lat_deg", "lon_deg", "alt_ft", "heading_deg", "gs_kt", "timestamp_s"})
      EXPECT_EQ(r.at(k), j.at(k)) << callsign << " " << k;
  }
}

TEST(RecordReplay, ReplayRefusesACorruptCaptureAndSendsNothing) {
  itest::TempDir dir;
  const fs::path good = dir.path() / "good.pcap";
  {
    PcapWriter w(good.string());
    const std::vector<std::byte> g(144, std::byte{7});
    for (int i = 0; i < 3; ++i) w.write(g, {0x7F000001u, 1}, {0x7F000001u, 3000});
  }
  std::ifstream in(good, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  test::LoopbackReceiver rx;
  const auto check = [&](const std::string& name, const std::string& content, const std::string& why) {
    const auto p = dir.write(name, content);
    int st = 0;
    const std::string out = run(kBin + "/tgf-replay " + p.string() + " --top-speed --dis-dest 127.0.0.1:" +
                                    std::to_string(rx.port()) + " 2>&1",
                                st);
    EXPECT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 2) << name << ": " << out;
    EXPECT_NE(out.find(why), std::string::npos) << name << ": " << out;
    EXPECT_EQ(out.find("sent="), std::string::npos) << name << ": " << out;
  };
  check("truncated.pcap", bytes.substr(0, bytes.size() - 5), "record 3 at byte 428: truncated");
  std::string magic = bytes;
  magic[0] = 'X';
  check("magic.pcap", magic, "bad magic number");
  std::string big = bytes;
  big[24 + 8 + 2] = '\x10';  // first captured length += 1 MiB
  check("oversize.pcap", big, "exceeds the snapshot length");
  check("empty.pcap", "", "shorter than the 24-byte pcap header");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(rx.socket.available(), 0u) << "a refused capture must send nothing";
  // The good file is sent whole.
  int st = 0;
  const std::string out = run(kBin + "/tgf-replay " + good.string() + " --top-speed --dis-dest 127.0.0.1:" +
                                  std::to_string(rx.port()) + " 2>&1",
                              st);
  EXPECT_EQ(st, 0) << out;
  EXPECT_NE(out.find("sent=3 skipped=0 send_errors=0"), std::string::npos) << out;
}

}  // namespace
}  // namespace tgf::dis

// tgf-server --record: a fast-time run of the default scenario writes every datagram it sends
// into a pcap that our reader and tshark (an independent decoder) read back: every record a
// UDP datagram from the server to the DIS destination, decoded as Entity State or IFF, the
// seventeen aircraft's markings all there. 127.0.0.1 only.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../dis/test_support.h"
#include "../integration/server_process_support.h"
#include "dis/pcap_reader.h"

namespace tgf::dis {
namespace {

const std::string kBinDir = TGF_BIN_DIR;
const std::string kSrcDir = TGF_SOURCE_DIR;

TEST(ServerRecord, EveryDatagramSentIsInThePcapAndTsharkDecodesIt) {
  itest::TempDir dir;
  const auto pcap = dir.path() / "server.pcap";
  const std::uint16_t dis_port = itest::free_udp_port();
  itest::ServerProcess server(
      {"--fleet", kSrcDir + "/config/aircraft", "--navdata", kSrcDir + "/config/navdata", "--scenario",
       kSrcDir + "/config/scenarios/default.yaml", "--control", "127.0.0.1:0", "--dis-dest",
       "127.0.0.1:" + std::to_string(dis_port), "--threads", "1", "--fast-time", "--duration",
       "30", "--stats-interval", "0", "--record", pcap.string()},
      dir.path() / "server.log");
  const auto exit = server.wait_exit();
  ASSERT_TRUE(exit) << server.log();
  ASSERT_TRUE(exit->exited && exit->code == 0) << server.log();

  // Our reader: every record is a UDP datagram from the server to the DIS destination.
  PcapReader reader(pcap.string());
  PcapRecord r;
  std::uint64_t records = 0;
  while (reader.next(r)) {
    ++records;
    ASSERT_TRUE(r.udp);
    EXPECT_EQ(r.dst.address, 0x7F000001u);
    EXPECT_EQ(r.dst.port, dis_port);
    EXPECT_EQ(r.src.address, 0x7F000001u);
    EXPECT_NE(r.src.port, 0);
  }
  ASSERT_GT(records, 17u * 3u) << "at least the deactivation copies of the seventeen aircraft";

  if (!test::have_program("tshark")) {
    ADD_FAILURE() << "tshark not installed (tools/setup installs it)";
    return;
  }
  std::string cmd = "tshark -r " + pcap.string() + " -d udp.port==" + std::to_string(dis_port) +
                    ",dis -o udp.check_checksum:TRUE -T fields -E separator=, -e dis.pdu_type"
                    " -e udp.checksum.status -e dis.entity_marking 2>/dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  const std::string out = test::read_all(p);
  ASSERT_EQ(::pclose(p), 0) << out;
  std::istringstream lines(out);
  std::string line;
  std::uint64_t frames = 0;
  std::set<std::string> markings;
  while (std::getline(lines, line)) {
    ++frames;
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    ASSERT_GE(f.size(), 2u) << line;
    EXPECT_TRUE(f[0] == "1" || f[0] == "28") << "not Entity State or IFF: " << line;
    EXPECT_EQ(f[1], "1") << "UDP checksum (1 = good): " << line;
    if (f.size() > 2 && f[0] == "1") markings.insert(f[2]);
  }
  EXPECT_EQ(frames, records);
  EXPECT_EQ(markings.size(), 17u) << "the default scenario's seventeen aircraft";
}

TEST(ServerRecord, AnUnwritableRecordPathIsRefusedAtStartUp) {
  itest::TempDir dir;
  itest::ServerProcess server(
      {"--fleet", kSrcDir + "/config/aircraft", "--navdata", kSrcDir + "/config/navdata", "--control",
       "127.0.0.1:0", "--dis-dest", "127.0.0.1:9", "--fast-time", "--duration", "1", "--record",
       (dir.path() / "no-such-dir" / "x.pcap").string()},
      dir.path() / "server.log");
  const auto exit = server.wait_exit();
  ASSERT_TRUE(exit) << server.log();
  EXPECT_FALSE(exit->exited && exit->code == 0) << server.log();
  EXPECT_NE(server.log().find("x.pcap"), std::string::npos) << server.log();
}

}  // namespace
}  // namespace tgf::dis

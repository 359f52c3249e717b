// tgf-router in front of three --partition servers, all on 127.0.0.1: the pilot's one endpoint
// (issue 16 point 3). Every entity is heard exactly once with its partition's site; commands go
// to the owner; LIST/STATUS merge; the token is the exercise's; a dead partition is a clear
// ERR UNREACHABLE while the others go on answering.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <set>
#include <sstream>
#include <string>

#include "../integration/server_process_support.h"
#include "multihost_support.h"
#include "server/partition.h"

namespace tgf::mhtest {
namespace {

const std::set<std::string> kDefaultCallsigns{
    "DAL401", "AAL212", "BAW117", "UAE203", "JBU618", "DAL889", "EDV515", "RPA440", "FDX52",
    "PDT301", "EJA77",  "N172SP", "DAL12",  "JBU105", "PDT455", "JBU932", "DAL1440"};
constexpr const char* kToken = "multihost-test-token-0123";

std::set<std::string> list_callsigns(const std::string& reply) {
  std::set<std::string> out;
  std::istringstream is(reply);
  std::string w;
  is >> w >> w >> w;  // OK <n> aircraft
  while (is >> w) out.insert(w);
  return out;
}

std::uint16_t port_after(const Process& p, const std::string& key) {
  const std::string log = p.log();
  const auto at = log.find(key);
  return at == std::string::npos
             ? 0
             : static_cast<std::uint16_t>(std::strtoul(log.c_str() + at + key.size(), nullptr, 10));
}

struct LoopbackExercise {
  itest::TempDir dir;
  std::uint16_t dis_port = itest::free_udp_port();
  DisListener dis{"", dis_port, "", ""};
  std::vector<std::unique_ptr<Process>> servers;
  std::vector<std::uint16_t> ports;
  std::unique_ptr<Process> router;
  std::uint16_t router_port = 0;

  LoopbackExercise() {
    const auto config =
        dir.write("server.yaml", "dis:\n  heartbeat_s: 1.0\nlogging:\n  stats_interval_s: 0\n");
    const auto token = dir.write("token", std::string(kToken) + "\n");
    for (int k = 1; k <= 3; ++k) {
      servers.push_back(std::make_unique<Process>(
          TGF_BIN_DIR "/tgf-server",
          std::vector<std::string>{"--config", config.string(), "--partition",
                                   std::to_string(k) + "/3", "--control", "127.0.0.1:0",
                                   "--dis-dest", "127.0.0.1:" + std::to_string(dis_port),
                                   "--threads", "1", "--token-file", token.string()},
          "", dir.path() / ("s" + std::to_string(k) + ".log")));
    }
    for (auto& s : servers) {
      if (!s->wait_for_log("control socket on 127.0.0.1:")) return;
      itest::eventually([&] { return s->log().find(" (token required)") != std::string::npos; });
      ports.push_back(port_after(*s, "control socket on 127.0.0.1:"));
    }
    std::vector<std::string> args{"--listen", "127.0.0.1:0", "--token-file", token.string(),
                                  "--timeout-ms", "3000"};
    for (auto p : ports) args.insert(args.end(), {"--server", "127.0.0.1:" + std::to_string(p)});
    router = std::make_unique<Process>(TGF_BIN_DIR "/tgf-router", args, "",
                                       dir.path() / "router.log");
    if (router->wait_for_log(" for 3 partitions"))
      router_port = port_after(*router, "listening on 127.0.0.1:");
  }
  std::string failure() const {
    if (ports.size() != 3) return "a server did not start: " + servers[ports.size()]->log();
    if (!router_port) return "the router did not start: " + router->log();
    return "";
  }
};

TEST(Router, OneEndpointForThreePartitions) {
  LoopbackExercise ex;
  ASSERT_EQ(ex.failure(), "");
  // The exercise's token, as on a server: nothing before AUTH, and a wrong one closes.
  {
    LineClient guess("", "127.0.0.1", ex.router_port);
    EXPECT_EQ(guess.request("LIST").rfind("ERR AUTH", 0), 0u);
    EXPECT_EQ(guess.request("AUTH not-the-token-at-all"), "ERR AUTH wrong token; closing");
    EXPECT_EQ(guess.request("LIST"), "<closed>");
  }
  LineClient pilot("", "127.0.0.1", ex.router_port);
  ASSERT_TRUE(pilot.connected());
  ASSERT_EQ(pilot.request(std::string("AUTH ") + kToken).rfind("OK", 0), 0u);

  // LIST: every aircraft of the scenario, each once.
  const std::string list = pilot.request("LIST");
  ASSERT_EQ(list.rfind("OK 17 aircraft", 0), 0u) << list;
  EXPECT_EQ(list_callsigns(list), kDefaultCallsigns);

  // Heard on DIS: every callsign exactly once, from its partition's site, no ID shared.
  ASSERT_TRUE(eventually([&] { return ex.dis.entities().size() >= 17; }, 30s));
  std::set<std::string> heard;
  for (const auto& [id, h] : ex.dis.entities()) {
    EXPECT_TRUE(heard.insert(h.marking).second) << h.marking << " heard under two IDs";
    EXPECT_EQ(id.site, server::partition_of(h.marking, 3)) << h.marking;
    EXPECT_EQ(id.application, 1) << h.marking;
  }
  EXPECT_EQ(heard, kDefaultCallsigns);
  EXPECT_EQ(ex.dis.decode_errors(), 0u);

  // CRE through the router lands on the owner; the owner's own socket shows it, and another
  // partition refuses that callsign naming the owner.
  ASSERT_EQ(server::partition_of("TST901", 3), 2u);
  EXPECT_EQ(pilot.request("CRE TST901 A320 40.6 -73.5 90 FL100 250").rfind("OK", 0), 0u);
  LineClient direct2("", "127.0.0.1", ex.ports[1]), direct1("", "127.0.0.1", ex.ports[0]);
  ASSERT_EQ(direct2.request(std::string("AUTH ") + kToken).rfind("OK", 0), 0u);
  ASSERT_EQ(direct1.request(std::string("AUTH ") + kToken).rfind("OK", 0), 0u);
  EXPECT_TRUE(list_callsigns(direct2.request("LIST")).contains("TST901"));
  const std::string refused = direct1.request("CRE TST901 A320 40.6 -73.5 90 FL100 250");
  EXPECT_EQ(refused.rfind("ERR WRONG_PARTITION TST901 belongs to partition 2/3", 0), 0u) << refused;
  EXPECT_FALSE(list_callsigns(direct1.request("LIST")).contains("TST901"));
  const std::string pos = pilot.request("POS TST901");
  EXPECT_EQ(pos.rfind("OK", 0), 0u) << pos;

  // STATUS merged, in JSON: the sum of the aircraft and one entry per partition.
  ASSERT_NE(pilot.request("FORMAT JSON").find("\"ok\":true"), std::string::npos);
  const auto status = nlohmann::json::parse(pilot.request("STATUS"));
  EXPECT_TRUE(status["ok"].get<bool>()) << status.dump();
  EXPECT_EQ(status["data"]["aircraft"].get<int>(), 18) << status.dump();
  EXPECT_EQ(status["data"]["partitions"].size(), 3u);
  ASSERT_EQ(pilot.request("FORMAT TEXT").rfind("OK", 0), 0u);

  // A partition dies: the router says which, at once, and the others still answer.
  ex.servers[2]->kill_now();
  const std::string down = pilot.request("STATUS");
  EXPECT_EQ(down.rfind("ERR UNREACHABLE partition 3/3 (127.0.0.1:", 0), 0u) << down;
  EXPECT_NE(down.find("done by partitions 1,2"), std::string::npos) << down;
  ASSERT_EQ(server::partition_of("BAW117", 3), 3u);
  const std::string lost = pilot.request("POS BAW117");
  EXPECT_EQ(lost.rfind("ERR UNREACHABLE partition 3/3", 0), 0u) << lost;
  EXPECT_NE(lost.find("BAW117"), std::string::npos) << lost;
  EXPECT_EQ(pilot.request("POS RPA440").rfind("OK", 0), 0u);  // partition 1
  EXPECT_EQ(pilot.request("POS DAL401").rfind("OK", 0), 0u);  // partition 2
  EXPECT_TRUE(ex.servers[0]->running() && ex.servers[1]->running());
}

}  // namespace
}  // namespace tgf::mhtest

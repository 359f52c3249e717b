// Three tgf-server hosts, a tgf-router host and a DIS receiver host as Linux network namespaces
// on one bridge (issue 16 evidence). Each namespace is a host with its own stack and address in
// 10.77.0.0/24; the bridge sits in a namespace of its own, so nothing reaches the machine's real
// interfaces. Multicast 239.77.0.1, TTL 1, one site per partition. Needs root: otherwise the test
// is skipped and says why.
//   - the receiver hears every entity exactly once, no entity ID shared, each from its site;
//   - a command through the router reaches the right aircraft (DEL: its deactivation is heard
//     from the owner's site; CRE: the new entity appears from the owner's site);
//   - killing one server leaves the others flying and the router answering; restarted with
//     the same arguments, it catches up to the shared clock and its aircraft are heard again;
//   - PAUSE through the router freezes every partition (Frozen bit on every entity, time still).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <set>
#include <string>

#include "../integration/server_process_support.h"
#include "multihost_support.h"
#include "server/partition.h"

namespace tgf::mhtest {
namespace {

constexpr const char* kNetnsToken = "netns-exercise-token-0123";
constexpr std::uint16_t kDisPort = 30777, kControlPort = 5000;
const char* const kGroup = "239.77.0.1";

std::set<std::string> expected_callsigns() {
  return {"DAL401", "AAL212", "BAW117", "UAE203", "JBU618", "DAL889", "EDV515", "RPA440", "FDX52",
          "PDT301", "EJA77",  "N172SP", "DAL12",  "JBU105", "PDT455", "JBU932", "DAL1440"};
}

nlohmann::json json_reply(LineClient& c, const std::string& line) {
  const auto j = nlohmann::json::parse(c.request(line), nullptr, false);
  return j.is_discarded() ? nlohmann::json::object() : j;
}

TEST(NetnsExercise, ThreeServersOneRouterOneReceiver) {
  NetLab lab({"s1", "s2", "s3", "rt", "rx"});
  if (!lab.failure().empty())
    GTEST_SKIP() << "cannot create the network namespaces (" << lab.failure()
                 << "): the multi-host exercise was NOT tested here";
  itest::TempDir dir;
  const auto token = dir.write("token", std::string(kNetnsToken) + "\n");
  const std::string zero = [] {
    char b[40];
    std::snprintf(b, sizeof b, "%.3f",
                  std::chrono::duration<double>(
                      (std::chrono::system_clock::now() + 4s).time_since_epoch())
                      .count());
    return std::string(b);
  }();

  DisListener rx(lab.ns("rx"), kDisPort, kGroup, lab.address("rx"));
  ASSERT_TRUE(rx.ok()) << "the receiver cannot join " << kGroup << " in its namespace";

  const auto server_args = [&](int k) {
    const std::string host = "s" + std::to_string(k);
    const auto config = dir.write(host + ".yaml", "dis:\n  heartbeat_s: 1.0\n  multicast_ttl: 1\n"
                                                  "  multicast_interface: " + lab.address(host) +
                                                  "\nlogging:\n  stats_interval_s: 0\n");
    return std::vector<std::string>{
        "--config",     config.string(), "--partition", std::to_string(k) + "/3",
        "--control",    lab.address(host) + ":" + std::to_string(kControlPort),
        "--dis-dest",   std::string(kGroup) + ":" + std::to_string(kDisPort),
        "--token-file", token.string(),  "--start-at",  zero,
        "--threads",    "1"};
  };
  std::vector<std::unique_ptr<Process>> servers;
  for (int k = 1; k <= 3; ++k)
    servers.push_back(std::make_unique<Process>(TGF_BIN_DIR "/tgf-server", server_args(k),
                                                lab.ns("s" + std::to_string(k)),
                                                dir.path() / ("s" + std::to_string(k) + ".log")));
  for (auto& s : servers) ASSERT_TRUE(s->wait_for_log("control socket on")) << s->log();

  std::vector<std::string> router_args{"--listen", lab.address("rt") + ":5000", "--token-file",
                                       token.string(), "--timeout-ms", "3000"};
  for (int k = 1; k <= 3; ++k)
    router_args.insert(router_args.end(),
                       {"--server", lab.address("s" + std::to_string(k)) + ":5000"});
  Process router(TGF_BIN_DIR "/tgf-router", router_args, lab.ns("rt"), dir.path() / "router.log");
  ASSERT_TRUE(router.wait_for_log("for 3 partitions")) << router.log();
  LineClient pilot(lab.ns("rt"), lab.address("rt"), 5000);
  ASSERT_TRUE(pilot.connected());
  ASSERT_EQ(pilot.request(std::string("AUTH ") + kNetnsToken).rfind("OK", 0), 0u);
  ASSERT_NE(pilot.request("FORMAT JSON").find("\"ok\":true"), std::string::npos);

  // Every entity exactly once, no ID collision, each from its partition's site.
  ASSERT_TRUE(eventually([&] { return rx.entities().size() >= 17; }, 30s))
      << rx.entities().size() << " entities heard";
  std::set<std::string> heard;
  for (const auto& [id, h] : rx.entities()) {
    EXPECT_TRUE(heard.insert(h.marking).second) << h.marking << " under two entity IDs";
    EXPECT_EQ(h.marking.find('|'), std::string::npos) << "one entity ID, two aircraft: "
                                                      << h.marking;
    EXPECT_EQ(id.site, server::partition_of(h.marking, 3)) << h.marking;
  }
  EXPECT_EQ(heard, expected_callsigns());
  EXPECT_EQ(rx.decode_errors(), 0u);
  const auto list = json_reply(pilot, "LIST");
  EXPECT_EQ(list["data"]["aircraft"].size(), 17u) << list.dump();

  // A command through the router reaches the right aircraft: DEL's deactivation comes from the
  // owner's site, and a CRE appears from the owner's site.
  const auto key_of = [&](const std::string& cs) -> std::optional<EntityKey> {
    for (const auto& [id, h] : rx.entities())
      if (h.marking == cs) return id;
    return std::nullopt;
  };
  const auto aal = key_of("AAL212");
  ASSERT_TRUE(aal);
  EXPECT_TRUE(json_reply(pilot, "DEL AAL212")["ok"].get<bool>());
  EXPECT_TRUE(eventually([&] { return rx.entities()[*aal].deactivated; }, 20s));
  EXPECT_EQ(aal->site, server::partition_of("AAL212", 3));
  EXPECT_TRUE(json_reply(pilot, "CRE TST903 A320 40.6 -73.5 90 FL100 250")["ok"].get<bool>());
  ASSERT_TRUE(eventually([&] { return key_of("TST903").has_value(); }, 20s));
  EXPECT_EQ(key_of("TST903")->site, server::partition_of("TST903", 3));

  // Kill partition 2: the others fly on and the router answers, naming the lost one.
  ASSERT_EQ(server::partition_of("DAL401", 3), 2u);
  servers[1]->kill_now();
  const auto down1 = json_reply(pilot, "STATUS");
  EXPECT_FALSE(down1["ok"].get<bool>());
  EXPECT_EQ(down1.value("error", ""), "UNREACHABLE");
  EXPECT_NE(down1.value("message", "").find("partition 2/3 (10.77.0.12:5000)"),
            std::string::npos)
      << down1.dump();
  std::this_thread::sleep_for(1500ms);
  const auto down2 = json_reply(pilot, "STATUS");
  for (int i : {0, 2})
    EXPECT_GT(down2["data"]["partitions"][i]["data"]["time_s"].get<double>(),
              down1["data"]["partitions"][i]["data"]["time_s"].get<double>())
        << "partition " << i + 1 << " stopped with partition 2";
  EXPECT_TRUE(json_reply(pilot, "POS RPA440")["ok"].get<bool>());  // partition 1
  EXPECT_EQ(json_reply(pilot, "POS DAL401").value("error", ""), "UNREACHABLE");

  // Restarted with the same arguments: it catches up to the shared clock and its aircraft are
  // heard again at the present time (without the pilot's DEL/CRE, which only it had heard).
  const auto restart = std::chrono::steady_clock::now();
  servers[1] = std::make_unique<Process>(TGF_BIN_DIR "/tgf-server", server_args(2), lab.ns("s2"),
                                         dir.path() / "s2-restart.log");
  ASSERT_TRUE(servers[1]->wait_for_log("caught up")) << servers[1]->log();
  const auto dal = key_of("DAL401");
  ASSERT_TRUE(dal);
  EXPECT_TRUE(eventually([&] { return rx.entities()[*dal].last > restart; }, 20s));
  nlohmann::json back;
  EXPECT_TRUE(eventually([&] {
    back = json_reply(pilot, "STATUS");
    return back.value("ok", false);
  }, 20s)) << back.dump();
  // On the shared clock again, within a tick or two of the others; its scenario aircraft are all
  // back (AAL212 too: the DEL went to the process that died), with TST903 on partition 1: 18.
  EXPECT_LT(back["data"]["time_spread_s"].get<double>(), 0.5) << back.dump();
  EXPECT_EQ(back["data"]["aircraft"].get<int>(), 18) << back.dump();
  EXPECT_TRUE(json_reply(pilot, "POS DAL401")["ok"].get<bool>());

  // PAUSE freezes all: every partition's time stands still and every entity turns Frozen.
  EXPECT_TRUE(json_reply(pilot, "PAUSE")["ok"].get<bool>());
  const auto frozen_all = [&] {
    for (const auto& [id, h] : rx.entities())
      if (!h.ever_deactivated && !h.frozen) return false;
    return true;
  };
  EXPECT_TRUE(eventually(frozen_all, 20s));
  const auto s1 = json_reply(pilot, "STATUS");
  std::this_thread::sleep_for(1500ms);
  const auto s2 = json_reply(pilot, "STATUS");
  ASSERT_TRUE(s1["ok"].get<bool>() && s2["ok"].get<bool>()) << s1.dump() << s2.dump();
  EXPECT_TRUE(s2["data"]["paused"].get<bool>());
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(s1["data"]["partitions"][i]["data"]["time_s"],
              s2["data"]["partitions"][i]["data"]["time_s"])
        << "partition " << i + 1 << " moved while paused";
  EXPECT_TRUE(json_reply(pilot, "OP")["ok"].get<bool>());
}

}  // namespace
}  // namespace tgf::mhtest

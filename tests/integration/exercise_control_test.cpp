// DIS exercise control through the real tgf-server (--dis-listen): a Stop/Freeze PDU addressed
// to our site/application is acknowledged and freezes the aircraft (Frozen appearance bit,
// positions still), Start/Resume is acknowledged and they move again; PDUs for another
// simulation are ignored. The requests are built with dis/simulation_management_pdu.h.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <thread>

#include "dis/simulation_management_pdu.h"
#include "server_process_support.h"

namespace tgf::itest {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr dis::EntityId kManager{42, 7, 0};  // the simulation manager sending the requests

// Sends the request until an Acknowledge for it comes back (UDP may drop; the manager repeats,
// as dis.md §3 says) and returns the Acknowledge, or nullopt after the deadline.
template <class Pdu>
std::optional<dis::AcknowledgePdu> request_until_acknowledged(UdpSocket& manager,
                                                              std::uint16_t port, const Pdu& pdu,
                                                              std::chrono::milliseconds timeout) {
  std::array<std::byte, 64> bytes{};
  const std::size_t n = dis::encode(pdu, bytes);
  EXPECT_GT(n, 0u);
  const auto deadline = Clock::now() + timeout;
  while (Clock::now() < deadline) {
    manager.send_to(port, bytes.data(), n);
    if (auto reply = manager.receive(500ms)) {
      dis::AcknowledgePdu ack;
      if (dis::decode(*reply, ack) == dis::DecodeStatus::ok && ack.request_id == pdu.request_id)
        return ack;
    }
  }
  return std::nullopt;
}

dis::StopFreezePdu stop_freeze(dis::EntityId receiver, std::uint32_t request_id) {
  dis::StopFreezePdu p;
  p.originating = kManager;
  p.receiving = receiver;
  p.request_id = request_id;
  p.reason = 1;  // recess
  return p;
}

dis::StartResumePdu start_resume(dis::EntityId receiver, std::uint32_t request_id) {
  dis::StartResumePdu p;
  p.originating = kManager;
  p.receiving = receiver;
  p.request_id = request_id;
  return p;
}

double distance_m(const EntityView& a, const EntityView& b) {
  return std::hypot(a.pdu.p_ecef_m.x - b.pdu.p_ecef_m.x, a.pdu.p_ecef_m.y - b.pdu.p_ecef_m.y,
                    a.pdu.p_ecef_m.z - b.pdu.p_ecef_m.z);
}

TEST(ExerciseControl, StopFreezeAndStartResumeThroughTheRealServer) {
  const std::uint16_t listen = free_udp_port();
  RigOptions o;
  o.extra_args = {"--dis-listen", std::to_string(listen), "--site", "3", "--app", "9"};
  ServerRig rig(o);
  ASSERT_TRUE(rig.ok()) << rig.failure;
  const std::string cs = "EXC1";
  ASSERT_THAT(rig.control->request("CRE EXC1 A320 40.0 -73.0 90 10000 250"), StartsWith("OK"));
  ASSERT_TRUE(eventually([&] { return rig.dis.count(cs) > 0; }));
  const auto id = rig.dis.latest(cs)->pdu.entity_id;
  EXPECT_EQ(id.site, 3);
  EXPECT_EQ(id.application, 9);
  UdpSocket manager;

  // Garbage on the exercise-control port (too short, a lying Length, an ESPDU, random bytes)
  // is ignored: no answer, no crash, nothing frozen.
  std::array<std::byte, 40> junk{};
  for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<std::byte>(i * 37 + 11);
  manager.send_to(listen, junk.data(), 5);
  manager.send_to(listen, junk.data(), junk.size());
  std::array<std::byte, 64> lying{};
  const std::size_t n = dis::encode(stop_freeze({3, 9, 0}, 99), lying);
  lying[9] = std::byte{200};  // header Length 200 in a 40-byte datagram
  manager.send_to(listen, lying.data(), n);
  EXPECT_FALSE(manager.receive(1000ms)) << "answered a malformed request";
  ASSERT_TRUE(rig.server->running()) << rig.server->log();

  // Addressed to another simulation: no answer, nothing frozen.
  EXPECT_FALSE(request_until_acknowledged(manager, listen, stop_freeze({3, 10, 0}, 100), 1500ms));
  EXPECT_FALSE(request_until_acknowledged(manager, listen, stop_freeze({4, 9, 0}, 101), 1500ms));
  EXPECT_FALSE(rig.dis.latest(cs)->frozen());
  EXPECT_THAT(rig.control->request("STATUS"), HasSubstr(" running "));

  // Stop/Freeze to site 3, application 9: acknowledged, frozen.
  const auto ack = request_until_acknowledged(manager, listen, stop_freeze({3, 9, 0}, 4242), 30s);
  ASSERT_TRUE(ack) << "no Acknowledge for Stop/Freeze; log:\n" << rig.server->log();
  EXPECT_EQ(ack->flag, static_cast<std::uint16_t>(dis::AcknowledgeFlag::stop_freeze));
  EXPECT_EQ(ack->response, static_cast<std::uint16_t>(dis::AcknowledgeResponse::able_to_comply));
  EXPECT_EQ(ack->originating, (dis::EntityId{3, 9, 0}));
  EXPECT_EQ(ack->receiving, kManager);
  ASSERT_TRUE(eventually([&] { return rig.dis.latest(cs)->frozen(); })) << "no Frozen bit";
  const auto frozen = *rig.dis.latest(cs);
  const std::size_t at = rig.dis.count(cs);
  ASSERT_TRUE(eventually([&] { return rig.dis.count(cs) >= at + 2; })) << "no heartbeat";
  const auto h = rig.dis.history(cs);
  for (std::size_t i = at - 1; i < h.size(); ++i) {
    EXPECT_TRUE(h[i].frozen()) << "PDU " << i;
    EXPECT_EQ(h[i].pdu.p_ecef_m, frozen.pdu.p_ecef_m) << "moved while frozen, PDU " << i;
  }
  EXPECT_THAT(rig.control->request("STATUS"), HasSubstr(" paused "));
  // OP on the socket does not override the exercise manager's freeze.
  EXPECT_EQ(rig.control->request("OP"), "OK resumed (still frozen by DIS Stop/Freeze)");
  EXPECT_TRUE(rig.dis.latest(cs)->frozen());

  // Start/Resume addressed to all sites and applications: acknowledged, moving again.
  const auto ack2 = request_until_acknowledged(
      manager, listen, start_resume({dis::kAllSites, dis::kAllApplications, 0}, 4243), 30s);
  ASSERT_TRUE(ack2) << "no Acknowledge for Start/Resume";
  EXPECT_EQ(ack2->flag, static_cast<std::uint16_t>(dis::AcknowledgeFlag::start_resume));
  EXPECT_EQ(ack2->response, static_cast<std::uint16_t>(dis::AcknowledgeResponse::able_to_comply));
  ASSERT_TRUE(eventually([&] {
    const auto v = *rig.dis.latest(cs);
    return !v.frozen() && distance_m(v, frozen) > 100.0;
  })) << "did not move after Start/Resume";
  EXPECT_THAT(rig.control->request("STATUS"), HasSubstr(" running "));
  EXPECT_THAT(rig.server->log(), HasSubstr("Stop/Freeze"));
  EXPECT_EQ(rig.dis.decode_errors(), 0u);
}

// Issue 13 item 7: 20,000 freeze/resume datagrams logged 812 info lines in 1.2 s, and decode
// errors were counted but never reported. Now at most one freeze/resume line a second (with the
// count held back) and a periodic report of the bad datagrams.
TEST(ExerciseControl, AFreezeResumeFloodAndBadDatagramsAreLoggedRateLimited) {
  const std::uint16_t listen = free_udp_port();
  RigOptions o;
  o.extra_args = {"--dis-listen", std::to_string(listen)};
  ServerRig rig(o);
  ASSERT_TRUE(rig.ok()) << rig.failure;
  UdpSocket manager;
  std::array<std::byte, 64> freeze{}, resume{};
  const std::size_t nf = dis::encode(stop_freeze({dis::kAllSites, dis::kAllApplications, 0}, 1),
                                     freeze);
  const std::size_t nr = dis::encode(
      start_resume({dis::kAllSites, dis::kAllApplications, 0}, 2), resume);
  ASSERT_GT(nf, 0u);
  ASSERT_GT(nr, 0u);
  const std::array<std::byte, 5> junk{};
  const auto start = Clock::now();
  int sent = 0;
  // About a second of flood; each pair can flip the state twice (a tick applies the last one
  // of each datagram it reads, so the changes depend on how the ticks fall).
  while (Clock::now() - start < 1200ms) {
    for (int i = 0; i < 50; ++i, sent += 3) {
      manager.send_to(listen, freeze.data(), nf);
      manager.send_to(listen, resume.data(), nr);
      manager.send_to(listen, junk.data(), junk.size());
    }
    std::this_thread::sleep_for(2ms);
  }
  const double flood_s = std::chrono::duration<double>(Clock::now() - start).count();
  ASSERT_TRUE(rig.server->wait_for_log("datagram(s) not decoded", 20s)) << rig.server->log();
  const std::string log = rig.server->log();
  std::size_t lines = 0;
  for (const char* key : {"DIS Stop/Freeze from", "DIS Start/Resume from"})
    for (auto at = log.find(key); at != std::string::npos; at = log.find(key, at + 1)) ++lines;
  EXPECT_GE(lines, 1u);
  // One line a second at most, the first at once: ceil(flood + margin for the ticks after it).
  EXPECT_LE(static_cast<double>(lines), flood_s + 3.0) << sent << " datagrams sent\n" << log;
  EXPECT_THAT(rig.control->request("STATUS"), StartsWith("OK "));  // the server goes on
}

}  // namespace
}  // namespace tgf::itest

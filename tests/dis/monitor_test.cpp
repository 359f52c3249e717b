// tgf-monitor end to end over loopback: it prints, as JSON lines, the state we sent (callsign,
// position, altitude, heading, speeds, squawk, Mode C, age), walks bundles, reports malformed
// datagrams without stopping, and ends on --count. A 20,000-datagram burst is all accounted for:
// received plus the kernel's drop count (SO_RXQ_OVFL) equals sent, with the large default
// buffer and with a tiny one that must drop.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "core/units.h"
#include "dis/entity_updater.h"
#include "test_support.h"

namespace tgf::dis {
namespace {

using units::deg_to_rad;

TEST(Monitor, JsonLinesShowWhatWeSent) {
  const std::string bin = std::string(TGF_BIN_DIR) + "/tgf-monitor";
  ASSERT_TRUE(std::filesystem::exists(bin)) << bin << " not built (tgf_dis_tests depends on it)";
  // Two aircraft: one bundled ESPDU+IFF datagram, one ESPDU; then garbage; then a deactivation.
  EntityFrame f;
  f.position = {deg_to_rad(47.4502), deg_to_rad(8.5618), 1234.5};
  f.v_ned_mps = Eigen::Vector3d(100.0, 100.0, -5.08);  // 274.9 kt, track 45, +1000 fpm
  f.attitude = Attitude{deg_to_rad(45.0), deg_to_rad(1.0), deg_to_rad(-5.0)};
  f.appearance.landing_gear_extended = true;
  f.has_transponder = true;
  f.transponder.mode3a = *parse_squawk("2471");
  f.transponder.mode_s_address = 0x4B1234;
  f.transponder.set_flight_id("SWR12K");
  f.pressure_alt_m = units::ft_to_m(4000);
  DisSettings s;
  s.site = 2;
  s.application = 5;
  EntityUpdater a(s, 1, EntityType{1, 2, 71, 87, 32, 1, 0}, "SWR12K");
  EntityUpdater b(s, 2, EntityType{}, "N172SP");
  EntityPdus pa, pb, pc;
  a.update(f, 0.0, 0.0, pa);
  EntityFrame g = f;
  g.has_transponder = false;
  g.position.lat_rad = deg_to_rad(-12.0);
  b.update(g, 0.0, 0.0, pb);
  b.deactivate(g, 0.1, 0.1, pc);
  std::vector<std::byte> bundle(pa.espdu.begin(), pa.espdu.begin() + 144);
  bundle.insert(bundle.end(), pa.iff.begin(), pa.iff.begin() + static_cast<long>(pa.iff_size));
  const std::vector<std::vector<std::byte>> grams = {
      bundle,
      {pb.espdu.begin(), pb.espdu.begin() + 144},
      {std::byte{7}, std::byte{1}, std::byte{1}},  // too short
      {pc.espdu.begin(), pc.espdu.begin() + 144},
  };
  const std::string cmd = bin + " --port 0 --bind 127.0.0.1 --json --count 5 --duration 15";
  FILE* m = ::popen(cmd.c_str(), "r");
  ASSERT_NE(m, nullptr);
  std::string line;
  ASSERT_TRUE(test::read_line(m, line));
  const auto port = nlohmann::json::parse(line).at("port").get<std::uint16_t>();
  test::send_loopback(port, grams);
  std::vector<nlohmann::json> out;
  while (test::read_line(m, line)) out.push_back(nlohmann::json::parse(line));
  EXPECT_EQ(::pclose(m), 0);
  ASSERT_EQ(out.size(), 6u);  // 5 PDUs/errors + summary

  const auto& e = out[0];
  EXPECT_EQ(e.at("pdu"), "entity_state");
  EXPECT_EQ(e.at("id"), "2:5:1");
  EXPECT_EQ(e.at("callsign"), "SWR12K");
  EXPECT_EQ(e.at("type"), "1.2.71.87.32.1.0");
  EXPECT_NEAR(e.at("lat_deg").get<double>(), 47.4502, 1e-7);
  EXPECT_NEAR(e.at("lon_deg").get<double>(), 8.5618, 1e-7);
  EXPECT_NEAR(e.at("alt_m").get<double>(), 1234.5, 2e-3);
  EXPECT_NEAR(e.at("alt_ft").get<double>(), units::m_to_ft(1234.5), 0.01);
  EXPECT_NEAR(e.at("heading_deg").get<double>(), 45.0, 1e-3);
  EXPECT_NEAR(e.at("pitch_deg").get<double>(), 1.0, 1e-3);
  EXPECT_NEAR(e.at("bank_deg").get<double>(), -5.0, 1e-3);
  EXPECT_NEAR(e.at("gs_kt").get<double>(), units::mps_to_kt(std::hypot(100.0, 100.0)), 0.01);
  EXPECT_NEAR(e.at("track_deg").get<double>(), 45.0, 1e-3);
  EXPECT_NEAR(e.at("vs_fpm").get<double>(), 1000.0, 0.1);
  EXPECT_EQ(e.at("gear_down"), true);
  EXPECT_GE(e.at("age_s").get<double>(), 0.0);
  const auto& i = out[1];
  EXPECT_EQ(i.at("pdu"), "iff");
  EXPECT_EQ(i.at("id"), "2:5:1");
  EXPECT_EQ(i.at("callsign"), "SWR12K");  // merged with the ESPDU
  EXPECT_EQ(i.at("squawk"), "2471");
  EXPECT_EQ(i.at("mode_c_ft"), 4000.0);
  EXPECT_EQ(i.at("mode_s_address"), "4B1234");
  EXPECT_EQ(i.at("flight_id"), "SWR12K");
  EXPECT_EQ(i.at("ident"), false);
  EXPECT_EQ(out[2].at("callsign"), "N172SP");
  EXPECT_NEAR(out[2].at("lat_deg").get<double>(), -12.0, 1e-7);
  EXPECT_EQ(out[3].at("pdu"), "error");
  EXPECT_EQ(out[3].at("status"), "too short");
  EXPECT_EQ(out[4].at("callsign"), "N172SP");
  EXPECT_EQ(out[4].at("deactivated"), true);
  EXPECT_EQ(out[5].at("event"), "summary");
  EXPECT_EQ(out[5].at("pdus"), 4);
  EXPECT_EQ(out[5].at("errors"), 1);
  EXPECT_EQ(out[5].at("entities"), 1);  // the deactivated one is gone
}

// Several DIS applications (issue 12: more than 65,533 entities): the same entity number under
// applications 1 and 2 is two entities, each with its own callsign and IFF, and deactivating
// one leaves the other.
TEST(Monitor, TheSameEntityNumberUnderTwoApplicationsIsTwoEntities) {
  const std::string bin = std::string(TGF_BIN_DIR) + "/tgf-monitor";
  ASSERT_TRUE(std::filesystem::exists(bin)) << bin << " not built (tgf_dis_tests depends on it)";
  EntityFrame f;
  f.position = {deg_to_rad(47.0), deg_to_rad(8.0), 3000.0};
  f.has_transponder = true;
  f.transponder.mode3a = *parse_squawk("1000");
  f.pressure_alt_m = 3000.0;
  DisSettings s1, s2;
  s2.application = 2;
  EntityUpdater a(s1, 17, EntityType{}, "APP1E17");
  EntityUpdater b(s2, 17, EntityType{}, "APP2E17");
  EntityPdus pa, pb, pd;
  a.update(f, 0.0, 0.0, pa);
  EntityFrame g = f;
  g.transponder.mode3a = *parse_squawk("2000");
  b.update(g, 0.0, 0.0, pb);
  a.deactivate(f, 0.1, 0.1, pd);
  auto bytes = [](const auto& arr, std::size_t n) {
    return std::vector<std::byte>(arr.begin(), arr.begin() + static_cast<long>(n));
  };
  const std::vector<std::vector<std::byte>> grams = {
      bytes(pa.espdu, pa.espdu_size), bytes(pa.iff, pa.iff_size), bytes(pb.espdu, pb.espdu_size),
      bytes(pb.iff, pb.iff_size),     bytes(pd.espdu, pd.espdu_size)};
  FILE* m = ::popen((bin + " --port 0 --bind 127.0.0.1 --json --count 5 --duration 15").c_str(), "r");
  ASSERT_NE(m, nullptr);
  std::string line;
  ASSERT_TRUE(test::read_line(m, line));
  test::send_loopback(nlohmann::json::parse(line).at("port").get<std::uint16_t>(), grams);
  std::vector<nlohmann::json> out;
  while (test::read_line(m, line)) out.push_back(nlohmann::json::parse(line));
  EXPECT_EQ(::pclose(m), 0);
  ASSERT_EQ(out.size(), 6u);
  EXPECT_EQ(out[0].at("id"), "1:1:17");
  EXPECT_EQ(out[0].at("callsign"), "APP1E17");
  EXPECT_EQ(out[1].at("callsign"), "APP1E17");
  EXPECT_EQ(out[1].at("squawk"), "1000");
  EXPECT_EQ(out[2].at("id"), "1:2:17");
  EXPECT_EQ(out[2].at("callsign"), "APP2E17");
  EXPECT_EQ(out[3].at("id"), "1:2:17");
  EXPECT_EQ(out[3].at("callsign"), "APP2E17");  // not the other application's entity 17
  EXPECT_EQ(out[3].at("squawk"), "2000");
  EXPECT_EQ(out[4].at("id"), "1:1:17");
  EXPECT_EQ(out[4].at("deactivated"), true);
  EXPECT_EQ(out[5].at("entities"), 1);  // 1:2:17 is still there
}

TEST(Monitor, TableModeRunsForADuration) {
  const std::string bin = std::string(TGF_BIN_DIR) + "/tgf-monitor";
  ASSERT_TRUE(std::filesystem::exists(bin)) << bin << " not built (tgf_dis_tests depends on it)";
  FILE* m =
      ::popen((bin + " --port 0 --bind 127.0.0.1 --duration 0.3 --interval 0.1 2>&1").c_str(), "r");
  ASSERT_NE(m, nullptr);
  const std::string text = test::read_all(m);
  EXPECT_EQ(::pclose(m), 0);
  EXPECT_NE(text.find("CALLSIGN"), std::string::npos) << text;
  EXPECT_NE(text.find("0 entities"), std::string::npos) << text;
}

struct BurstResult {
  nlohmann::json listening, summary;
  long lines = 0;
};

// Sends `n` ESPDUs to a tgf-monitor started with `args` as fast as the socket takes them,
// reading its output meanwhile so that a full pipe does not stall it.
BurstResult burst(const std::string& args, int n) {
  const std::string bin = std::string(TGF_BIN_DIR) + "/tgf-monitor";
  EXPECT_TRUE(std::filesystem::exists(bin)) << bin << " not built";
  EntityUpdater a(DisSettings{}, 7, EntityType{}, "BURST");
  EntityFrame f;
  f.position = {deg_to_rad(47.0), deg_to_rad(8.0), 1000.0};
  EntityPdus p;
  a.update(f, 0.0, 0.0, p);
  const std::vector<std::vector<std::byte>> grams(
      static_cast<std::size_t>(n), {p.espdu.begin(), p.espdu.begin() + static_cast<long>(p.espdu_size)});
  BurstResult r;
  FILE* m = ::popen((bin + " --port 0 --bind 127.0.0.1 --json " + args).c_str(), "r");
  EXPECT_NE(m, nullptr);
  if (!m) return r;
  std::string line;
  EXPECT_TRUE(test::read_line(m, line));
  r.listening = nlohmann::json::parse(line);
  std::thread reader([&] {
    std::string l;
    while (test::read_line(m, l)) {
      ++r.lines;
      auto j = nlohmann::json::parse(l);
      if (j.contains("event") && j.at("event") == "summary") r.summary = j;
    }
  });
  test::send_loopback(r.listening.at("port").get<std::uint16_t>(), grams);
  reader.join();
  EXPECT_EQ(::pclose(m), 0);
  return r;
}

TEST(Monitor, BurstOfTwentyThousandIsAccountedForWithTheLargeBuffer) {
  constexpr int kSent = 20000;
  const BurstResult r = burst("--count 20000 --duration 10", kSent);
  const auto requested = r.listening.at("rcvbuf_requested").get<long>();
  EXPECT_EQ(requested, 8L * 1024 * 1024);
  // The kernel grants at most net.core.rmem_max without CAP_NET_ADMIN; either way it is reported.
  EXPECT_GE(r.listening.at("rcvbuf").get<long>(), 212992);
  ASSERT_TRUE(r.summary.is_object()) << "no summary";
  const auto pdus = r.summary.at("pdus").get<long>();
  const auto dropped = r.summary.at("dropped").get<long>();
  EXPECT_EQ(pdus + dropped, kSent) << "received " << pdus << " dropped " << dropped;
  EXPECT_EQ(r.lines, pdus + 1);
  std::printf("burst of %d, buffer %ld bytes: received %ld, dropped %ld\n", kSent,
              r.listening.at("rcvbuf").get<long>(), pdus, dropped);
}

TEST(Monitor, ATinyBufferDropsAndTheCounterSaysHowMany) {
  constexpr int kSent = 20000;
  const BurstResult r = burst("--rcvbuf 4096 --count 20000 --duration 3", kSent);
  ASSERT_TRUE(r.summary.is_object()) << "no summary";
  const auto pdus = r.summary.at("pdus").get<long>();
  const auto dropped = r.summary.at("dropped").get<long>();
  EXPECT_GT(dropped, 0) << "a 4 KiB buffer cannot hold a 20,000-datagram burst";
  EXPECT_EQ(pdus + dropped, kSent) << "received " << pdus << " dropped " << dropped;
}

}  // namespace
}  // namespace tgf::dis

// The control protocol through the real tgf-server: every command's good path and the
// handler's errors (docs/commands.md), JSON replies, STATUS and LIST content, the transponder
// on the decoded IFF PDU, DEL on the wire, malformed input that must change nothing, AUTH.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <thread>

#include "adm/atmosphere.h"
#include "core/units.h"
#include "dis/iff_pdu.h"
#include "server_process_support.h"

namespace tgf::itest {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;


class Protocol : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(rig_.ok()) << rig_.failure; }
  std::string req(const std::string& line) { return rig_.control->request(line); }
  ServerRig rig_{rig_at(10)};
};

TEST_F(Protocol, CreateAndItsHandlerErrors) {
  EXPECT_EQ(req("CRE PRO1 A320 40.0 -73.0 90 10000 250"),
            "OK PRO1 created: A320 at 10000 ft 250 kt CAS");
  EXPECT_THAT(req("CRE PRO1 A320 40.5 -73.0 90 10000 250"), StartsWith("ERR DUPLICATE "));
  EXPECT_THAT(req("CRE PRO2 ZZZZ 40.5 -73.0 90 10000 250"), StartsWith("ERR UNKNOWN_TYPE "));
  EXPECT_THAT(req("CRE PRO2 A320 40.5 -73.0 90 FL450 250"),
              ::testing::AllOf(StartsWith("ERR REJECTED "), HasSubstr("ceiling")));
  EXPECT_THAT(req("CRE PRO2 A320 40.5 -73.0 90 10000 90"),
              ::testing::AllOf(StartsWith("ERR REJECTED "), HasSubstr("envelope")));
  EXPECT_THAT(req("CRE PRO2 A320 40.5 -73.0 90 FL350 M0.95"),
              ::testing::AllOf(StartsWith("ERR REJECTED "), HasSubstr("envelope")));
  EXPECT_THAT(req("CRE PRO2 A320 91 -73.0 90 10000 250"), StartsWith("ERR BAD_ARG "));
  EXPECT_THAT(req("CRE PRO2 A320 40.5"), StartsWith("ERR ARG_COUNT "));
  EXPECT_THAT(req("CREATE PRO3 B738 40.5 -73.0 270 FL200 M0.70"), StartsWith("OK PRO3 created"));
  EXPECT_EQ(req("LIST"), "OK 2 aircraft PRO1 PRO3");
  EXPECT_THAT(req("STATUS"), HasSubstr(" aircraft=2 "));
  // The refused creations never reached the wire either.
  ASSERT_TRUE(eventually([&] { return rig_.dis.markings().size() == 2; }));
  std::this_thread::sleep_for(500ms);
  EXPECT_EQ(rig_.dis.markings(), (std::vector<std::string>{"PRO1", "PRO3"}));
}

TEST_F(Protocol, AutopilotAndTransponderCommandsGoodPathAndErrors) {
  ASSERT_TRUE(is_ok(req("CRE AP1 A320 40.0 -73.0 90 12000 260")));
  // The shipped New York nav data give a variation of -13 deg: headings are magnetic.
  EXPECT_EQ(req("HDG AP1 180"), "OK AP1 heading 180 magnetic (167 true)");
  EXPECT_EQ(req("HEADING AP1 200 L"), "OK AP1 heading 200 left magnetic (187 true)");
  EXPECT_EQ(req("TURN AP1 210 R"), "OK AP1 heading 210 right magnetic (197 true)");
  EXPECT_EQ(req("ALT AP1 FL150"), "OK AP1 altitude 15000 ft");
  EXPECT_EQ(req("ALT AP1 14000 1500"), "OK AP1 altitude 14000 ft");
  EXPECT_THAT(req("ALT AP1 FL450"),
              ::testing::AllOf(StartsWith("ERR REJECTED "), HasSubstr("ceiling")));
  EXPECT_EQ(req("SPD AP1 280"), "OK AP1 speed 280 kt CAS");
  EXPECT_THAT(req("SPD AP1 M0.95"),
              ::testing::AllOf(StartsWith("ERR REJECTED "), HasSubstr("envelope")));
  EXPECT_THAT(req("SPD AP1 100"), StartsWith("ERR REJECTED "));
  EXPECT_EQ(req("SQUAWK AP1 7421"), "OK AP1 squawk 7421");
  EXPECT_EQ(req("IDENT AP1"), "OK AP1 ident");
  EXPECT_EQ(req("VS AP1 -1500"), "OK AP1 vertical speed -1500 ft/min");
  EXPECT_THAT(req("AP1 HDG 220"), StartsWith("OK AP1 heading 220"));  // BlueSky's order
  const std::string pos = req("POS AP1");
  EXPECT_THAT(pos, StartsWith("OK AP1 A320 lat "));
  EXPECT_THAT(pos, HasSubstr(" squawk 7421 "));
  // VS holds a vertical speed (here away from the selected 14000 ft): the decoded ESPDU
  // velocity shows it.
  ASSERT_TRUE(eventually([&] {
    const auto v = rig_.dis.latest("AP1");
    return v && std::abs(v->v_up_mps + units::fpm_to_mps(1500)) < units::fpm_to_mps(100);
  })) << "VS -1500 never showed on DIS";
  EXPECT_THAT(req("VS AP1 0"), StartsWith("OK AP1 vertical speed 0 ft/min: level at "));
  ASSERT_TRUE(eventually([&] {
    const auto v = rig_.dis.latest("AP1");
    return std::abs(v->v_up_mps) < units::fpm_to_mps(50);
  })) << "VS 0 did not level off";

  for (const std::string line : {"HDG NOPE 180", "ALT NOPE 9000", "SPD NOPE 250", "VS NOPE 0",
                                 "SQUAWK NOPE 1200", "IDENT NOPE", "POS NOPE", "DEL NOPE"})
    EXPECT_THAT(req(line), StartsWith("ERR UNKNOWN_CALLSIGN ")) << line;
  EXPECT_THAT(req("FLY AP1 180"), StartsWith("ERR UNKNOWN_VERB "));
  EXPECT_THAT(req("HDG AP1 400"), StartsWith("ERR BAD_ARG "));
  EXPECT_THAT(req("SQUAWK AP1 7481"), StartsWith("ERR BAD_ARG "));
  EXPECT_EQ(req("DEL AP1"), "OK AP1 deleted");
  EXPECT_EQ(req("LIST"), "OK 0 aircraft");
}

// Route verbs (issue 6 wired into the server): argument and handler errors change nothing;
// good paths engage the route manager and the aircraft flies toward the active fix.
TEST_F(Protocol, RouteVerbsCheckTheirArgumentsAndFlyTheRoute) {
  ASSERT_TRUE(is_ok(req("CRE RT1 A320 40.0 -73.0 90 10000 250")));
  EXPECT_EQ(req("DEFWPT SPY 40.1 -72.8"), "OK waypoint SPY 40.100000 -72.800000");
  EXPECT_EQ(req("DEFWPT EEL N40.0 W072.4"), "OK waypoint EEL 40.000000 -72.400000");

  EXPECT_THAT(req("ADDWPT NOPE SPY"), StartsWith("ERR UNKNOWN_CALLSIGN "));
  EXPECT_THAT(req("ADDWPT RT1 NOWPT"), StartsWith("ERR UNKNOWN_WAYPOINT "));
  EXPECT_THAT(req("ROUTE NOPE SPY EEL"), StartsWith("ERR UNKNOWN_CALLSIGN "));
  EXPECT_THAT(req("ROUTE RT1 SPY NOWPT"), StartsWith("ERR UNKNOWN_WAYPOINT "));
  EXPECT_THAT(req("DIRECT NOPE EEL"), StartsWith("ERR UNKNOWN_CALLSIGN "));
  EXPECT_THAT(req("DCT RT1 NOWPT"), StartsWith("ERR UNKNOWN_WAYPOINT "));
  EXPECT_THAT(req("CAPTURE NOPE"), StartsWith("ERR UNKNOWN_CALLSIGN "));
  EXPECT_THAT(req("CAPTURE RT1"), AllOf(StartsWith("ERR REJECTED "), HasSubstr("no route")));
  EXPECT_THAT(req("INTERCEPT NOPE"), StartsWith("ERR UNKNOWN_CALLSIGN "));
  EXPECT_THAT(req("INTERCEPT RT1"), AllOf(StartsWith("ERR REJECTED "), HasSubstr("no route")));
  EXPECT_THAT(req("ADDWPT RT1"), StartsWith("ERR ARG_COUNT "));
  // A Mach restriction is flown (issue 11); one beyond the type's M_MO is refused, not dropped.
  EXPECT_THAT(req("ADDWPT RT1 SPY FL300 M0.99"), StartsWith("ERR REJECTED "));
  EXPECT_THAT(req("POS RT1"), HasSubstr(" nav heading_hold"));  // the errors changed nothing

  // The first waypoint of an empty route is flown to at once.
  EXPECT_THAT(req("ADDWPT RT1 SPY FL100 250"),
              AllOf(StartsWith("OK RT1 route 1 waypoint"), HasSubstr("route_following")));
  EXPECT_THAT(req("ADDWPT RT1 EEL"), StartsWith("OK RT1 route 2 waypoint"));
  EXPECT_THAT(req("POS RT1"), HasSubstr(" nav route_following to SPY"));
  EXPECT_THAT(req("ROUTE RT1 SPY EEL"), StartsWith("OK RT1 route SPY EEL"));
  EXPECT_THAT(req("CAPTURE RT1"), StartsWith("OK RT1 capturing the route"));
  EXPECT_THAT(req("INTERCEPT RT1"), StartsWith("OK RT1 "));
  EXPECT_THAT(req("DCT RT1 JFK"), HasSubstr("not on the route"));  // a navaid of config/navdata
  EXPECT_EQ(req("DIRECT RT1 EEL"), "OK RT1 direct EEL");
  // EEL lies 3.1 deg east and 0 north: the aircraft turns to fly toward it (bearing ~90 deg).
  EXPECT_TRUE(eventually([&] {
    const auto pos = req("POS RT1");
    const auto at = pos.find(" hdg ");
    return pos.find(" to EEL") != std::string::npos && at != std::string::npos &&
           std::abs(std::stod(pos.substr(at + 5)) - 91.0) < 6.0;
  })) << req("POS RT1");
  EXPECT_EQ(req("HDG RT1 180"), "OK RT1 heading 180 magnetic (167 true)");
  EXPECT_THAT(req("POS RT1"), HasSubstr(" nav heading_hold"));
}

TEST_F(Protocol, SimulationAndSessionCommands) {
  ASSERT_TRUE(is_ok(req("CRE SIM1 A320 40.0 -73.0 90 10000 250")));
  ASSERT_TRUE(is_ok(req("CRE SIM2 B744 40.2 -73.0 270 FL330 M0.84")));
  EXPECT_EQ(req("WIND 40.0 -73.0 * 270 35"), "OK wind 270/35 kt at all altitudes (1 layer)");
  EXPECT_EQ(req("WIND 40.0 -73.0 FL300 260 80"), "OK wind 260/80 kt at 30000 ft (2 layers)");
  EXPECT_THAT(req("WIND 40.0 -73.0 * 400 10"), StartsWith("ERR BAD_ARG "));
  EXPECT_THAT(req("PAUSE"), StartsWith("OK paused at t="));
  const std::string paused = req("STATUS");
  EXPECT_THAT(paused, StartsWith("OK t="));
  EXPECT_THAT(paused, HasSubstr(" paused rate=10.00 aircraft=2 "));
  EXPECT_THAT(paused, HasSubstr(" send_errors=0"));
  EXPECT_THAT(paused, ::testing::ContainsRegex(" late p99=[0-9.]+ms max=[0-9.]+ms overruns="));
  EXPECT_EQ(req("OP"), "OK running");
  // Bare HOLD on the socket is the holding verb without its arguments: refused, nothing paused.
  EXPECT_THAT(req("HOLD"), StartsWith("ERR ARG_COUNT "));
  EXPECT_THAT(req("STATUS"), HasSubstr(" running "));
  EXPECT_THAT(req("FREEZE"), StartsWith("OK paused"));
  EXPECT_EQ(req("RESUME"), "OK running");
  EXPECT_EQ(req("RATE 2"), "OK rate 2.00");
  EXPECT_THAT(req("RATE 0"), StartsWith("ERR BAD_ARG "));
  EXPECT_THAT(req("STATUS"), HasSubstr(" running rate=2.00 aircraft=2 "));
  EXPECT_EQ(req("LIST"), "OK 2 aircraft SIM1 SIM2");
  const std::string help = req("HELP");
  EXPECT_THAT(help, StartsWith("OK "));
  for (const char* verb : {"CRE", "HDG", "ALT", "SPD", "PAUSE", "STATUS", "QUIT"})
    EXPECT_THAT(help, HasSubstr(verb));
  EXPECT_THAT(req("HELP ALT"), ::testing::AllOf(StartsWith("OK "), HasSubstr("ALT callsign alt")));
  EXPECT_THAT(req("HELP NOPE"), StartsWith("ERR "));
  EXPECT_EQ(req("QUIT"), "OK bye");
  EXPECT_TRUE(rig_.control->closed_by_server());
  // A second session sees the same simulation.
  ControlClient again(*rig_.server->control_port());
  ASSERT_TRUE(again.connected());
  EXPECT_EQ(again.request("LIST"), "OK 2 aircraft SIM1 SIM2");
}

TEST_F(Protocol, JsonFormat) {
  ASSERT_TRUE(is_ok(req("CRE JS1 A320 40.0 -73.0 90 10000 250")));
  ASSERT_TRUE(eventually([&] { return rig_.dis.count("JS1") > 0; }));
  ASSERT_TRUE(is_ok(req("PAUSE")));
  auto parse = [&](const std::string& line) {
    const std::string r = req(line);
    auto j = nlohmann::json::parse(r, nullptr, false);
    EXPECT_FALSE(j.is_discarded()) << line << " -> " << r;
    return j;
  };
  const auto f = parse("FORMAT JSON");
  EXPECT_EQ(f.value("ok", false), true);
  const auto pos = parse("POS JS1");
  ASSERT_TRUE(pos.value("ok", false)) << pos.dump();
  const auto& d = pos.at("data");
  EXPECT_EQ(d.at("callsign"), "JS1");
  EXPECT_EQ(d.at("type"), "A320");
  EXPECT_NEAR(d.at("alt_ft").get<double>(), 10000.0, 1.0);
  EXPECT_NEAR(d.at("cas_kt").get<double>(), 250.0, 1.0);
  EXPECT_EQ(d.at("squawk").get<int>(), 02000);  // no code assigned yet
  // Paused, the JSON position is the one the frozen ESPDUs carry.
  ASSERT_TRUE(eventually([&] { return rig_.dis.latest("JS1")->frozen(); }));
  const auto v = *rig_.dis.latest("JS1");
  EXPECT_NEAR(d.at("lat_deg").get<double>(), v.lat_deg, 1e-6);
  EXPECT_NEAR(d.at("lon_deg").get<double>(), v.lon_deg, 1e-6);
  // POS gives the pressure altitude, the ESPDU the geometric height of it (ISA here).
  EXPECT_NEAR(atmosphere::geometric_height_m(units::ft_to_m(d.at("alt_ft").get<double>()), 0.0),
              v.h_m, 0.01);
  EXPECT_NEAR(angle_diff_deg(d.at("heading_deg").get<double>(), v.heading_deg), 0.0, 1e-3);

  const auto err = parse("POS NOPE");
  EXPECT_EQ(err.value("ok", true), false);
  EXPECT_EQ(err.value("error", ""), "UNKNOWN_CALLSIGN");
  EXPECT_EQ(parse("FLY").value("error", ""), "UNKNOWN_VERB");
  const auto list = parse("LIST");
  ASSERT_TRUE(list.at("data").at("aircraft").is_array());
  ASSERT_EQ(list.at("data").at("aircraft").size(), 1u);
  EXPECT_EQ(list.at("data").at("aircraft")[0].at("callsign"), "JS1");
  const auto status = parse("STATUS");
  EXPECT_EQ(status.at("data").at("aircraft").get<int>(), 1);
  EXPECT_EQ(status.at("data").at("paused").get<bool>(), true);
  EXPECT_DOUBLE_EQ(status.at("data").at("rate").get<double>(), 10.0);
  // The figures of the periodic log line (README "Running the server"), lateness max included.
  for (const char* key : {"tick_p50_ms", "tick_p99_ms", "tick_max_ms", "late_p99_ms", "late_max_ms",
                          "overruns", "slip_s", "pdus_per_s", "bytes_per_s"})
    EXPECT_TRUE(status.at("data").contains(key)) << key;
  EXPECT_EQ(req("FORMAT TEXT"), "OK format TEXT");
  EXPECT_EQ(req("LIST"), "OK 1 aircraft JS1");
}

TEST_F(Protocol, MalformedCommandsChangeNothing) {
  ASSERT_TRUE(is_ok(req("CRE MAL1 A320 40.0 -73.0 90 10000 250")));
  ASSERT_TRUE(is_ok(req("PAUSE")));
  const std::string pos = req("POS MAL1");
  const std::string list = req("LIST");
  const std::string long_line(20000, 'A');
  for (const std::string& line :
       {std::string("ALT MAL1 FLabc"), std::string("HDG MAL1 400"), std::string("SPD MAL1 -5"),
        std::string("VS MAL1 abc"), std::string("SQUAWK MAL1 7481"),
        std::string("CRE MAL2 A320 91 0 0 10000 250"), std::string("CRE MAL2 A320"),
        std::string("DEL"), std::string("HDG MAL1 90 X"), std::string("WIND 40 -73 * 400 10"),
        std::string("RATE -1"), std::string("ALT MAL1 9000 1000 7"), std::string("MAL1"),
        std::string("\x01\x02\x7f binary"), long_line}) {
    const std::string r = req(line);
    EXPECT_THAT(r, StartsWith("ERR ")) << line.substr(0, 40);
  }
  EXPECT_EQ(req("POS MAL1"), pos);
  EXPECT_EQ(req("LIST"), list);
  EXPECT_THAT(req("STATUS"), HasSubstr(" paused rate=10.00 aircraft=1 "));
  // The session still works, and so does the aircraft.
  EXPECT_EQ(req("OP"), "OK running");
  EXPECT_TRUE(eventually([&] { return req("POS MAL1") != pos; }));
}

TEST_F(Protocol, SquawkAndIdentShowInTheIffPdu) {
  ASSERT_TRUE(is_ok(req("CRE SQK1 A320 40.0 -73.0 90 10000 250")));
  ASSERT_TRUE(eventually([&] { return !rig_.dis.iff_history("SQK1").empty(); }));
  const auto first = rig_.dis.iff_history("SQK1").front();
  EXPECT_EQ(first.parameters[2] & 0x0FFF, 02000) << "a new aircraft squawks 2000";
  EXPECT_EQ(first.modifier & dis::iff::kModifierIdent, 0);
  ASSERT_TRUE(first.mode_s.has_value());
  EXPECT_EQ(std::string(first.mode_s->aircraft_id.data(), 4), "SQK1");

  ASSERT_EQ(req("SQUAWK SQK1 7421"), "OK SQK1 squawk 7421");
  ASSERT_TRUE(eventually([&] {
    const auto h = rig_.dis.iff_history("SQK1");
    return (h.back().parameters[2] & 0x0FFF) == 07421 &&
           (h.back().parameters[2] & dis::iff::kParamOn) != 0;
  })) << "Mode 3/A 7421 never showed on the IFF PDU";
  EXPECT_EQ(rig_.dis.iff_history("SQK1").back().modifier & dis::iff::kModifierIdent, 0);

  const std::size_t before = rig_.dis.iff_history("SQK1").size();
  ASSERT_EQ(req("IDENT SQK1"), "OK SQK1 ident");
  ASSERT_TRUE(eventually([&] {
    const auto h = rig_.dis.iff_history("SQK1");
    for (std::size_t i = before; i < h.size(); ++i)
      if (h[i].modifier & dis::iff::kModifierIdent) return (h[i].parameters[2] & 0x0FFF) == 07421;
    return false;
  })) << "no IFF PDU with the ident (SPI) bit after IDENT";
  // SPI lasts 18 s of simulated time (under 2 s here at 10x), then clears.
  ASSERT_TRUE(eventually([&] {
    return (rig_.dis.iff_history("SQK1").back().modifier & dis::iff::kModifierIdent) == 0;
  })) << "the ident bit never cleared";
}

TEST_F(Protocol, DelSendsADeactivatedPduForThatEntityOnly) {
  ASSERT_TRUE(is_ok(req("CRE DEL1 A320 40.0 -73.0 90 10000 250")));
  ASSERT_TRUE(is_ok(req("CRE KEEP1 A320 40.2 -73.0 90 10000 250")));
  ASSERT_TRUE(eventually([&] { return rig_.dis.count("DEL1") > 0 && rig_.dis.count("KEEP1"); }));
  const auto id = rig_.dis.latest("DEL1")->pdu.entity_id;
  EXPECT_EQ(req("DEL DEL1"), "OK DEL1 deleted");
  ASSERT_TRUE(eventually([&] { return rig_.dis.latest("DEL1")->deactivated(); }))
      << "no deactivated ESPDU after DEL";
  const auto last = *rig_.dis.latest("DEL1");
  EXPECT_EQ(last.pdu.entity_id, id);
  const std::size_t n_keep = rig_.dis.count("KEEP1");
  ASSERT_TRUE(eventually([&] { return rig_.dis.count("KEEP1") > n_keep + 20; }));
  // The final PDU goes out three times (UDP may lose one); nothing but those follows it.
  const auto h = rig_.dis.history("DEL1");
  std::size_t first = 0;
  while (first < h.size() && !h[first].deactivated()) ++first;
  ASSERT_LT(first, h.size());
  for (std::size_t i = first; i < h.size(); ++i)
    EXPECT_TRUE(h[i].deactivated()) << "an active ESPDU after the deactivated one, #" << i;
  EXPECT_EQ(h.size() - first, 3u) << "deactivated copies";
  EXPECT_FALSE(rig_.dis.latest("KEEP1")->deactivated());
  EXPECT_EQ(req("LIST"), "OK 1 aircraft KEEP1");
  EXPECT_THAT(req("POS DEL1"), StartsWith("ERR UNKNOWN_CALLSIGN "));
  // The callsign is free again.
  EXPECT_THAT(req("CRE DEL1 A320 40.0 -73.0 90 10000 250"), StartsWith("OK DEL1 created"));
}

TEST(ProtocolAuth, ATokenIsRequiredBeforeAnyCommand) {
  RigOptions o;
  o.extra_args = {"--token", "s3cret-s3cret-s3cret"};
  ServerRig rig(o);
  ASSERT_TRUE(rig.ok()) << rig.failure;
  EXPECT_THAT(rig.server->log(), HasSubstr("(token required)"));
  EXPECT_THAT(rig.control->request("LIST"), StartsWith("ERR AUTH "));
  EXPECT_THAT(rig.control->request("AUTH wrong"), StartsWith("ERR AUTH "));
  EXPECT_TRUE(rig.control->closed_by_server());
  ControlClient good(*rig.server->control_port());
  EXPECT_EQ(good.request("AUTH s3cret-s3cret-s3cret"), "OK authenticated");
  EXPECT_EQ(good.request("LIST"), "OK 0 aircraft");
}

}  // namespace
}  // namespace tgf::itest

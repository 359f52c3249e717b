// The HOLD verb on the real aircraft (an A320 of the shipped fleet, 10 Hz): entries from the
// arrival heading of each ICAO Doc 8168 sector, the racetrack in a 50 kt wind from four
// directions inside the protected-area box of tests/adm/holding_pattern_test.cpp, inbound legs
// within 10 s of 1 min, the holding speed, exits by DCT / HDG / ROUTE / a new HOLD, and bad
// input that changes nothing. The state is read back through POS's JSON, as a client would.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "adm/navigation/geodesy.h"
#include "core/units.h"
#include "tests/server/command_context_support.h"

namespace tgf::server {
namespace {

using units::deg_to_rad;
using units::m_to_nm;
using units::nm_to_m;
using units::rad_to_deg;

// The holding fix, and the position `nm` before it on a course `heading_deg` towards it.
constexpr double kFixLat = 40.0, kFixLon = -73.0;
nav::LatLon fix_pos() { return {deg_to_rad(kFixLat), deg_to_rad(kFixLon)}; }
nav::LatLon before_fix(double heading_deg, double nm) {
  return nav::geodesic_direct(fix_pos(), deg_to_rad(heading_deg + 180.0), nm_to_m(nm));
}

struct Holding {
  test::ContextParts p;
  explicit Holding(double arrival_deg, double alt_ft = 10000, double nm = 12) {
    EXPECT_TRUE(p.run("DEFWPT HOLDX 40.0 -73.0").ok);
    const nav::LatLon s = before_fix(arrival_deg, nm);
    char cre[160];
    std::snprintf(cre, sizeof cre, "CRE CON1 A320 %.8f %.8f %.3f %.0f 250", rad_to_deg(s.lat_rad),
                  rad_to_deg(s.lon_rad), arrival_deg, alt_ft);
    const Reply r = p.run(cre);
    EXPECT_TRUE(r.ok) << r.message;
    // A pilot's selected speed (a new aircraft flies its schedule): the hold's limit replaces
    // it and leaving the hold restores it.
    EXPECT_TRUE(p.run("SPD CON1 250").ok);
  }
  Flight& flight() { return *p.traffic.find("CON1"); }
  void step() {
    Flight& f = flight();
    f.guidance.update(f.aircraft, p.airspace.env);
    f.aircraft.step(p.airspace.env);
    t_s += 0.1;
  }
  nlohmann::json hold() { return p.run("POS CON1").data.at("hold"); }
  nav::LatLon pos() {
    const auto& x = flight().aircraft.state().position;
    return {x.lat_rad, x.lon_rad};
  }
  double t_s = 0;
};

struct EntryCase {
  double arrival_deg;
  const char* turn;
  const char* entry;
};
class HoldVerbEntries : public ::testing::TestWithParam<EntryCase> {};

// Inbound course 360: with right turns the sectors (Doc 8168 Vol I, heading relative to the
// inbound course in the turn direction) are direct -70..110, teardrop 110..180, parallel
// 180..290; with left turns mirrored.
TEST_P(HoldVerbEntries, EntryOfTheArrivalSectorThenTheRacetrack) {
  const EntryCase k = GetParam();
  Holding h(k.arrival_deg);
  const Reply r = h.p.run(std::string("HOLD CON1 HOLDX 360 ") + k.turn + " 1");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(h.p.run("POS CON1").data.at("nav_mode"), "hold");
  int laps = 0;
  while (h.t_s < 1800 && laps < 3) {
    h.step();
    laps = h.hold().at("laps").get<int>();
  }
  const auto s = h.hold();
  EXPECT_EQ(s.at("entry"), k.entry);
  EXPECT_GE(laps, 3);
  EXPECT_EQ(s.at("turn"), k.turn);
  EXPECT_NEAR(s.at("inbound_course_deg").get<double>(), 0.0, 1e-6);
  // At the third passage the aircraft is at the fix on the inbound course.
  EXPECT_LT(m_to_nm(nav::geodesic_inverse(h.pos(), fix_pos()).s_m), 0.3);
  const double trk = rad_to_deg(h.flight().guidance.last_input().track_rad);
  EXPECT_LT(std::min(trk, 360.0 - trk), 10.0) << trk;
}

INSTANTIATE_TEST_SUITE_P(
    Doc8168Sectors, HoldVerbEntries,
    ::testing::Values(EntryCase{30, "R", "direct"}, EntryCase{90, "R", "direct"},
                      EntryCase{150, "R", "teardrop"}, EntryCase{240, "R", "parallel"},
                      EntryCase{330, "L", "direct"}, EntryCase{210, "L", "teardrop"},
                      EntryCase{120, "L", "parallel"}),
    [](const ::testing::TestParamInfo<EntryCase>& p) {
      return std::string(p.param.turn) + std::to_string(static_cast<int>(p.param.arrival_deg));
    });

// 50 kt wind from four directions at 10,000 ft, 230 kt IAS holding speed (267 kt TAS ISA).
// The protected-area box is the one of tests/adm/holding_pattern_test.cpp, from the ICAO Doc
// 8168 Vol II template parameters for 230 kt IAS at 10,000 ft (TAS at ISA+15 275 kt, 25 deg
// bank, r = 2.36 nm, 1 min outbound, ICAO wind 112 kt, drift allowance 2.6 nm on each side):
// behind the fix <= 9.5 nm, ahead <= 5.3 nm, holding side <= 7.3 nm, other side <= 2.6 nm
// (tgf: 0.5 nm after the entry).
class HoldVerbWind : public ::testing::TestWithParam<double> {};

TEST_P(HoldVerbWind, InsideTheProtectedAreaWithOneMinuteInboundLegs) {
  const double from_deg = GetParam();
  Holding h(0.0);
  char wind[96];
  std::snprintf(wind, sizeof wind, "WIND 40 -73 * %.0f 50", from_deg);
  ASSERT_TRUE(h.p.run(wind).ok);
  ASSERT_TRUE(h.p.run("HOLD CON1 HOLDX 360 R").ok);
  double behind = 0, ahead = 0, side = 0, other = 0, cas_max_kt = 0;
  std::vector<double> inbound;
  int laps = 0;
  while (h.t_s < 2400) {
    h.step();
    const auto s = h.hold();
    const int now = s.at("laps").get<int>();
    if (now != laps) {
      laps = now;
      if (laps >= 2) inbound.push_back(s.at("last_inbound_s").get<double>());
    }
    if (laps >= 1) {
      const Eigen::Vector2d ne = nav::rhumb_vector_ne_m(fix_pos(), h.pos());
      behind = std::max(behind, -m_to_nm(ne.x()));
      ahead = std::max(ahead, m_to_nm(ne.x()));
      side = std::max(side, m_to_nm(ne.y()));
      if (laps >= 2) other = std::max(other, -m_to_nm(ne.y()));
      if (laps >= 2) cas_max_kt = std::max(cas_max_kt, h.p.run("POS CON1").data.at("cas_kt").get<double>());
    }
  }
  std::printf("wind from %03.0f: %zu inbound legs", from_deg, inbound.size());
  for (double v : inbound) std::printf(" %.1f", v);
  std::printf(" s; behind %.2f ahead %.2f side %.2f other %.2f nm; cas max %.1f kt\n", behind,
              ahead, side, other, cas_max_kt);
  ASSERT_GE(inbound.size(), 5u);
  for (std::size_t i = 1; i < inbound.size(); ++i) EXPECT_NEAR(inbound[i], 60.0, 10.0) << i;
  EXPECT_LT(behind, 9.5);
  EXPECT_LT(ahead, 5.3);
  EXPECT_LT(side, 7.3);
  EXPECT_LT(other, 0.5);
  // ICAO holding speed at 10,000 ft: 230 kt IAS (the aircraft was at 250 kt).
  EXPECT_LT(cas_max_kt, 232.0);
  EXPECT_NEAR(h.hold().at("holding_speed_kt").get<double>(), 230.0, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(FourWinds, HoldVerbWind, ::testing::Values(0.0, 90.0, 180.0, 270.0),
                         [](const ::testing::TestParamInfo<double>& p) {
                           return "From" + std::to_string(static_cast<int>(p.param));
                         });

TEST(HoldVerb, DefaultsFromThePresentBearingAndTheAltitude) {
  Holding h(45.0, 16000);  // above 14,000 ft: 1.5 min legs, 240 kt
  const Reply r = h.p.run("HOLD CON1 HOLDX");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NE(r.message.find("right turns"), std::string::npos) << r.message;
  for (int i = 0; i < 20; ++i) h.step();
  const auto s = h.hold();
  EXPECT_NEAR(s.at("inbound_course_deg").get<double>(), 45.0, 1.0);  // the bearing to the fix
  EXPECT_EQ(s.at("turn"), "R");
  EXPECT_EQ(s.at("leg_time_s").get<double>(), 90.0);
  EXPECT_NEAR(s.at("holding_speed_kt").get<double>(), 240.0, 1e-6);
}

TEST(HoldVerb, ADistanceLegAndAFixRadialDistance) {
  Holding h(0.0);
  ASSERT_TRUE(h.p.run("HOLD CON1 HOLDX 360 L 5NM").ok);
  EXPECT_NEAR(h.hold().at("leg_distance_nm").get<double>(), 5.0, 1e-9);
  // From a fix (no variation in the data) the radial is true: HOLDX180010 is 10 nm south.
  const Reply r = h.p.run("HOLD CON1 HOLDX180010 360");
  ASSERT_TRUE(r.ok) << r.message;
  const auto& fix = h.flight().guidance.manager().holding().spec().fix;
  const auto d = nav::geodesic_inverse(fix_pos(), fix.pos);
  EXPECT_NEAR(m_to_nm(d.s_m), 10.0, 1e-6);
}

TEST(HoldVerb, BadInputIsAClearErrorThatChangesNothing) {
  Holding h(0.0);
  ASSERT_TRUE(h.p.run("HDG CON1 10").ok);
  const auto mode = [&] { return h.p.run("POS CON1").data.at("nav_mode").get<std::string>(); };
  Reply r = h.p.run("HOLD CON1 NOWHERE 360");
  EXPECT_EQ(r.code, ErrorCode::unknown_waypoint);
  EXPECT_NE(r.message.find("NOWHERE"), std::string::npos);
  for (const char* leg : {"0", "11", "1.5MIN", "X", "60NM", "-2", "NM", "1e1"}) {
    r = h.p.run(std::string("HOLD CON1 HOLDX 360 R ") + leg);
    EXPECT_EQ(r.code, ErrorCode::bad_arg) << leg;
    EXPECT_NE(r.message.find("HOLD leg"), std::string::npos) << r.message;
  }
  EXPECT_EQ(h.p.run("HOLD NOBODY HOLDX").code, ErrorCode::unknown_callsign);
  EXPECT_EQ(mode(), "heading_hold");
}

// DCT, HDG, ROUTE and a new HOLD each leave the hold; the speed from before comes back.
TEST(HoldVerb, ExitsByDirectHeadingRouteAndANewHold) {
  Holding h(0.0);
  ASSERT_TRUE(h.p.run("DEFWPT EXITA 40.5 -73.0").ok);
  ASSERT_TRUE(h.p.run("DEFWPT EXITB 40.9 -73.0").ok);
  const auto mode = [&] { return h.p.run("POS CON1").data.at("nav_mode").get<std::string>(); };
  const auto hold_and_fly = [&] {
    ASSERT_TRUE(h.p.run("HOLD CON1 HOLDX 360").ok);
    for (int i = 0; i < 600; ++i) h.step();
    ASSERT_EQ(mode(), "hold");
  };
  ASSERT_TRUE(h.p.run("ROUTE CON1 EXITA EXITB").ok);  // kept by the HOLD, for the DCT below
  hold_and_fly();
  EXPECT_NEAR(h.flight().guidance.holding_speed_cas_mps(), units::kt_to_mps(230), 1e-9);
  ASSERT_TRUE(h.p.run("DCT CON1 EXITA").ok);  // a fix of the route: leaves the hold
  h.step();
  EXPECT_NE(mode(), "hold");
  EXPECT_EQ(h.flight().guidance.holding_speed_cas_mps(), 0.0);
  EXPECT_NEAR(h.flight().aircraft.targets().speed.cas_mps, units::kt_to_mps(250), 0.05);
  hold_and_fly();
  ASSERT_TRUE(h.p.run("HDG CON1 090").ok);
  h.step();
  EXPECT_EQ(mode(), "heading_hold");
  hold_and_fly();
  ASSERT_TRUE(h.p.run("ROUTE CON1 EXITA EXITB").ok);
  h.step();
  EXPECT_NE(mode(), "hold");
  hold_and_fly();
  ASSERT_TRUE(h.p.run("HOLD CON1 EXITB 180 L").ok);
  h.step();
  EXPECT_EQ(h.hold().at("fix"), "EXITB");
  // A SPD during the hold is flown: the holding speed is released.
  ASSERT_TRUE(h.p.run("SPD CON1 210").ok);
  h.step();
  EXPECT_EQ(h.flight().guidance.holding_speed_cas_mps(), 0.0);
  for (int i = 0; i < 50; ++i) h.step();
  EXPECT_NEAR(h.flight().aircraft.targets().speed.cas_mps, units::kt_to_mps(210), 1e-6);
}

}  // namespace
}  // namespace tgf::server

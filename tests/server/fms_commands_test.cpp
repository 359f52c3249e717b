// DEST, ORIG, LNAV and VNAV (BlueSky's FMS verbs, fms_commands.h) through the real Simulation
// with the shipped nav data (config/navdata/new_york.yaml: KJFK 40.63975 N 73.77893 W; ILS
// runways 04L (31.1 deg true), 22R (211.1), 31L (301.1); 13R without ILS). BlueSky's meaning
// (bluesky/traffic/autopilot.py): DEST flies the aircraft to the destination with LNAV and
// VNAV on; tgf then lands it on an ILS runway (docs/bluesky.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "adm/navigation/geodesy.h"
#include "server/command_parser.h"
#include "server/simulation.h"
#include "tests/server/simulation_support.h"

namespace tgf::server {
namespace {

using units::ft_to_m;
using units::m_to_ft;
using units::nm_to_m;

using test::parsed;

class FmsCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    sim = test::fast_simulation(true);
  }
  Reply run(std::string_view line) { return sim->apply(parsed(line)); }
  const Flight* flight(const std::string& cs) const {
    return test::find_flight(*sim, cs);
  }
  // Runs until `cs` is gone or `max_s` of simulated time has passed; true when it left.
  bool run_until_gone(const std::string& cs, double max_s, bool* rolled_out = nullptr) {
    while (sim->sim_time_s() < max_s) {
      const Flight* f = flight(cs);
      if (!f) return true;
      if (rolled_out && f->aircraft.phase() == FlightPhase::rollout) *rolled_out = true;
      sim->tick();
    }
    return flight(cs) == nullptr;
  }
  std::unique_ptr<Simulation> sim;
};

const nav::LatLon kKjfk{units::deg_to_rad(40.63975), units::deg_to_rad(-73.77893)};

// 30 nm south-west of KJFK, heading away from it: DEST KJFK turns it round, to the final fix of
// 04L (the ILS runway most in line with an arrival from the south-west in calm air), lands it
// on 04L and it leaves the traffic at the end of its roll.
TEST_F(FmsCommands, DestToAnAirportFliesToItsRunwayAndLands) {
  ASSERT_TRUE(run("CRE ARR1 A320 40.28 -74.15 240 6000 250").ok);
  const Reply r = run("DEST ARR1 KJFK");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.data["runway"], "KJFK/04L") << r.message;
  const Flight* f = flight("ARR1");
  ASSERT_NE(f, nullptr);
  const auto& route = f->guidance.manager().route();
  ASSERT_EQ(route.size(), 2u);
  EXPECT_EQ(route[1].fix.id, "KJFK/04L");
  // The final fix: 10 nm before the threshold on the extended centre line, at 3,100 ft
  // (3 deg glide slope at 10 nm: 12 ft + 3,183 ft, to the 100 ft below).
  const nav::LatLon thr{units::deg_to_rad(40.62200), units::deg_to_rad(-73.78560)};
  const nav::Line to_thr = nav::geodesic_inverse(route[0].fix.pos, thr);
  EXPECT_NEAR(to_thr.s_m, nm_to_m(10.0), 1.0);
  EXPECT_NEAR(units::rad_to_deg(to_thr.azi_rad), 31.1, 0.1);
  EXPECT_NEAR(m_to_ft(route[0].fix.constraints.alt_m), 3100.0, 1e-6);
  EXPECT_NE(f->guidance.manager().mode(), guidance::GuidanceMode::heading_hold);  // LNAV on
  bool rolled_out = false;
  EXPECT_TRUE(run_until_gone("ARR1", 3600.0, &rolled_out));
  EXPECT_TRUE(rolled_out) << "removed without landing";
  EXPECT_EQ(run("POS ARR1").code, ErrorCode::unknown_callsign);
}

// DEST clears the ILS as ILS clears a flight on a route (seed 10.7): 30 nm along the route from
// the threshold, still on the leg to the final approach fix, with the approach energy measured
// along the route (the FAF 10 nm out, then the localizer; the turn at the FAF only shortens it).
TEST_F(FmsCommands, DestClearsTheIlsThirtyMilesOutOnTheRouteDistance) {
  ASSERT_TRUE(run("CRE ARR1 A320 40.28 -74.15 240 6000 250").ok);
  ASSERT_TRUE(run("DEST ARR1 KJFK").ok);
  const Flight* f = flight("ARR1");
  ASSERT_NE(f, nullptr);
  EXPECT_FALSE(f->aircraft.ils_armed());
  sim->tick();
  sim->tick();
  ASSERT_TRUE(f->aircraft.ils_armed()) << "not cleared inside 30 nm";
  EXPECT_EQ(f->guidance.manager().status().leg, 0) << "still on the leg to the FAF";
  const auto& x = f->aircraft.state().position;
  const double to_faf_nm = units::m_to_nm(nav::geodesic_inverse(
      {x.lat_rad, x.lon_rad}, f->guidance.manager().route()[0].fix.pos).s_m);
  const double got_nm = units::m_to_nm(f->aircraft.approach_guidance().distance_remaining_m());
  EXPECT_LE(got_nm, to_faf_nm + 10.0 + 0.01);
  EXPECT_GT(got_nm, to_faf_nm + 10.0 - 1.0);
  EXPECT_LE(got_nm, 30.0);
}

// A wind from 211 deg makes 22R the runway (its headwind), though the arrival is from the
// south-west; DEST to a runway without ILS is refused and changes nothing.
TEST_F(FmsCommands, DestChoosesTheRunwayByTheWindAndRefusesOneWithoutIls) {
  ASSERT_TRUE(run("WIND 40.6 -73.8 * 211 20").ok);
  ASSERT_TRUE(run("CRE ARR2 A320 40.28 -74.15 030 6000 250").ok);
  EXPECT_EQ(run("DEST ARR2 KJFK/13R").code, ErrorCode::rejected);
  EXPECT_EQ(run("DEST ARR2 KJFK/99X").code, ErrorCode::unknown_waypoint);
  EXPECT_EQ(run("DEST ARR2 NOWHERE").code, ErrorCode::unknown_waypoint);
  EXPECT_EQ(run("DEST NOPE KJFK").code, ErrorCode::unknown_callsign);
  EXPECT_TRUE(flight("ARR2")->guidance.manager().route().empty());
  EXPECT_TRUE(flight("ARR2")->destination.empty());
  const Reply r = run("DEST ARR2 KJFK");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.data["runway"], "KJFK/22R") << r.message;
  EXPECT_EQ(flight("ARR2")->destination, "KJFK");
}

// DEST to a waypoint on an empty route: flown to at once (LNAV and VNAV on, BlueSky's
// setdest); on a longer route it is appended and the flight goes on as it was.
TEST_F(FmsCommands, DestToAWaypointIsTheRoutesLastAndTheOnlyOneIsFlownTo) {
  ASSERT_TRUE(run("DEFWPT DST1 40.50 -73.50").ok);
  ASSERT_TRUE(run("DEFWPT MID1 40.40 -73.60").ok);
  ASSERT_TRUE(run("CRE WPT1 A320 40.30 -73.70 270 8000 250").ok);  // heading away
  ASSERT_TRUE(run("DEST WPT1 DST1").ok);
  const Flight* f = flight("WPT1");
  ASSERT_NE(f, nullptr);
  EXPECT_NE(f->guidance.manager().mode(), guidance::GuidanceMode::heading_hold);
  double closest = 1e12;
  const nav::LatLon dst{units::deg_to_rad(40.50), units::deg_to_rad(-73.50)};
  while (sim->sim_time_s() < 900.0) {
    sim->tick();
    const auto& p = f->aircraft.state().position;
    closest = std::min(closest, nav::geodesic_inverse({p.lat_rad, p.lon_rad}, dst).s_m);
  }
  EXPECT_LT(closest, nm_to_m(1.0));  // it got there (an aircraft turning round and flying 12 nm)

  ASSERT_TRUE(run("CRE WPT2 A320 40.30 -73.70 090 8000 250").ok);
  ASSERT_TRUE(run("ADDWPT WPT2 MID1").ok);
  ASSERT_TRUE(run("ADDWPT WPT2 DST1").ok);
  ASSERT_TRUE(run("DEST WPT2 KEWR").ok);  // an airport far behind: appended, KEWR has ILS
  const auto& r2 = flight("WPT2")->guidance.manager().route();
  ASSERT_EQ(r2.size(), 4u);
  EXPECT_EQ(r2[0].fix.id, "MID1");
  EXPECT_EQ(r2[1].fix.id, "DST1");
  EXPECT_EQ(r2[3].fix.id.substr(0, 5), "KEWR/");
  EXPECT_EQ(flight("WPT2")->guidance.manager().status().fix_id, "MID1");  // still flying to it
}

TEST_F(FmsCommands, OrigIsRecordedAndAnUnknownOneRefused) {
  ASSERT_TRUE(run("CRE DEP1 A320 40.7 -73.9 090 5000 250").ok);
  EXPECT_EQ(run("ORIG DEP1 XXXXX").code, ErrorCode::unknown_waypoint);
  EXPECT_TRUE(flight("DEP1")->origin.empty());
  ASSERT_TRUE(run("ORIG DEP1 KJFK").ok);
  EXPECT_EQ(flight("DEP1")->origin, "KJFK");
  EXPECT_TRUE(flight("DEP1")->guidance.manager().route().empty());  // bookkeeping only
}

// LNAV OFF holds the present heading and keeps the route; LNAV ON captures it again; VNAV OFF
// stops flying the crossing altitudes; the refusals of BlueSky's setLNAV/setVNAV change nothing.
TEST_F(FmsCommands, LnavAndVnavSwitchTheRouteGuidance) {
  ASSERT_TRUE(run("CRE NAV1 A320 40.30 -73.70 090 8000 250").ok);
  EXPECT_EQ(run("LNAV NAV1 ON").code, ErrorCode::rejected);  // no route
  EXPECT_EQ(run("VNAV NAV1 ON").code, ErrorCode::rejected);  // LNAV off
  ASSERT_TRUE(run("DEFWPT EAST1 40.30 -73.20").ok);
  ASSERT_TRUE(run("DEFWPT EAST2 40.30 -72.80").ok);
  ASSERT_TRUE(run("ADDWPT NAV1 EAST1 5000").ok);
  ASSERT_TRUE(run("ADDWPT NAV1 EAST2").ok);
  const Flight* f = flight("NAV1");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(run("LNAV NAV1").message, "NAV1 LNAV ON");
  for (int i = 0; i < 100; ++i) sim->tick();
  ASSERT_TRUE(run("LNAV NAV1 OFF").ok);
  EXPECT_EQ(f->guidance.manager().mode(), guidance::GuidanceMode::heading_hold);
  EXPECT_EQ(f->guidance.manager().route().size(), 2u);  // kept
  EXPECT_EQ(run("LNAV NAV1").message, "NAV1 LNAV OFF");
  EXPECT_EQ(run("VNAV NAV1 ON").code, ErrorCode::rejected);
  ASSERT_TRUE(run("LNAV NAV1 TRUE").ok);
  EXPECT_NE(f->guidance.manager().mode(), guidance::GuidanceMode::heading_hold);
  ASSERT_TRUE(run("VNAV NAV1 OFF").ok);
  EXPECT_TRUE(f->vertical.altitudes_suspended());
  EXPECT_EQ(run("VNAV NAV1").message, "NAV1 VNAV OFF");
  // Not descending to the 5,000 ft at EAST1 with VNAV off: it keeps 8,000 ft.
  for (int i = 0; i < 1200; ++i) sim->tick();
  EXPECT_NEAR(m_to_ft(f->aircraft.state().position.h_m), 8000.0, 100.0);
  ASSERT_TRUE(run("VNAV NAV1 ON").ok);
  EXPECT_FALSE(f->vertical.altitudes_suspended());
}

// LNAV OFF on an ILS clearance is a vector-off as HDG is: the clearance and the localizer end,
// the aircraft holds its altitude, and the reply says so.
TEST_F(FmsCommands, LnavOffCancelsAnIlsClearance) {
  // 12 nm out on 04L's extended centre line (course 031.1 true), 3,000 ft, heading in.
  const nav::LatLon p = nav::rhumb_direct(kKjfk, units::deg_to_rad(211.1), nm_to_m(12));
  char cre[96];
  std::snprintf(cre, sizeof cre, "CRE ILS1 A320 %.5f %.5f 031 3000 180",
                units::rad_to_deg(p.lat_rad), units::rad_to_deg(p.lon_rad));
  ASSERT_TRUE(run(cre).ok);
  ASSERT_TRUE(run("ILS ILS1 KJFK/04L").ok);
  const Flight* f = flight("ILS1");
  ASSERT_NE(f, nullptr);
  ASSERT_TRUE(f->aircraft.ils_armed());
  for (int i = 0; i < 50; ++i) sim->tick();
  const Reply r = run("LNAV ILS1 OFF");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NE(r.message.find("ILS approach cancelled"), std::string::npos) << r.message;
  EXPECT_FALSE(f->aircraft.ils_armed());
  EXPECT_FALSE(f->approach_on_final);
  const double h0 = f->aircraft.state().position.h_m;
  for (int i = 0; i < 1200; ++i) sim->tick();  // 2 min: no glide slope, no landing
  ASSERT_NE(flight("ILS1"), nullptr);
  EXPECT_EQ(f->aircraft.phase(), FlightPhase::airborne);
  EXPECT_NEAR(f->aircraft.state().position.h_m, h0, ft_to_m(150.0));
}

// HDG during the prepare-for-approach descent of a high arrival (seed 10.2) levels where the
// aircraft is: it neither climbs back to its old cleared altitude nor goes on descending.
TEST_F(FmsCommands, HdgDuringTheHighDescentLevelsWhereTheAircraftIs) {
  const nav::LatLon p = nav::rhumb_direct(kKjfk, units::deg_to_rad(211.1), nm_to_m(30));
  char cre[96];
  std::snprintf(cre, sizeof cre, "CRE HI1 A320 %.5f %.5f 031 11000 300",
                units::rad_to_deg(p.lat_rad), units::rad_to_deg(p.lon_rad));
  ASSERT_TRUE(run(cre).ok);
  ASSERT_TRUE(run("ILS HI1 KJFK/04L").ok);
  const Flight* f = flight("HI1");
  ASSERT_NE(f, nullptr);
  int t = 0;
  while (t < 3000 && f->aircraft.state().position.h_m > ft_to_m(10000.0)) {
    sim->tick();
    ++t;
  }
  ASSERT_LT(f->aircraft.state().position.h_m, ft_to_m(10000.0)) << "no prepare-for-approach descent";
  const Reply r = run("HDG HI1 090");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NE(r.message.find("ILS approach cancelled"), std::string::npos) << r.message;
  EXPECT_FALSE(f->aircraft.ils_armed());
  const double h0 = f->aircraft.state().position.h_m;
  for (int i = 0; i < 1200; ++i) sim->tick();
  EXPECT_NEAR(f->aircraft.state().position.h_m, h0, ft_to_m(300.0));
  EXPECT_LT(f->aircraft.state().position.h_m, ft_to_m(10500.0));  // not back to 11,000 ft
}

}  // namespace
}  // namespace tgf::server

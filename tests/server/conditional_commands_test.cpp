// ATALT, ATSPD, ATDIST (BlueSky's conditional commands, bluesky/traffic/conditional.py: the
// command runs once, when the value is crossed) through the real Simulation, and in a .scn.
#include <gtest/gtest.h>

#include <string>

#include "adm/navigation/geodesy.h"
#include "server/bluesky_dialect.h"
#include "server/command_parser.h"
#include "server/scenario.h"
#include "server/simulation.h"
#include "tests/server/simulation_support.h"

namespace tgf::server {
namespace {

using units::ft_to_m;
using units::m_to_ft;

using test::parsed;

class ConditionalCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    sim = test::fast_simulation(false);
  }
  Reply run(std::string_view line) { return sim->apply(parsed(line)); }
  const Flight* flight(const std::string& cs) const {
    return test::find_flight(*sim, cs);
  }
  std::unique_ptr<Simulation> sim;
};

// Climbing from 8,000 to FL150: the SPD runs when it passes 10,000 ft, not before, once.
TEST_F(ConditionalCommands, AtaltRunsTheCommandWhenTheAltitudeIsCrossed) {
  ASSERT_TRUE(run("CRE KL1 A320 52 4 90 8000 250").ok);
  ASSERT_TRUE(run("ALT KL1 FL150").ok);
  const Reply r = run("ATALT KL1 10000 KL1 SPD 300");  // BlueSky's aircraft-first command
  ASSERT_TRUE(r.ok) << r.message;
  const Flight* f = flight("KL1");
  ASSERT_EQ(f->conditions.size(), 1u);
  bool fired_below = false;
  double h_at_fire = -1;
  for (int i = 0; i < 3000 && h_at_fire < 0; ++i) {
    sim->tick();
    const bool fired = f->conditions.empty();
    if (fired && f->aircraft.state().position.h_m < ft_to_m(10000) - 1.0) fired_below = true;
    if (fired) h_at_fire = f->aircraft.state().position.h_m;
  }
  EXPECT_FALSE(fired_below);
  EXPECT_NEAR(m_to_ft(h_at_fire), 10000.0, 50.0);  // within a tick's climb
  EXPECT_NEAR(units::mps_to_kt(f->aircraft.targets().speed.cas_mps), 300.0, 1e-6);
}

// ATDIST: a DEL when 5 nm from a point ahead (flying east at ~290 kt TAS: ~4.8 nm/min).
TEST_F(ConditionalCommands, AtdistDeletesTheAircraftAtTheDistance) {
  ASSERT_TRUE(run("CRE KL2 A320 52 4 90 FL100 250").ok);
  ASSERT_TRUE(run("ATDIST KL2 52 4.5 5 DEL KL2").ok);  // 0.5 deg east: 18.5 nm
  for (int i = 0; i < 600; ++i) sim->tick();  // 60 s: 4.8 nm flown, 13.7 to go
  EXPECT_NE(flight("KL2"), nullptr);
  for (int i = 0; i < 1800 && flight("KL2"); ++i) sim->tick();
  EXPECT_EQ(flight("KL2"), nullptr);
  EXPECT_GT(sim->sim_time_s(), 150.0);  // 13.5 nm at 4.8 nm/min: ~170 s
  EXPECT_LT(sim->sim_time_s(), 190.0);
}

// ATWPT (BlueSky's AT acid wp DO/STACK cmd, route.py at): the command runs when the aircraft
// passes the waypoint of its route, not before; a waypoint not ahead on the route is refused.
TEST_F(ConditionalCommands, AtwptRunsTheCommandWhenTheWaypointIsPassed) {
  ASSERT_TRUE(run("CRE KL4 A320 52 4 90 FL100 250").ok);
  ASSERT_TRUE(run("DEFWPT CW1 52 4.3").ok);  // 11.1 nm east
  ASSERT_TRUE(run("DEFWPT CW2 52 4.8").ok);
  ASSERT_TRUE(run("ADDWPT KL4 CW1").ok);
  ASSERT_TRUE(run("ADDWPT KL4 CW2").ok);
  ASSERT_TRUE(run("LNAV KL4 ON").ok);
  EXPECT_EQ(run("ATWPT KL4 NOWHERE ALT KL4 FL80").code, ErrorCode::rejected);
  EXPECT_EQ(run("ATWPT KL4 CW1 FLY KL4 AWAY").code, ErrorCode::bad_arg);
  const Reply r = run("ATWPT KL4 CW1 ALT KL4 FL80");
  ASSERT_TRUE(r.ok) << r.message;
  const Flight* f = flight("KL4");
  ASSERT_EQ(f->conditions.size(), 1u);
  const nav::LatLon cw1{units::deg_to_rad(52.0), units::deg_to_rad(4.3)};
  double left_at_fire_m = -1;
  for (int i = 0; i < 6000 && left_at_fire_m < 0; ++i) {
    sim->tick();
    if (f->conditions.empty()) {
      const auto& p = f->aircraft.state().position;
      left_at_fire_m = nav::geodesic_inverse({p.lat_rad, p.lon_rad}, cw1).s_m;
    }
  }
  ASSERT_GE(left_at_fire_m, 0.0) << "never fired";
  EXPECT_LT(units::m_to_nm(left_at_fire_m), 3.0);  // at the waypoint (turn anticipation)
  EXPECT_NEAR(m_to_ft(f->aircraft.targets().h_m), 8000.0, 1.0);
}

// Review finding: the condition follows its waypoint, not a leg index. A new route that puts
// CW1 second still fires at CW1; one without CW1 drops the condition (as BlueSky's route.py
// drops the commands of deleted waypoints).
TEST_F(ConditionalCommands, AtwptFollowsItsWaypointThroughANewRoute) {
  ASSERT_TRUE(run("CRE KL5 A320 52 4 90 FL100 250").ok);
  ASSERT_TRUE(run("DEFWPT CW0 52 4.1").ok);
  ASSERT_TRUE(run("DEFWPT CW1 52 4.3").ok);
  ASSERT_TRUE(run("DEFWPT CW2 52 4.8").ok);
  ASSERT_TRUE(run("ROUTE KL5 CW1 CW2").ok);
  ASSERT_TRUE(run("ATWPT KL5 CW1 ALT KL5 FL80").ok);
  ASSERT_TRUE(run("ATWPT KL5 CW2 SPD KL5 220").ok);
  const Flight* f = flight("KL5");
  ASSERT_EQ(f->conditions.size(), 2u);
  ASSERT_TRUE(run("ROUTE KL5 CW0 CW1").ok);  // CW1 is now the second leg, CW2 gone
  sim->tick();
  ASSERT_EQ(f->conditions.size(), 1u) << "CW2's condition stays although its route is gone";
  EXPECT_EQ(f->conditions.front().waypoint, "CW1");
  const nav::LatLon cw0{units::deg_to_rad(52.0), units::deg_to_rad(4.1)};
  const nav::LatLon cw1{units::deg_to_rad(52.0), units::deg_to_rad(4.3)};
  double cw0_at_fire_m = -1, cw1_at_fire_m = -1;
  for (int i = 0; i < 6000 && cw1_at_fire_m < 0; ++i) {
    sim->tick();
    if (f->conditions.empty()) {
      const auto& p = f->aircraft.state().position;
      cw0_at_fire_m = nav::geodesic_inverse({p.lat_rad, p.lon_rad}, cw0).s_m;
      cw1_at_fire_m = nav::geodesic_inverse({p.lat_rad, p.lon_rad}, cw1).s_m;
    }
  }
  ASSERT_GE(cw1_at_fire_m, 0.0) << "never fired";
  EXPECT_LT(units::m_to_nm(cw1_at_fire_m), 3.0);  // at CW1, not when CW0 (the old index) passed
  EXPECT_GT(units::m_to_nm(cw0_at_fire_m), 5.0);
  EXPECT_NEAR(m_to_ft(f->aircraft.targets().h_m), 8000.0, 1.0);
}

// BlueSky's forms of it: DO or STACK; the aircraft put first when the command lacks it (the
// dialect writes its arguments comma-separated, as the parser reads them).
TEST(ConditionalCommandsDialect, AtDoAndStackAreAtwpt) {
  int n = 0;
  EXPECT_EQ(translate_bluesky("HX2 AT WPT10 STACK ALT 95", n).lines,
            std::vector<std::string>{"ATWPT HX2,WPT10,HX2,ALT,95"});
  EXPECT_EQ(translate_bluesky("KL204 AT NV DO KL204 VNAV ON", n).lines,
            std::vector<std::string>{"ATWPT KL204,NV,KL204,VNAV,ON"});
  EXPECT_EQ(translate_bluesky("AT KL204 NV STACK VNAV KL204 ON", n).lines,
            std::vector<std::string>{"ATWPT KL204,NV,VNAV,KL204,ON"});
}

// ATSPD on a deceleration; refusals change nothing; a condition leaves with its aircraft.
TEST_F(ConditionalCommands, AtspdAndRefusals) {
  ASSERT_TRUE(run("CRE KL3 A320 52 4 90 FL100 280").ok);
  EXPECT_EQ(run("ATSPD NOPE 250 ALT NOPE FL80").code, ErrorCode::unknown_callsign);
  EXPECT_EQ(run("ATSPD KL3 250 FLY KL3 AWAY").code, ErrorCode::bad_arg);
  EXPECT_EQ(run("ATSPD KL3 250 HELP").code, ErrorCode::not_allowed);
  EXPECT_TRUE(flight("KL3")->conditions.empty());
  ASSERT_TRUE(run("SPD KL3 230").ok);
  ASSERT_TRUE(run("ATSPD KL3 250 ALT KL3 FL80").ok);
  const Flight* f = flight("KL3");
  for (int i = 0; i < 3000 && !f->conditions.empty(); ++i) sim->tick();
  EXPECT_TRUE(f->conditions.empty());
  EXPECT_NEAR(m_to_ft(f->aircraft.targets().h_m), 8000.0, 1.0);
  ASSERT_TRUE(run("ATALT KL3 5000 DEL KL3").ok);
  ASSERT_TRUE(run("DEL KL3").ok);  // gone, and its condition with it
  for (int i = 0; i < 10; ++i) sim->tick();
}

TEST_F(ConditionalCommands, InAScnFile) {
  const Scenario s = load_scenario_file(TGF_SOURCE_DIR "/tests/data/bluesky_verbs/atalt.scn");
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  sim->load(s);
  const Flight* f = flight("KL204");
  ASSERT_NE(f, nullptr);
  for (int i = 0; i < 3000 && !f->conditions.empty(); ++i) sim->tick();
  ASSERT_TRUE(f->conditions.empty());
  EXPECT_NEAR(units::mps_to_kt(f->aircraft.targets().speed.cas_mps), 300.0, 1e-6);
}

TEST_F(ConditionalCommands, AtStackInAScnFile) {
  const Scenario s = load_scenario_file(TGF_SOURCE_DIR "/tests/data/bluesky_verbs/atwpt.scn");
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front();
  sim->load(s);
  const Flight* f = flight("KL206");
  ASSERT_NE(f, nullptr);
  ASSERT_EQ(f->conditions.size(), 1u);
  const nav::LatLon east1{units::deg_to_rad(40.30), units::deg_to_rad(-73.30)};
  double left_m = -1;
  for (int i = 0; i < 6000 && left_m < 0; ++i) {
    sim->tick();
    if (f->conditions.empty()) {
      const auto& p = f->aircraft.state().position;
      left_m = nav::geodesic_inverse({p.lat_rad, p.lon_rad}, east1).s_m;
    }
  }
  ASSERT_GE(left_m, 0.0) << "never fired";
  EXPECT_LT(units::m_to_nm(left_m), 3.0);
  EXPECT_NEAR(m_to_ft(f->aircraft.targets().h_m), 8000.0, 1.0);
}

}  // namespace
}  // namespace tgf::server

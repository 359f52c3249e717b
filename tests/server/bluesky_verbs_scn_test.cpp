// The traffic-changing BlueSky verbs in .scn files written for tgf (tests/data/bluesky_verbs/),
// loaded as tgf-server loads them (load_scenario_file) and flown by the real Simulation with the
// shipped nav data; each checks what the verb means in BlueSky (docs/bluesky.md).
#include <gtest/gtest.h>

#include <string>

#include "server/scenario.h"
#include "server/simulation.h"
#include "tests/server/flight_support.h"

namespace tgf::server {
namespace {

using units::m_to_ft;

class BlueSkyVerbsScn : public ::testing::Test {
 protected:
  void load(const std::string& file) {
    SimulationConfig c;
    c.as_fast_as_possible = true;
    c.threads = 1;
    c.dis_enabled = false;
    c.stats_interval_s = 0.0;
    c.navdata_dir = TGF_SOURCE_DIR "/config/navdata";
    sim = std::make_unique<Simulation>(c, test::shipped_fleet(), perf::GlobalParams{});
    scenario = load_scenario_file(TGF_SOURCE_DIR "/tests/data/bluesky_verbs/" + file);
    sim->load(scenario);
  }
  const Flight* flight(const std::string& cs) const {
    for (const auto& f : sim->flights())
      if (f->callsign == cs) return f.get();
    return nullptr;
  }
  void run_to(double t_s) {
    while (sim->sim_time_s() < t_s - 1e-9) sim->tick();
  }
  std::unique_ptr<Simulation> sim;
  Scenario scenario;
};

// DEST KJFK: flown to the airport, landed on 04L, gone at the end of the roll.
TEST_F(BlueSkyVerbsScn, DestFliesToTheAirportAndLands) {
  load("dest_airport.scn");
  EXPECT_TRUE(scenario.warnings.empty()) << scenario.warnings.front();
  const Flight* f = flight("DAL12");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->origin, "KEWR");
  EXPECT_EQ(f->destination, "KJFK");
  bool rolled_out = false;
  while (sim->sim_time_s() < 3600.0 && (f = flight("DAL12")) != nullptr) {
    rolled_out = rolled_out || f->aircraft.phase() == FlightPhase::rollout;
    sim->tick();
  }
  EXPECT_EQ(flight("DAL12"), nullptr) << "not landed within an hour";
  EXPECT_TRUE(rolled_out);
}

TEST_F(BlueSkyVerbsScn, LnavOffLeavesTheRouteVnavOffKeepsTheAltitude) {
  load("lnav_off.scn");
  run_to(300.0);
  const Flight* f = flight("NAV1");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->guidance.manager().mode(), guidance::GuidanceMode::heading_hold);
  EXPECT_NEAR(units::rad_to_deg(f->aircraft.state().psi_rad), 0.0, 2.0);  // true: a .scn
  EXPECT_NEAR(m_to_ft(f->aircraft.state().position.h_m), 8000.0, 100.0);  // not 5000 at EAST1
}

TEST_F(BlueSkyVerbsScn, AreaDeletesTheAircraftThatLeavesIt) {
  load("area.scn");
  run_to(15.0);
  EXPECT_NE(flight("OUT1"), nullptr);
  run_to(120.0);
  EXPECT_EQ(flight("OUT1"), nullptr);
  EXPECT_NE(flight("STAY"), nullptr);
}

TEST_F(BlueSkyVerbsScn, AreaNamingACircleShape) {
  load("area_circle.scn");
  run_to(30.0);
  EXPECT_NE(flight("CIR1"), nullptr);  // 2.4 nm out of 5
  run_to(120.0);
  EXPECT_EQ(flight("CIR1"), nullptr);
}

// PCALL: KL11 at 0 s descending from 30 s; KL22 (a B738) at 120 s, descending from 150 s.
TEST_F(BlueSkyVerbsScn, PcallCreatesTheTemplatesAircraftAtTheRightTimes) {
  load("pcall.scn");
  ASSERT_NE(flight("KL11"), nullptr);
  EXPECT_EQ(flight("KL22"), nullptr);
  run_to(29.0);
  EXPECT_NEAR(m_to_ft(flight("KL11")->aircraft.targets().h_m), 10000.0, 1.0);
  run_to(31.0);
  EXPECT_NEAR(m_to_ft(flight("KL11")->aircraft.targets().h_m), 8000.0, 1.0);
  run_to(119.0);
  EXPECT_EQ(flight("KL22"), nullptr);
  run_to(121.0);
  ASSERT_NE(flight("KL22"), nullptr);
  EXPECT_EQ(flight("KL22")->aircraft.model().type().code.substr(0, 4), "B738");
  run_to(151.0);
  EXPECT_NEAR(m_to_ft(flight("KL22")->aircraft.targets().h_m), 8000.0, 1.0);
}

TEST_F(BlueSkyVerbsScn, ScheduleAndDelay) {
  load("schedule_delay.scn");
  run_to(29.0);
  EXPECT_NE(flight("KL2"), nullptr);
  run_to(31.0);
  EXPECT_EQ(flight("KL2"), nullptr);  // DELAY 20 from 10 s
  run_to(59.0);
  EXPECT_NE(flight("KL1"), nullptr);
  run_to(61.0);
  EXPECT_EQ(flight("KL1"), nullptr);  // SCHEDULE 00:01:00
}

// IC at 10 s: OLD1 deleted, schedule_delay.scn's KL1 and KL2 from 10 s; LATE never created.
TEST_F(BlueSkyVerbsScn, IcResetsAndLoadsTheOtherScenario) {
  load("ic.scn");
  ASSERT_NE(flight("OLD1"), nullptr);
  run_to(11.0);
  EXPECT_EQ(flight("OLD1"), nullptr);
  EXPECT_NE(flight("KL1"), nullptr);
  EXPECT_NE(flight("KL2"), nullptr);
  run_to(45.0);
  EXPECT_EQ(flight("KL2"), nullptr);  // its DELAY 20 from 20 s
  EXPECT_EQ(flight("LATE"), nullptr);
  run_to(75.0);
  EXPECT_EQ(flight("KL1"), nullptr);  // SCHEDULE 00:01:00 is absolute: 60 s
}

}  // namespace
}  // namespace tgf::server

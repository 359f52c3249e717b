// The traffic-changing BlueSky verbs in .scn files written for tgf (tests/data/bluesky_verbs/),
// loaded as tgf-server loads them (load_scenario_file) and flown by the real Simulation with the
// shipped nav data; each checks what the verb means in BlueSky (docs/bluesky.md).
#include <gtest/gtest.h>

#include <string>

#include "server/scenario.h"
#include "server/simulation.h"
#include "tests/server/flight_support.h"
#include "adm/performance/fleet_loader.h"
#include "server/command_text.h"
#include "server/type_standins.h"

#include <fmt/format.h>
#include <cmath>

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

// The catalog tgf-server flies a .scn with: the fleet and config/type_standins.yaml (so that
// BlueSky's own type names such as SUPER fly the unknown-type stand-in).
std::shared_ptr<const perf::TypeCatalog> fleet_with_standins() {
  static const std::shared_ptr<const perf::TypeCatalog> fleet = [] {
    auto types = std::make_shared<perf::TypeCatalog>();
    for (auto& t : perf::load_fleet_directory(TGF_SOURCE_DIR "/config/aircraft"))
      types->add(std::move(t));
    apply_type_standins(*types, load_type_standins(TGF_SOURCE_DIR "/config/type_standins.yaml"));
    return types;
  }();
  return fleet;
}

double deg(double rad) { return units::rad_to_deg(rad); }

// SYN SUPER 4 (synthetic.py gensuper): after BlueSky's reset, four aircraft on the 0.5 deg
// circle round 0N 0E, each heading for the centre, at 20000 ft; AREA at SYN's time still runs,
// the CRE 30 s later is dropped with the rest of the script (BlueSky's reset clears its stack).
TEST_F(BlueSkyVerbsScn, SynSuperMakesTheCircularConflict) {
  SimulationConfig c;
  c.as_fast_as_possible = true;
  c.threads = 1;
  c.dis_enabled = false;
  c.stats_interval_s = 0.0;
  sim = std::make_unique<Simulation>(c, fleet_with_standins(), perf::GlobalParams{});
  scenario = load_scenario_file(TGF_SOURCE_DIR "/tests/data/bluesky_verbs/syn_super.scn");
  sim->load(scenario);
  EXPECT_EQ(flight("OLD1"), nullptr);
  ASSERT_EQ(sim->flights().size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const Flight* f = flight("SUP" + std::to_string(i));
    ASSERT_NE(f, nullptr) << i;
    const auto& p = f->aircraft.state().position;
    const double lat = deg(p.lat_rad), lon = deg(p.lon_rad);
    EXPECT_NEAR(std::hypot(lat, lon), 0.5, 1e-6) << i;
    // Heading for the centre: the bearing from the aircraft to 0N 0E (flat, 0.5 deg).
    const double to_centre = std::fmod(deg(std::atan2(-lon, -lat)) + 360.0, 360.0);
    const double hdg = deg(f->aircraft.state().psi_rad);
    EXPECT_NEAR(std::remainder(hdg - to_centre, 360.0), 0.0, 0.5) << i;
    EXPECT_NEAR(m_to_ft(p.h_m), 20000.0, 1.0) << i;
  }
  run_to(40.0);
  EXPECT_EQ(flight("LATE1"), nullptr);
}

// MCRE 5 A320: five aircraft inside BlueSky's reference area at the documented ranges; the
// same seed gives the same traffic, another seed other traffic.
TEST_F(BlueSkyVerbsScn, McreIsRandomInsideTheAreaAndSeeded) {
  const auto path = std::string(TGF_SOURCE_DIR "/tests/data/bluesky_verbs/mcre.scn");
  auto texts = [](const Scenario& s) {
    std::vector<std::string> out;
    for (const auto& e : s.entries) out.push_back(to_text(e.command));
    return out;
  };
  const Scenario a = load_scenario_file(path, false, 7), b = load_scenario_file(path, false, 7),
                 other = load_scenario_file(path, false, 8);
  EXPECT_EQ(texts(a), texts(b));
  EXPECT_NE(texts(a), texts(other));
  load("mcre.scn");
  ASSERT_EQ(sim->flights().size(), 5u);
  std::string letters;
  for (const auto& f : sim->flights()) {
    const auto& p = f->aircraft.state().position;
    EXPECT_LE(std::abs(deg(p.lat_rad)), 1.0);
    EXPECT_LE(std::abs(deg(p.lon_rad)), 1.0);
    EXPECT_GE(m_to_ft(p.h_m), 2000.0 - 1.0);
    EXPECT_LT(m_to_ft(p.h_m), 39000.0);
    ASSERT_EQ(f->callsign.size(), 7u);
    if (letters.empty()) letters = f->callsign.substr(0, 2);
    EXPECT_EQ(f->callsign.substr(0, 2), letters);  // one pair of letters per MCRE
  }
}

// A second CRE of a flying callsign creates nothing (BlueSky's "already exists"); the first
// keeps its place; the load goes on.
TEST_F(BlueSkyVerbsScn, DuplicateCreLeavesTheFirstAircraft) {
  load("duplicate.scn");
  ASSERT_EQ(sim->flights().size(), 1u);
  const Flight* f = flight("KL204");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->aircraft.model().type().code, "A320");
  EXPECT_NEAR(deg(f->aircraft.state().position.lat_rad), 52.0, 1e-9);
}

// SPD 0 (0 kt in BlueSky): the aircraft is held at the slowest speed it may select, not
// refused; the selected CAS is the aircraft's own minimum.
TEST_F(BlueSkyVerbsScn, SpdZeroFliesTheSlowestSpeed) {
  load("spd_zero.scn");
  run_to(11.0);
  const Flight* f = flight("KL204");
  ASSERT_NE(f, nullptr);
  const double cas = f->aircraft.targets().speed.cas_mps;
  EXPECT_LT(units::mps_to_kt(cas), 250.0);
  EXPECT_NEAR(cas, f->aircraft.min_command_cas_mps(), 0.5);
}

// FF 60 at 5 s: OP, the highest rate, and after 60 s the script's RTF 2 again.
TEST_F(BlueSkyVerbsScn, FastForwardForAWhile) {
  load("ff.scn");
  std::vector<std::string> rates;
  for (const auto& e : scenario.entries)
    if (std::holds_alternative<SetRate>(e.command) || std::holds_alternative<Resume>(e.command))
      rates.push_back(fmt::format("{:g} {}", e.time_s, to_text(e.command)));
  EXPECT_EQ(rates, (std::vector<std::string>{"0 RATE 2", "5 OP", "5 RATE 1000", "65 RATE 2"}));
}

// Review finding: without a RATE of the script's own, FF goes back to the server's pace
// (--speed 4 here), not to 1.
TEST(BlueSkyVerbsScnPace, FastForwardGoesBackToTheServersPace) {
  ScenarioOptions o;
  o.lenient = true;
  o.pace = 4.0;
  const ScenarioScript s = parse_scenario("00:00:05.00>FF 60\n", "ff_pace.scn", o);
  std::vector<std::string> rates;
  for (const auto& e : s.entries)
    if (std::holds_alternative<SetRate>(e.command))
      rates.push_back(fmt::format("{:g} {}", e.time_s, to_text(e.command)));
  EXPECT_EQ(rates, (std::vector<std::string>{"5 RATE 1000", "65 RATE 4"}));
}

// CRE at M0.80 at 40000 ft, below the B77W's minimum there: created at the nearest Mach.
TEST_F(BlueSkyVerbsScn, MachCreBelowTheMinimumIsCreatedAtTheNearestMach) {
  load("mach_high.scn");
  const Flight* f = flight("KL101");
  ASSERT_NE(f, nullptr);
  EXPECT_GT(f->aircraft.targets().speed.mach, 0.80);
  EXPECT_LT(f->aircraft.targets().speed.mach, 0.86);
}

// RESET at the top: the CRE of the same time runs (BlueSky had stacked it), the later ALT not.
TEST_F(BlueSkyVerbsScn, LinesAtTheTimeOfAResetStillRun) {
  load("reset_then_cre.scn");
  ASSERT_NE(flight("KL205"), nullptr);
  run_to(61.0);
  EXPECT_NEAR(m_to_ft(flight("KL205")->aircraft.targets().h_m), 15000.0, 1.0);
}

// AT sets the route's restrictions: EAST1 at 10000 ft, EAST2 at FL120 and 240 kt; CRUISESPD
// selects 230 kt.
TEST_F(BlueSkyVerbsScn, AtSetsRouteRestrictionsCruisespdTheSpeed) {
  load("at_cruisespd.scn");
  const Flight* f = flight("NAV1");
  ASSERT_NE(f, nullptr);
  const auto& route = f->guidance.manager().route();
  ASSERT_EQ(route.size(), 2u);
  const auto& c1 = route[0].fix.constraints;
  const auto& c2 = route[1].fix.constraints;
  EXPECT_EQ(c1.altitude, guidance::AltitudeConstraint::at);
  EXPECT_NEAR(m_to_ft(c1.alt_m), 10000.0, 1e-6);
  EXPECT_EQ(c2.altitude, guidance::AltitudeConstraint::at);
  EXPECT_NEAR(m_to_ft(c2.alt_m), 12000.0, 1e-6);
  ASSERT_TRUE(c2.cas_max_mps.has_value());
  EXPECT_NEAR(units::mps_to_kt(*c2.cas_max_mps), 240.0, 1e-6);
  EXPECT_NEAR(units::mps_to_kt(f->aircraft.targets().speed.cas_mps), 230.0, 1e-6);
}

}  // namespace
}  // namespace tgf::server

// Departures on the simulation's parts (no Simulation): CRE on a runway of the shipped nav data,
// TAKEOFF, the heading or route given while parked and flown from 400 ft, the configuration
// minimum speeds of CRE/SPD, and the outputs (POS, trace row, DIS frame) of the phases.
// Runway data: config/navdata/new_york.yaml (KJFK 22R threshold 40.65035N 73.76306W, 13 ft,
// true course 211.1 deg). Aircraft behaviour itself is tests/adm/takeoff_test.cpp's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "adm/navigation/nav_database.h"
#include "core/units.h"
#include "server/command_parser.h"
#include "server/command_spec.h"
#include "server/dis_output.h"
#include "server/trace_writer.h"
#include "tests/server/command_context_support.h"

namespace tgf::server {
namespace {
using namespace units;

struct Departure : ::testing::Test {
  void SetUp() override {
    p.airspace.navdb = nav::load_navdata_directory(TGF_SOURCE_DIR "/config/navdata");
    p.airspace.headings_magnetic = false;  // the headings below are true (runway 22R: 211.1)
  }
  Flight& flight(const std::string& cs) {
    Flight* f = p.traffic.find(cs);
    EXPECT_NE(f, nullptr);
    return *f;
  }
  /// Steps every flight as the simulation's tick does (guidance, step, engage), for `s` seconds.
  void fly(double s) {
    const auto& env = p.airspace.env;
    for (int i = 0; i < static_cast<int>(std::lround(s / 0.1)); ++i) {
      for (std::size_t k = 0; k < p.traffic.size(); ++k) {
        Flight& f = p.traffic[k];
        f.guidance.update(f.aircraft, env);
        ASSERT_EQ(f.aircraft.step(env), dynamics::StepStatus::ok);
        f.engage_after_takeoff();
      }
    }
  }
  /// Flies until the flight is airborne (400 ft above the runway), at most `limit_s`.
  void fly_until_airborne(Flight& f, double limit_s = 200.0) {
    for (double t = 0; t < limit_s && f.aircraft.phase() != FlightPhase::airborne; t += 0.1)
      fly(0.1);
    ASSERT_EQ(f.aircraft.phase(), FlightPhase::airborne);
  }
  test::ContextParts p;
};

TEST_F(Departure, CreateOnARunwayParksAtTheThresholdOnTheCourseAtTheElevation) {
  const Reply r = p.run("CRE DAL12 B738 KJFK/22R");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.data.at("runway"), "KJFK/22R");
  EXPECT_EQ(r.data.at("entity"), 1);
  const Aircraft& ac = flight("DAL12").aircraft;
  EXPECT_EQ(ac.phase(), FlightPhase::parked);
  EXPECT_TRUE(ac.on_ground());
  EXPECT_NEAR(rad_to_deg(ac.state().position.lat_rad), 40.65035, 1e-9);
  EXPECT_NEAR(rad_to_deg(ac.state().position.lon_rad), -73.76306, 1e-9);
  EXPECT_NEAR(m_to_ft(ac.state().position.h_m), 13.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(ac.state().psi_rad), 211.1, 1e-9);
  EXPECT_EQ(ac.state().tas_mps, 0.0);
  EXPECT_EQ(ac.config(), perf::Config::takeoff);
  EXPECT_TRUE(ac.gear_down());
  // Parked aircraft do not move.
  fly(10.0);
  EXPECT_EQ(ac.state().tas_mps, 0.0);
  EXPECT_NEAR(rad_to_deg(ac.state().position.lat_rad), 40.65035, 1e-9);
}

TEST_F(Departure, UnknownAirportOrRunwayIsAClearErrorThatCreatesNothing) {
  const Reply airport = p.run("CRE DAL12 B738 KXXX/22R");
  EXPECT_EQ(airport.code, ErrorCode::unknown_waypoint);
  EXPECT_NE(airport.message.find("no airport KXXX"), std::string::npos) << airport.message;
  const Reply runway = p.run("CRE DAL12 B738 KJFK/09");
  EXPECT_EQ(runway.code, ErrorCode::unknown_waypoint);
  EXPECT_NE(runway.message.find("KJFK has no runway 09"), std::string::npos) << runway.message;
  EXPECT_NE(runway.message.find("22R"), std::string::npos) << "lists the runways it has";
  const Reply bare = p.run("CRE DAL12 B738 KJFK");
  EXPECT_EQ(bare.code, ErrorCode::unknown_waypoint);
  EXPECT_EQ(p.run("CRE DAL12 NOSUCH KJFK/22R").code, ErrorCode::unknown_type);
  EXPECT_EQ(p.traffic.size(), 0u);
  ASSERT_TRUE(p.run("CRE DAL12 B738 KJFK/22R").ok);
  EXPECT_EQ(p.run("CRE DAL12 A320 KJFK/04L").code, ErrorCode::duplicate);
  EXPECT_EQ(p.traffic.size(), 1u);
}

TEST_F(Departure, TakeoffOfAnAirborneOrRollingAircraftIsRefusedAndChangesNothing) {
  ASSERT_TRUE(p.run("CRE KLM123 A320 40.5 -73.5 90 FL240 280").ok);
  const Aircraft& air = flight("KLM123").aircraft;
  const double h_sel = air.targets().h_m;
  const Reply r = p.run("TAKEOFF KLM123");
  EXPECT_EQ(r.code, ErrorCode::rejected);
  EXPECT_NE(r.message.find("not parked on a runway (phase airborne)"), std::string::npos)
      << r.message;
  EXPECT_EQ(air.phase(), FlightPhase::airborne);
  EXPECT_EQ(air.targets().h_m, h_sel);
  EXPECT_EQ(p.run("CTO NOSUCH").code, ErrorCode::unknown_callsign);

  ASSERT_TRUE(p.run("CRE DAL12 B738 KJFK/22R").ok);
  const Aircraft& ac = flight("DAL12").aircraft;
  // A cleared altitude the type cannot reach is refused before the clearance.
  EXPECT_EQ(p.run("TAKEOFF DAL12 FL500").code, ErrorCode::rejected);
  EXPECT_EQ(ac.phase(), FlightPhase::parked);
  // Not above 400 ft over the runway: the adm's check, answered REJECTED.
  EXPECT_EQ(p.run("TAKEOFF DAL12 300").code, ErrorCode::rejected);
  EXPECT_EQ(ac.phase(), FlightPhase::parked);
  const Reply ok = p.run("CTO DAL12");
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_NE(ok.message.find("runway KJFK/22R, climb to the altitude cleared before (ALT), else "
                            "6013 ft"),
            std::string::npos)
      << ok.message;
  EXPECT_EQ(ac.phase(), FlightPhase::takeoff_roll);
  fly(5.0);
  const Reply twice = p.run("TAKEOFF DAL12");
  EXPECT_EQ(twice.code, ErrorCode::rejected);
  EXPECT_NE(twice.message.find("phase takeoff_roll"), std::string::npos) << twice.message;
}

TEST_F(Departure, TakeoffClimbsToTheClearedAltitudeOnTheRunwayCourse) {
  ASSERT_TRUE(p.run("CRE DAL12 B738 KJFK/22R").ok);
  ASSERT_TRUE(p.run("TAKEOFF DAL12 5000").ok);
  Flight& f = flight("DAL12");
  fly_until_airborne(f);
  EXPECT_FALSE(f.aircraft.gear_down());
  EXPECT_NEAR(rad_to_deg(f.aircraft.state().psi_rad), 211.1, 0.5);
  EXPECT_NEAR(m_to_ft(f.aircraft.targets().h_m), 5000.0, 1e-6);
  fly(400.0);
  EXPECT_NEAR(m_to_ft(f.aircraft.state().position.h_m), 5000.0, 100.0);
  EXPECT_EQ(f.aircraft.config(), perf::Config::clean);
  EXPECT_NEAR(rad_to_deg(f.aircraft.state().psi_rad), 211.1, 1.0);  // no heading: runway course
}

// ALT while parked is the cleared altitude of a later TAKEOFF without one (the scenario's
// cleared_alt of a runway aircraft).
TEST_F(Departure, AnAltitudeGivenWhileParkedIsTheClearedAltitude) {
  ASSERT_TRUE(p.run("CRE DAL12 B738 KJFK/22R").ok);
  ASSERT_TRUE(p.run("ALT DAL12 9000").ok);
  ASSERT_TRUE(p.run("TAKEOFF DAL12").ok);
  Flight& f = flight("DAL12");
  fly_until_airborne(f);
  EXPECT_NEAR(m_to_ft(f.aircraft.targets().h_m), 9000.0, 1e-6);
}

TEST_F(Departure, AHeadingGivenWhileParkedIsFlownFrom400Ft) {
  ASSERT_TRUE(p.run("CRE DAL12 B738 KJFK/22R").ok);
  const Reply hdg = p.run("HDG DAL12 270");
  ASSERT_TRUE(hdg.ok) << hdg.message;
  EXPECT_NE(hdg.message.find("after take-off"), std::string::npos) << hdg.message;
  ASSERT_TRUE(p.run("TAKEOFF DAL12").ok);
  Flight& f = flight("DAL12");
  // The initial climb holds the runway course.
  for (double t = 0; t < 200 && f.aircraft.phase() != FlightPhase::airborne; t += 0.1) {
    fly(0.1);
    ASSERT_NEAR(rad_to_deg(f.aircraft.state().psi_rad), 211.1, 0.5);
  }
  ASSERT_EQ(f.aircraft.phase(), FlightPhase::airborne);
  fly(0.1);
  EXPECT_NEAR(rad_to_deg(f.aircraft.targets().lateral.psi_d_rad), 270.0, 1e-9);
  fly(90.0);
  EXPECT_NEAR(rad_to_deg(f.aircraft.state().psi_rad), 270.0, 1.0);
}

TEST_F(Departure, ARouteGivenWhileParkedIsFlownFrom400Ft) {
  ASSERT_TRUE(p.run("CRE DAL12 B738 KJFK/22R").ok);
  ASSERT_TRUE(p.run("HDG DAL12 090").ok);  // replaced by the route below
  ASSERT_TRUE(p.run("ROUTE DAL12 COL").ok);  // Colts Neck VOR, south-west of KJFK
  ASSERT_TRUE(p.run("TAKEOFF DAL12").ok);
  Flight& f = flight("DAL12");
  fly_until_airborne(f);
  fly(120.0);
  const auto g = f.guidance.manager().status();
  EXPECT_EQ(g.mode, guidance::GuidanceMode::route_following);
  // Flying towards COL (40.31192N 74.15969W): bearing from the present position.
  const auto& x = f.aircraft.state().position;
  const double dn = deg_to_rad(40.31192) - x.lat_rad;
  const double de = (deg_to_rad(-74.15969) - x.lon_rad) * std::cos(x.lat_rad);
  const double brg = rad_to_deg(std::atan2(de, dn)) + 360.0;
  EXPECT_NEAR(rad_to_deg(f.aircraft.state().psi_rad), brg, 5.0);
}

// Seed 10.1: the minimum speed of a command is that of the configuration the aircraft may
// select. A320 at 3,000 ft and 180 kt: legal (flaps); the clean minimum is about 190 kt.
TEST_F(Departure, CreateAndSpeedUseTheSelectableConfigurationMinimum) {
  const Reply slow = p.run("CRE KLM1 A320 40.5 -73.5 90 3000 180");
  ASSERT_TRUE(slow.ok) << slow.message;
  const Reply spd = p.run("SPD KLM1 160");
  EXPECT_TRUE(spd.ok) << spd.message;
  const Reply too_slow = p.run("SPD KLM1 100");
  EXPECT_EQ(too_slow.code, ErrorCode::rejected);
  EXPECT_NE(too_slow.message.find("below V_min,LD"), std::string::npos) << too_slow.message;
  const Reply cre = p.run("CRE KLM2 A320 40.5 -73.5 90 3000 100");
  EXPECT_EQ(cre.code, ErrorCode::rejected);
  EXPECT_NE(cre.message.find("landing-configuration minimum speed"), std::string::npos)
      << cre.message;
  EXPECT_EQ(p.traffic.size(), 1u);
}

TEST_F(Departure, PositionReportsPhaseConfigurationAndGear) {
  ASSERT_TRUE(p.run("CRE DAL12 B738 KJFK/22R").ok);
  const Reply parked = p.run("POS DAL12");
  ASSERT_TRUE(parked.ok);
  EXPECT_NE(parked.message.find("phase parked config TO gear down"), std::string::npos)
      << parked.message;
  EXPECT_EQ(parked.data.at("phase"), "parked");
  EXPECT_EQ(parked.data.at("config"), "TO");
  EXPECT_EQ(parked.data.at("gear"), "down");
  EXPECT_EQ(parked.data.at("on_ground"), true);
  ASSERT_TRUE(p.run("TAKEOFF DAL12").ok);
  fly_until_airborne(flight("DAL12"));
  fly(600.0);
  const Reply clean = p.run("POS DAL12");
  EXPECT_NE(clean.message.find("phase airborne config CR gear up"), std::string::npos)
      << clean.message;
  EXPECT_EQ(clean.data.at("on_ground"), false);
}

TEST_F(Departure, TraceAppendsGearOnGroundAndPhase) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "tgf_takeoff_trace_test.csv").string();
  ASSERT_TRUE(p.run("CRE DAL12 B738 KJFK/22R").ok);
  {
    TraceWriter w(path);
    w.write(0.0, flight("DAL12"), p.airspace.env);
    ASSERT_TRUE(p.run("TAKEOFF DAL12").ok);
    fly(10.0);
    w.write(10.0, flight("DAL12"), p.airspace.env);
  }
  std::ifstream in(path);
  std::string header, parked, rolling;
  std::getline(in, header);
  std::getline(in, parked);
  std::getline(in, rolling);
  std::filesystem::remove(path);
  // The existing columns keep their order; the three new ones follow region.
  EXPECT_NE(header.find(",cl,config,region,gear,on_ground,phase"), std::string::npos) << header;
  // speed_brakes (approach energy management) follows phase: 0 on the runway.
  EXPECT_TRUE(parked.ends_with(",TO,none,down,1,parked,0")) << parked;
  EXPECT_TRUE(rolling.ends_with(",TO,12 take-off ground run,down,1,takeoff_roll,0")) << rolling;
}

TEST_F(Departure, DisFrameShowsGearAndWeightOnWheelsOnTheRunwayThenNeither) {
  ASSERT_TRUE(p.run("CRE DAL12 B738 KJFK/22R").ok);
  Flight& f = flight("DAL12");
  const dis::EntityFrame parked = frame_of(f, p.airspace.env, {});
  EXPECT_TRUE(parked.appearance.landing_gear_extended);
  EXPECT_TRUE(parked.appearance.weight_on_wheels);
  EXPECT_NEAR(parked.position.h_m, ft_to_m(13.0), 1e-9);  // wheels on the runway
  EXPECT_NEAR(parked.attitude.pitch_rad, 0.0, 1e-12);     // level on its wheels
  EXPECT_NEAR(parked.pressure_alt_m, ft_to_m(13.0), 1e-9);
  // On a hot day the wheels still sit on the runway (its elevation is the altimeter datum).
  const dynamics::Environment hot{nullptr, 20.0};
  EXPECT_NEAR(frame_of(f, hot, {}).position.h_m, ft_to_m(13.0), 1e-9);
  ASSERT_TRUE(p.run("TAKEOFF DAL12").ok);
  fly_until_airborne(f);
  fly(1.0);
  const dis::EntityFrame air = frame_of(f, p.airspace.env, {});
  EXPECT_FALSE(air.appearance.landing_gear_extended);
  EXPECT_FALSE(air.appearance.weight_on_wheels);
  EXPECT_GT(air.position.h_m, ft_to_m(400.0));
  EXPECT_GT(air.attitude.pitch_rad, 0.0);
}

// BADA GPF bank limits (15/25 deg take-off and landing, 30/45 deg others; BADA 3 user manual
// 5.3): the take-off/landing ones below H_max,TO = 400 ft above the runway, the others above.
TEST_F(Departure, TakeoffLandingBankLimitsApplyBelow400FtOverTheRunway) {
  ASSERT_TRUE(p.run("CRE LOW1 C172 40.5 -73.5 90 300 100").ok);
  ASSERT_TRUE(p.run("CRE HIGH1 C172 40.6 -73.5 90 1500 100").ok);
  ASSERT_TRUE(p.run("HDG LOW1 180").ok);
  ASSERT_TRUE(p.run("HDG HIGH1 180").ok);
  double low_max = 0, high_max = 0;
  for (int i = 0; i < 150; ++i) {
    fly(0.1);
    low_max = std::max(low_max, std::abs(flight("LOW1").aircraft.state().phi_rad));
    high_max = std::max(high_max, std::abs(flight("HIGH1").aircraft.state().phi_rad));
  }
  EXPECT_NEAR(rad_to_deg(low_max), 15.0, 1.0);
  EXPECT_NEAR(rad_to_deg(high_max), 30.0, 1.0);
}

TEST(DepartureParsing, CreHasAPositionFormAndARunwayForm) {
  const auto rwy = parse_command("CRE DAL12 B738 KJFK/22R");
  ASSERT_TRUE(std::holds_alternative<Command>(rwy));
  const auto* c = std::get_if<CreateOnRunway>(&std::get<Command>(rwy));
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->runway, "KJFK/22R");
  EXPECT_TRUE(std::holds_alternative<CreateAircraft>(
      std::get<Command>(parse_command("CREATE KLM1 A320 52.3 4.76 90 FL240 280"))));
  // BlueSky's aircraft-first order finds the runway form too.
  EXPECT_TRUE(std::holds_alternative<CreateOnRunway>(
      std::get<Command>(parse_command("DAL12 CRE B738 KJFK/22R"))));
  // Neither form: the count error names the first form's usage.
  const auto bad = parse_command("CRE DAL12 B738");
  ASSERT_TRUE(std::holds_alternative<ParseError>(bad));
  EXPECT_EQ(std::get<ParseError>(bad).code, ErrorCode::arg_count);
  const auto tko = parse_command("CTO DAL12 FL080");
  ASSERT_TRUE(std::holds_alternative<Command>(tko));
  EXPECT_NEAR(m_to_ft(*std::get<TakeOff>(std::get<Command>(tko)).alt_m), 8000.0, 1e-6);
  const Reply help = help_reply("CRE");
  EXPECT_NE(help.message.find("CRE callsign type airport/rwy"), std::string::npos)
      << help.message;
}

}  // namespace
}  // namespace tgf::server

// ILS and GOAROUND through the real Simulation with the shipped nav data (config/navdata,
// KJFK/04L: threshold 40.62200 N 73.78560 W, 12 ft, course 31.1 deg true, 12,079 ft; KJFK/13R
// has no ILS, as at the real airport): refusals that change nothing, a full arrival in fast time
// that leaves the traffic at the end of its roll (as DEL does), and a go-around.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "server/command_parser.h"
#include "server/simulation.h"
#include "tests/server/simulation_support.h"

namespace tgf::server {
namespace {

using units::ft_to_m;
using units::m_to_ft;

using test::parsed;

class IlsCommands : public ::testing::Test {
 protected:
  void SetUp() override {
    sim = test::fast_simulation(true);
    // 12 nm out on the KJFK/04L final, 1 nm right of it, on a 30 deg intercept, 2,500 ft.
    const Reply cre = run("CRE ARR1 A320 40.4421 -73.9029 001 2500 210");
    ASSERT_TRUE(cre.ok) << cre.message;
  }
  Reply run(std::string_view line) { return sim->apply(parsed(line)); }
  const Flight* flight(const std::string& cs) const {
    return test::find_flight(*sim, cs);
  }
  std::unique_ptr<Simulation> sim;
};

TEST_F(IlsCommands, RefusalsChangeNothing) {
  EXPECT_EQ(run("ILS ARR1 KJFK/13R").code, ErrorCode::rejected);  // ils: false in the nav data
  EXPECT_EQ(run("ILS ARR1 KJFK/99X").code, ErrorCode::unknown_waypoint);
  EXPECT_EQ(run("ILS ARR1 KXXX/04L").code, ErrorCode::unknown_waypoint);
  EXPECT_EQ(run("ILS NOPE KJFK/04L").code, ErrorCode::unknown_callsign);
  EXPECT_EQ(run("GOAROUND ARR1").code, ErrorCode::rejected);  // not on an approach
  EXPECT_EQ(run("GOAROUND NOPE").code, ErrorCode::unknown_callsign);
  const Flight* f = flight("ARR1");
  ASSERT_NE(f, nullptr);
  EXPECT_FALSE(f->aircraft.ils_armed());
  EXPECT_FALSE(f->guidance.localizer().has_value());
  EXPECT_EQ(f->aircraft.phase(), FlightPhase::airborne);
  const Reply ok = run("ILS ARR1 KJFK/04L");
  ASSERT_TRUE(ok.ok) << ok.message;
  EXPECT_TRUE(f->aircraft.ils_armed());
  EXPECT_NEAR(units::rad_to_deg(f->aircraft.ils_runway().gs_angle_rad), 3.0, 1e-9);
  EXPECT_NEAR(m_to_ft(f->aircraft.ils_runway().tch_m), 50.0, 1e-9);
  EXPECT_EQ(run("GOAROUND ARR1 100").code, ErrorCode::rejected);  // below 400 ft over the runway
  EXPECT_TRUE(f->aircraft.ils_armed());
}

// The arrival lands and leaves the traffic: LIST no longer shows it, POS does not know it.
TEST_F(IlsCommands, AnArrivalLandsAndIsRemovedAtTheEndOfItsRoll) {
  ASSERT_TRUE(run("ILS ARR1 KJFK/04L").ok);
  bool landed = false;
  double past = 0;
  for (int i = 0; i < 4000 && sim->aircraft_count() > 0; ++i) {
    if (const Flight* f = flight("ARR1")) {
      landed = landed || f->aircraft.phase() == FlightPhase::rollout;
      past = f->aircraft.distance_past_threshold_m();
    }
    sim->tick();
  }
  EXPECT_TRUE(landed);
  EXPECT_EQ(sim->aircraft_count(), 0u);
  EXPECT_EQ(run("POS ARR1").code, ErrorCode::unknown_callsign);
  const Reply list = run("LIST");
  EXPECT_EQ(list.message.find("ARR1"), std::string::npos) << list.message;
  // Removed on the runway: past the threshold, short of its far end (12,079 ft).
  EXPECT_GT(past, 0.0);
  EXPECT_LT(past, ft_to_m(12079));
}

TEST_F(IlsCommands, GoAroundOnTheGlideSlopeClimbsToTheMissedApproachAltitude) {
  ASSERT_TRUE(run("ILS ARR1 KJFK/04L").ok);
  const Flight* f = flight("ARR1");
  ASSERT_NE(f, nullptr);
  for (int i = 0; i < 4000; ++i) {
    sim->tick();
    if (f->aircraft.phase() == FlightPhase::approach &&
        f->aircraft.state().position.h_m < ft_to_m(800))
      break;
  }
  ASSERT_EQ(f->aircraft.phase(), FlightPhase::approach);
  const Reply r = run("GOAROUND ARR1");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NE(r.message.find("to 3012 ft"), std::string::npos) << r.message;  // 12 ft + 3,000 ft
  for (int i = 0; i < 1200; ++i) sim->tick();  // 10 min
  EXPECT_EQ(f->aircraft.phase(), FlightPhase::airborne);
  EXPECT_NEAR(m_to_ft(f->aircraft.state().position.h_m), 3012.0, 100.0);
  EXPECT_EQ(f->aircraft.config(), perf::Config::clean);
  EXPECT_FALSE(f->aircraft.gear_down());
  EXPECT_NEAR(units::rad_to_deg(f->aircraft.state().psi_rad), 31.1, 2.0);
  EXPECT_EQ(sim->aircraft_count(), 1u);
}

// An altitude command on the glide slope aborts the landing too (seed 5.2.3).
TEST_F(IlsCommands, AnAltitudeOnTheGlideSlopeGoesAround) {
  ASSERT_TRUE(run("ILS ARR1 KJFK/04L").ok);
  const Flight* f = flight("ARR1");
  ASSERT_NE(f, nullptr);
  for (int i = 0; i < 4000 && f->aircraft.phase() != FlightPhase::approach; ++i) sim->tick();
  ASSERT_EQ(f->aircraft.phase(), FlightPhase::approach);
  const Reply r = run("ALT ARR1 4000");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NE(r.message.find("going around"), std::string::npos) << r.message;
  EXPECT_EQ(f->aircraft.phase(), FlightPhase::airborne);
  EXPECT_NEAR(m_to_ft(f->aircraft.targets().h_m), 4000.0, 1e-6);
}

// HDG on the glide slope is a vector-off (issue 10): the reply says the approach is
// cancelled, the localizer leaves the guidance, the aircraft levels and flies the heading (the
// shipped nav data give KJFK a variation, so 120 magnetic is about 107 true).
TEST_F(IlsCommands, AHeadingOnTheGlideSlopeBreaksOffLocalizerAndGlideSlope) {
  ASSERT_TRUE(run("ILS ARR1 KJFK/04L").ok);
  const Flight* f = flight("ARR1");
  ASSERT_NE(f, nullptr);
  for (int i = 0; i < 4000; ++i) {
    sim->tick();
    if (f->aircraft.phase() == FlightPhase::approach &&
        f->aircraft.state().position.h_m < ft_to_m(1500))
      break;
  }
  ASSERT_EQ(f->aircraft.phase(), FlightPhase::approach);
  const double h0 = f->aircraft.state().position.h_m;
  const Reply r = run("HDG ARR1 120");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NE(r.message.find("ILS approach cancelled, maintaining"), std::string::npos) << r.message;
  EXPECT_EQ(f->aircraft.phase(), FlightPhase::airborne);
  EXPECT_FALSE(f->aircraft.ils_armed());
  EXPECT_FALSE(f->guidance.localizer().has_value());
  const double psi = f->aircraft.targets().lateral.psi_d_rad;
  for (int i = 0; i < 1800; ++i) {  // 3 min at 0.1 s
    sim->tick();
    EXPECT_EQ(f->aircraft.phase(), FlightPhase::airborne);
  }
  EXPECT_NEAR(m_to_ft(f->aircraft.state().position.h_m), m_to_ft(h0), 100.0);
  EXPECT_NEAR(units::rad_to_deg(units::wrap_pi(f->aircraft.state().psi_rad - psi)), 0.0, 2.0);
  EXPECT_EQ(f->guidance.manager().status().mode, guidance::GuidanceMode::heading_hold);
  EXPECT_EQ(sim->aircraft_count(), 1u);  // no landing
}

}  // namespace
}  // namespace tgf::server

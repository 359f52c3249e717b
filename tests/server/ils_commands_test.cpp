// ILS and GOAROUND through the real Simulation with the shipped nav data (config/navdata,
// KJFK/04L: threshold 40.62200 N 73.78560 W, 12 ft, course 31.1 deg true, 12,079 ft; KJFK/13R
// has no ILS, as at the real airport): refusals that change nothing, a full arrival in fast time
// that leaves the traffic at the end of its roll (as DEL does), and a go-around.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "adm/atmosphere.h"
#include "adm/control/speed_schedule.h"
#include "adm/navigation/geodesy.h"
#include "server/command_parser.h"
#include "server/simulation.h"
#include "tests/server/simulation_support.h"

namespace tgf::server {
namespace {

using units::ft_to_m;
using units::m_to_ft;

using test::parsed;

// Glide-slope capture after the prepare-for-approach descent (seed 10.2): at most this far from
// the slope, and this close to the approach speed schedule (Tables 5.2/5.3).
constexpr double kCaptureDeviationFt = 60.0;
constexpr double kCaptureSpeedKt = 2.0;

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

// Cleared for the ILS while following a route (seed 10.7): the route is kept and ends on the
// localizer, the aircraft flies its fixes to the final (W1, then F1 on the centre line 12 nm
// out), and the energy management's distance to go is the route's, not Figure 10.5's vectored
// estimate. Geometry (GeographicLib-checked geodesy): the aircraft 15 nm before W1 on course
// 031.1, W1 8 nm right of F1 (seen inbound), so two 90 deg fly-by turns, each r_t (pi/2 - 2)
// = -0.43 r_t shorter (r_t at 250 kt, 30 deg bank: about 1.6 nm). The straight-line distance
// to the threshold is about 28 nm, the legs 15 + 8 + 12 = 35 nm.
TEST_F(IlsCommands, OnARouteTheIlsKeepsTheRouteAndCountsTheDistanceAlongIt) {
  const nav::LatLon thr{units::deg_to_rad(40.62200), units::deg_to_rad(-73.78560)};
  const double course = units::deg_to_rad(31.1);
  const nav::LatLon f1 = nav::geodesic_direct(thr, course + std::numbers::pi, units::nm_to_m(12));
  const nav::LatLon w1 = nav::geodesic_direct(f1, course + 0.5 * std::numbers::pi, units::nm_to_m(8));
  const nav::LatLon p0 = nav::geodesic_direct(w1, course + std::numbers::pi, units::nm_to_m(15));
  auto deg = [](double r) { return std::to_string(units::rad_to_deg(r)); };
  ASSERT_TRUE(run("DEFWPT W1 " + deg(w1.lat_rad) + " " + deg(w1.lon_rad)).ok);
  ASSERT_TRUE(run("DEFWPT F1 " + deg(f1.lat_rad) + " " + deg(f1.lon_rad)).ok);
  // 031.1 true is about 044 magnetic at KJFK (the shipped variation, about 13 W).
  ASSERT_TRUE(run("CRE ARR2 A320 " + deg(p0.lat_rad) + " " + deg(p0.lon_rad) + " 044 6000 250").ok);
  ASSERT_TRUE(run("ROUTE ARR2 W1 F1").ok);
  ASSERT_TRUE(run("DIRECT ARR2 W1").ok);  // from the first fix (not the capture of W1-F1)
  for (int i = 0; i < 10; ++i) sim->tick();
  const Reply r = run("ILS ARR2 KJFK/04L");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NE(r.message.find("via the route"), std::string::npos) << r.message;
  const Flight* f = flight("ARR2");
  ASSERT_NE(f, nullptr);
  EXPECT_TRUE(f->aircraft.ils_armed());
  const auto& m = f->guidance.manager();
  ASSERT_EQ(m.route().size(), 3u);  // W1, F1, the localizer CF to the threshold
  EXPECT_EQ(m.route()[2].fix.id, "KJFK/04L");
  EXPECT_EQ(m.route()[2].type, guidance::LegType::CF);
  EXPECT_EQ(m.mode(), guidance::GuidanceMode::route_following);
  sim->tick();
  const double x_nm = units::m_to_nm(f->aircraft.approach_guidance().distance_remaining_m());
  const nav::LatLon now{f->aircraft.state().position.lat_rad, f->aircraft.state().position.lon_rad};
  const double legs_nm = units::m_to_nm(nav::geodesic_inverse(now, w1).s_m) + 8.0 + 12.0;
  EXPECT_LT(x_nm, legs_nm);                      // the fly-by turns shorten it
  EXPECT_GT(x_nm, legs_nm - 2 * 0.43 * 2.0);     // by at most two 90 deg savings at r_t <= 2 nm
  EXPECT_GT(x_nm, 31.0) << "not the vectored estimate";
  // It flies the route: over W1 and F1, then the localizer, the glide slope, and lands.
  double w1_nm = 1e9, f1_nm = 1e9;
  bool captured_on_loc = false, landed = false;
  for (int i = 0; i < 12000 && sim->aircraft_count() > 1; ++i) {
    sim->tick();
    const Flight* g = flight("ARR2");
    if (!g) break;
    const nav::LatLon p{g->aircraft.state().position.lat_rad, g->aircraft.state().position.lon_rad};
    w1_nm = std::min(w1_nm, units::m_to_nm(nav::geodesic_inverse(p, w1).s_m));
    f1_nm = std::min(f1_nm, units::m_to_nm(nav::geodesic_inverse(p, f1).s_m));
    if (g->aircraft.phase() == FlightPhase::approach && !captured_on_loc)
      captured_on_loc = g->guidance.manager().status().leg == 2;
    landed = landed || g->aircraft.phase() == FlightPhase::rollout;
  }
  EXPECT_LT(w1_nm, 1.0) << "the route was not flown";
  EXPECT_LT(f1_nm, 1.0);
  EXPECT_TRUE(captured_on_loc);
  EXPECT_TRUE(landed);
}

// The STAR case ending in the ILS: an A320 at FL350 and M.78, 150 nm out on the KJFK/04L
// extended centre line, on a STAR of three restrictions (S1 at or below FL240, S2 between
// 11,000 and 13,000 ft at 250 kt, S3 at 6,000 ft at 210 kt, 110, 60 and 20 nm out), cleared for
// the ILS at once: it flies the route and its restrictions (10.3), then prepares for the
// approach on the route's distance (10.7) and meets the glide slope at the approach speed
// (Tables 5.2/5.3), with one level-off at most per restriction and none between S3 and the slope
// other than the level segment into it.
TEST_F(IlsCommands, StarFromFl350ToTheIlsMeetsTheGlideSlopeAtTheApproachSpeed) {
  const nav::LatLon thr{units::deg_to_rad(40.62200), units::deg_to_rad(-73.78560)};
  const double out = units::deg_to_rad(31.1) + std::numbers::pi;
  auto at = [&](double nm) { return nav::geodesic_direct(thr, out, units::nm_to_m(nm)); };
  auto deg = [](double r) { return std::to_string(units::rad_to_deg(r)); };
  const char* names[] = {"S1", "S2", "S3"};
  const double dist[] = {110.0, 60.0, 20.0};
  for (int i = 0; i < 3; ++i)
    ASSERT_TRUE(run(std::string("DEFWPT ") + names[i] + " " + deg(at(dist[i]).lat_rad) + " " +
                    deg(at(dist[i]).lon_rad))
                    .ok);
  const nav::LatLon p0 = at(150.0);
  ASSERT_TRUE(run("CRE ARR3 A320 " + deg(p0.lat_rad) + " " + deg(p0.lon_rad) + " 044 FL350 M.78").ok);
  ASSERT_TRUE(run("ROUTE ARR3 S1/FL240- S2/11000/13000/250 S3/6000/210").ok);
  sim->tick();
  const Reply r = run("ILS ARR3 KJFK/04L");
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_NE(r.message.find("via the route"), std::string::npos) << r.message;
  const Flight* f = flight("ARR3");
  ASSERT_NE(f, nullptr);
  double s3_ft = 0, s3_kt = 0, s3_nm = 1e9;
  int levels = 0;
  double level_s = 0;
  bool descended = false, counted = false;
  bool captured = false;
  double dev_ft = 0, cas_kt = 0, sched_kt = 0, cap_nm = 0;
  for (int i = 0; i < 40000 && !captured; ++i) {
    sim->tick();
    const auto& x = f->aircraft.state();
    const nav::LatLon p{x.position.lat_rad, x.position.lon_rad};
    const double cas = atmosphere::tas_to_cas(x.tas_mps, x.position.h_m, 0.0);
    const double d3 = units::m_to_nm(nav::geodesic_inverse(p, at(20.0)).s_m);
    if (d3 < s3_nm) {
      s3_nm = d3;
      s3_ft = m_to_ft(x.position.h_m);
      s3_kt = units::mps_to_kt(cas);
    }
    const double fpm = units::mps_to_fpm(x.tas_mps * std::sin(x.gamma_rad));
    // A level-off: |h_dot| < 100 ft/min held 10 s after a descent.
    if (fpm < -300.0) {
      descended = true;
      level_s = 0;
      counted = false;
    } else if (std::abs(fpm) < 100.0 && descended) {
      level_s += 0.1;  // SimulationConfig::dt_s
      if (level_s >= 10.0 && !counted) {
        ++levels;
        counted = true;
      }
    }
    if (f->aircraft.phase() == FlightPhase::approach) {
      captured = true;
      dev_ft = m_to_ft(f->aircraft.glide_slope_deviation_m());
      cas_kt = units::mps_to_kt(cas);
      sched_kt = units::mps_to_kt(control::approach_schedule_cas_mps(
          f->aircraft.model().type(), f->aircraft.model().global(),
          x.position.h_m - f->aircraft.ils_runway().elevation_m, x.mass_kg));
      cap_nm = -units::m_to_nm(f->aircraft.distance_past_threshold_m());
    }
  }
  std::printf("STAR to ILS: S3 %.0f ft %.0f kt (%.2f nm), capture at %.2f nm %.0f ft from the "
              "slope, %.1f kt (schedule %.1f), level-offs %d\n",
              s3_ft, s3_kt, s3_nm, cap_nm, dev_ft, cas_kt, sched_kt, levels);
  ASSERT_TRUE(captured);
  EXPECT_LT(s3_nm, 0.3);
  EXPECT_NEAR(s3_ft, 6000.0, 200.0);
  EXPECT_NEAR(s3_kt, 210.0, 10.0);
  EXPECT_NEAR(dev_ft, 0.0, kCaptureDeviationFt);
  EXPECT_NEAR(cas_kt, sched_kt, kCaptureSpeedKt);
  EXPECT_LE(levels, 3) << "descent/level-off oscillation";
}

}  // namespace
}  // namespace tgf::server

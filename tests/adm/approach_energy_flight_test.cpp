// Approach energy management in fast time (seed 10.2, 10.1.3; Figures 10.2-10.5): the real
// Aircraft and RouteGuidance cleared for an ILS from high and fast (straight in, and from a
// vector outside the +-30 deg wedge), losing its energy in the distance it has, with speed
// brakes deployed and retracted, and meeting the glide slope from below at the approach speed
// without level-off/descent alternation.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <string>

#include "adm/aircraft.h"
#include "adm/control/landing.h"
#include "adm/control/speed_schedule.h"
#include "adm/control/terminal_constants.h"
#include "adm/guidance/localizer.h"
#include "adm/guidance/route_guidance.h"
#include "fleet_support.h"
#include "tests/adm/seed_step.h"

namespace tgf {
namespace {

using units::deg_to_rad;
using units::ft_to_m;
using units::kt_to_mps;
using units::m_to_ft;
using units::mps_to_kt;
using units::nm_to_m;

using test::kDt_s;
constexpr double kCourseDeg = 220.0;

const perf::AircraftType& type(const char* code) {
  const perf::AircraftType* t = test::fleet_type(code);
  if (t == nullptr) throw std::runtime_error(std::string("fleet type missing: ") + code);
  return *t;
}

/// `out_nm` from the threshold along the extended centreline, `right_nm` to its right (seen
/// inbound), heading `hdg_off_deg` from the final course, level at h_agl and `cas`, cleared ILS.
struct Arrival {
  Arrival(const perf::AircraftType& t, double out_nm, double right_nm, double hdg_off_deg,
          double h_agl_ft, double cas_kt)
      : model(t, test::global_params(), kDt_s),
        env{nullptr, 0.0},
        loc(guidance::make_localizer("TEST/22", {deg_to_rad(40.6), deg_to_rad(-73.8)},
                                     deg_to_rad(kCourseDeg), 3048.0, 10.0)),
        guidance(guidance::NavConfig{}, "TST123", kDt_s),
        ac(model, initial(t, loc, out_nm, right_nm, hdg_off_deg, h_agl_ft, cas_kt), env) {
    ac.command_heading(ac.state().psi_rad);
    guidance.ils_approach(loc, ac.state().psi_rad);
    ac.command_ils(loc, loc.gs_angle_rad, loc.tch_m);
  }
  static dynamics::AircraftState initial(const perf::AircraftType& t, const guidance::Localizer& l,
                                         double out_nm, double right_nm, double hdg_off_deg,
                                         double h_agl_ft, double cas_kt) {
    const double c = l.course_rad;
    const nav::LatLon out = nav::rhumb_direct(l.threshold, c + std::numbers::pi, nm_to_m(out_nm));
    const nav::LatLon p = nav::rhumb_direct(out, c + 0.5 * std::numbers::pi, nm_to_m(right_nm));
    dynamics::AircraftState x;
    x.position = {p.lat_rad, p.lon_rad, l.elev_m + ft_to_m(h_agl_ft)};
    x.tas_mps = atmosphere::cas_to_tas(kt_to_mps(cas_kt), x.position.h_m, 0.0);
    x.psi_rad = units::wrap_2pi(c + deg_to_rad(hdg_off_deg));
    x.mass_kg = t.m_ref_kg;
    return x;
  }
  void tick() {
    guidance.update(ac, env);
    ac.step(env);
  }
  double cas_mps() const {
    return atmosphere::tas_to_cas(ac.state().tas_mps, ac.state().position.h_m, env.dT_K);
  }
  AircraftModel model;
  dynamics::Environment env;
  guidance::Localizer loc;
  guidance::RouteGuidance guidance;
  Aircraft ac;
};

struct EnergyRun {
  bool captured = false;
  double capture_d_nm = 0, capture_cas_kt = 0, capture_dev_ft = 0, approach_cas_kt = 0;
  double first_x_nm = -1;          ///< distance remaining the first step used
  int brakes_out = 0, brakes_in = 0;  ///< speed-brake deployments and retractions
  int vs_reversals = 0;  ///< descent -> level -> descent alternations before capture
  int level_offs = 0;    ///< levels held 10 s after a descent, before capture
  double worst_climb_fpm = 0;  ///< highest climb rate before capture
};

/// Flies until glide-slope capture (or 20 min). A "level" is |h_dot| < 100 ft/min held 10 s;
/// a reversal is a descent that resumes after such a level.
EnergyRun fly(Arrival& a) {
  EnergyRun r;
  Aircraft& ac = a.ac;
  bool brakes = false, descended = false, level = false, counted = false;
  double level_s = 0;
  for (int i = 0; i < 2400; ++i) {
    a.tick();
    if (i == 0) r.first_x_nm = units::m_to_nm(ac.approach_guidance().distance_remaining_m());
    const double hdot = ac.state().tas_mps * std::sin(ac.state().gamma_rad);
    if (std::getenv("TGF_ENERGY_TRACE") && i % 20 == 0)
      std::printf("t %.0f %s x %.2f nm d %.2f nm H %.0f ft cas %.1f vt %.1f hd %.0f fpm cfg %d "
                  "gear %d sb %d reg %d dev %.0f\n",
                  i * kDt_s, to_string(ac.phase()),
                  units::m_to_nm(ac.approach_guidance().distance_remaining_m()),
                  -ac.distance_past_threshold_m() / 1852.0,
                  m_to_ft(ac.state().position.h_m - a.loc.elev_m), mps_to_kt(a.cas_mps()),
                  mps_to_kt(ac.last_step().speed_target), units::mps_to_fpm(hdot),
                  control::flap_setting(ac.config()), ac.gear_down(),
                  ac.approach_speed_brakes(), static_cast<int>(ac.last_step().region),
                  m_to_ft(ac.glide_slope_deviation_m()));
    if (ac.phase() == FlightPhase::approach) {
      r.captured = true;
      r.capture_d_nm = -ac.distance_past_threshold_m() / 1852.0;
      r.capture_cas_kt = mps_to_kt(a.cas_mps());
      r.capture_dev_ft = m_to_ft(ac.glide_slope_deviation_m());
      const double h_agl = ac.state().position.h_m - a.loc.elev_m;
      r.approach_cas_kt = mps_to_kt(control::approach_schedule_cas_mps(
          ac.model().type(), ac.model().global(), h_agl, ac.state().mass_kg));
      break;
    }
    if (ac.approach_speed_brakes() && !brakes) ++r.brakes_out;
    if (!ac.approach_speed_brakes() && brakes) ++r.brakes_in;
    brakes = ac.approach_speed_brakes();
    const double fpm = units::mps_to_fpm(hdot);
    r.worst_climb_fpm = std::max(r.worst_climb_fpm, fpm);
    if (fpm < -300.0) {
      if (level && descended) ++r.vs_reversals;
      descended = true;
      level = counted = false;
      level_s = 0;
    } else if (std::abs(fpm) < 100.0) {
      level_s += kDt_s;
      if (level_s >= 10.0) level = true;
      if (level && descended && !counted) {
        ++r.level_offs;
        counted = true;
      }
    }
  }
  std::printf("%s: x0 %.2f nm, capture %d at %.2f nm, %.1f kt (schedule %.1f), dev %.0f ft, "
              "brakes out %d in %d, reversals %d, level-offs %d, worst climb %.0f fpm\n",
              a.ac.model().type().code.c_str(), r.first_x_nm, r.captured, r.capture_d_nm,
              r.capture_cas_kt, r.approach_cas_kt, r.capture_dev_ft, r.brakes_out, r.brakes_in,
              r.vs_reversals, r.level_offs, r.worst_climb_fpm);
  return r;
}

// The bands: capture from below (or level) at or inside Q (3 nm outside the 3.9 nm outer
// marker, Figure 10.4) and not later than 3 nm from the threshold (a stabilised approach needs
// the final segment); at the capture the CAS within 10 kt of the approach schedule
// (Tables 5.2/5.3, the "reaches the glide slope at the approach speed"); at most one
// descent -> level -> descent reversal; never a climb above 300 ft/min.
// Tolerances reached by every case (issue 11): from below or level, at most 60 ft under the
// slope (the capture lead, kGlideSlopeCaptureLead, takes it a few seconds before the slope
// reaches the aircraft), never more than 10 ft above it; the CAS within 2 kt of the schedule;
// one level-off (the level segment into the slope), no descent -> level -> descent reversal.
void expect_energy_lost(const EnergyRun& r) {
  ASSERT_TRUE(r.captured) << "never captured the glide slope";
  EXPECT_LE(r.capture_d_nm, 3.9 + 3.0 + 0.5);
  EXPECT_GE(r.capture_d_nm, 3.0);
  EXPECT_LE(r.capture_dev_ft, 10.0) << "captured from above the slope";
  EXPECT_GE(r.capture_dev_ft, -60.0) << "captured far below the slope";
  EXPECT_NEAR(r.capture_cas_kt, r.approach_cas_kt, 2.0);
  EXPECT_EQ(r.vs_reversals, 0);
  EXPECT_LE(r.level_offs, 1);
  EXPECT_LE(r.worst_climb_fpm, 300.0);
}

// The case: A320 at 11,000 ft and 300 kt, 30 nm from the threshold, cleared ILS.
// e_0 - e_t is about 3.6e4 m^2/s^2 over the 20 nm to the coverage limit: far more than the
// clean idle descent (L/D ~ 17) sheds, so the speed brakes come out at once (10.1.3 trigger 2)
// and the urgency adds the gear below V_LE and the flaps below their limit speeds (Figure 10.3).
// By the pilots' rule of thumb (3 nm per 1,000 ft plus 1 nm per 10 kt to lose) it needs about
// 43 nm. It used to reach the slope 158 ft above it at Q: the crossing planner capped its
// descent rate at the clean idle-with-brakes angle (about 1,100 ft/min at 169 kt) although by
// 10 nm it flew flaps full, gear down and speed brakes out; with the cap in the configuration
// flown (PlannerInput::config) it descends below the slope before Q and meets it from below.
TEST(ApproachEnergyFlight, HighAndFastA320StraightInDeploysSpeedBrakesAndCapturesAtQ) {
  Arrival a(type("A320"), 30.0, 0.0, 0.0, 11000.0, 300.0);
  const EnergyRun r = fly(a);
  expect_energy_lost(r);
  // Straight in, inside the wedge: the straight-line distance to the threshold (Figure 10.5).
  EXPECT_NEAR(r.first_x_nm, 30.0, 0.1);
  EXPECT_GE(r.brakes_out, 1) << "the speed brakes never came out";
}

// A vector outside the +-30 deg wedge: 24 nm out, 11 nm right of the centreline (seen inbound),
// 8,000 ft and 250 kt, heading 60 deg left of the final course (toward the localizer). Figure
// 10.5 by hand, angles clockwise from the outbound course: Q is 3.9 + 3 = 6.9 nm out; the
// aircraft is P = hypot(11, 17.1) = 20.33 nm from Q at psi_p = -atan(11 / 17.1) = -32.75 deg
// (right of the centreline is -90), outside the wedge, so the right intercept line psi_int =
// -30 deg; heading psi_h = +120 deg. (10.8): d_1 = P sin(psi_p - psi_int) / sin(psi_int - psi_h)
// = 20.33 sin(-2.75) / sin(-150) = 1.95 nm, d_2 = P sin(psi_p - psi_h) / sin(psi_int - psi_h) =
// 20.33 sin(-152.75) / sin(-150) = 18.62 nm; (10.9) x = d_1 + d_2 + 6.9 = 27.47 nm.
TEST(ApproachEnergyFlight, VectoredA320UsesTheInterceptGeometryOfFigure10_5) {
  const double out = 24.0, right = 11.0;
  const double q = 3.9 + 3.0;
  const double P = std::hypot(right, out - q);
  const double psi_p = -std::atan2(right, out - q);
  const double psi_int = deg_to_rad(-30.0), psi_h = deg_to_rad(120.0);
  const double den = std::sin(psi_int - psi_h);
  const double d1 = P * std::sin(psi_p - psi_int) / den, d2 = P * std::sin(psi_p - psi_h) / den;
  ASSERT_GT(d1, 0.0);
  ASSERT_GT(d2, 0.0);
  // Heading outbound + 120 deg, seen from the inbound course: 60 deg to the left of it.
  Arrival a(type("A320"), out, right, -60.0, 8000.0, 250.0);
  const EnergyRun r = fly(a);
  EXPECT_NEAR(d1 + d2 + q, 27.47, 0.01);  // the hand calculation above
  EXPECT_NEAR(r.first_x_nm, d1 + d2 + q, 0.05);
  expect_energy_lost(r);
  // 8,000 ft and 250 kt with 20 nm to the coverage limit: the brakes come out (trigger 2) and go
  // in again once the descent is within the clean idle gradient.
  EXPECT_GE(r.brakes_out, 1);
  EXPECT_GE(r.brakes_in, 1);
}

// A four-engine jet and a turboprop, high and fast straight in: speed brakes out and in again
// (10.6 / trigger 2's hysteresis), the glide slope met from below near Q at the approach speed.
TEST(ApproachEnergyFlight, HighAndFastB744AndAT72DeployAndRetractSpeedBrakes) {
  {
    Arrival a(type("B744"), 32.0, 0.0, 0.0, 11000.0, 290.0);
    const EnergyRun r = fly(a);
    expect_energy_lost(r);
    EXPECT_GE(r.brakes_out, 1);
    EXPECT_GE(r.brakes_in, 1);
  }
  {
    Arrival a(type("AT72"), 30.0, 0.0, 0.0, 8000.0, 220.0);
    const EnergyRun r = fly(a);
    expect_energy_lost(r);
    EXPECT_GE(r.brakes_out, 1);
    EXPECT_GE(r.brakes_in, 1);
  }
}

// Low enough (below the glide slope at its 10 nm coverage limit) the cleared altitude stands:
// no prepare descent, the slope is met from below as before.
TEST(ApproachEnergyFlight, LowArrivalKeepsItsClearedAltitudeUntilTheSlope) {
  Arrival a(type("A320"), 14.0, 0.0, 0.0, 3000.0, 200.0);
  double lowest = a.ac.state().position.h_m;
  for (int i = 0; i < 2400 && a.ac.phase() == FlightPhase::airborne; ++i) {
    a.tick();
    if (a.ac.phase() == FlightPhase::airborne)
      lowest = std::min(lowest, a.ac.state().position.h_m);
  }
  EXPECT_EQ(a.ac.phase(), FlightPhase::approach);
  EXPECT_GE(m_to_ft(lowest - a.loc.elev_m), 3000.0 - 60.0);
}

// Seed 10.1.3 triggers 3 and 4 on the glide slope: an A320 on the localizer 6 nm out (inside
// Q, so it captures the slope from above at once), 740 ft above the slope (the slope is 1,960 ft
// above the threshold there: 6 nm x tan 3 deg + 50 ft TCH) at the approach speed. The energy
// management of the landing sequence deploys the speed brakes while it is more than 300 ft
// (kWellAboveGlideSlope) above the slope (trigger 3), and whenever the urgency procedure
// (Figures 10.2/10.3 toward the threshold) finds the idle gradient too shallow for the energy
// left (trigger 4: the dive to the slope accelerates it from 183 to 208 kt), until (10.6)
// retracts them; below 1,000 ft above the runway they are stowed. The older rule (only when
// faster than the desired speed at idle) left them in at the capture.
TEST(ApproachEnergyFlight, OnTheSlopeSpeedBrakesFollowTriggers3And4) {
  const perf::AircraftType& t = type("A320");
  const double h_agl_ft = 1960.0 + 740.0;
  const double cas_kt = mps_to_kt(control::approach_schedule_cas_mps(
      t, test::global_params(), ft_to_m(h_agl_ft), t.m_ref_kg));
  Arrival a(t, 6.0, 0.0, 0.0, h_agl_ft, cas_kt);
  int out = 0, in = 0, wrong = 0, by_urgency = 0;
  bool sb = false, captured = false;
  double first_in_dev_ft = -1, last_in_s = 0;
  for (int i = 0; i < 600 && a.ac.phase() != FlightPhase::rollout; ++i) {
    a.tick();
    if (a.ac.phase() != FlightPhase::approach) continue;
    if (!captured) {
      EXPECT_LE(i, 4) << "captured from above inside Q at once";
      EXPECT_TRUE(a.ac.approach_speed_brakes()) << "trigger 3 at the capture";
    }
    captured = true;
    const double dev_ft = m_to_ft(a.ac.glide_slope_deviation_m());
    const double h_ft = m_to_ft(a.ac.state().position.h_m - a.loc.elev_m);
    const bool now = a.ac.approach_speed_brakes();
    const bool urgency = a.ac.approach_guidance().energy().urgency_brakes();
    if (std::getenv("TGF_ENERGY_TRACE"))
      std::printf("t %.1f d %.2f dev %.0f sb %d urg %d cas %.1f flap %d\n", i * kDt_s,
                  -a.ac.distance_past_threshold_m() / 1852.0, dev_ft, now, urgency,
                  mps_to_kt(a.cas_mps()), control::flap_setting(a.ac.config()));
    EXPECT_EQ(a.ac.last_step().spoiler_fraction, now ? 1.0 : 0.0);
    if (now && !sb) ++out;
    if (!now && sb) {
      ++in;
      if (first_in_dev_ft < 0) first_in_dev_ft = dev_ft;
      last_in_s = i * kDt_s;
    }
    if (now && urgency && dev_ft < 285.0) ++by_urgency;
    sb = now;
    // What the triggers ask, with one evaluation period (1 s) of lag: 15 ft of altitude change.
    const bool t3 = dev_ft > 300.0;
    const bool want = (t3 || urgency) && h_ft > 1000.0;
    const bool band = std::abs(dev_ft - 300.0) < 15.0 || std::abs(h_ft - 1000.0) < 15.0;
    if (now != want && !band) ++wrong;
  }
  ASSERT_TRUE(captured);
  std::printf("triggers 3/4 on the slope: out %d, in %d, first in at %.0f ft above the slope, "
              "urgency steps with brakes %d, last in at %.1f s\n",
              out, in, first_in_dev_ft, by_urgency, last_in_s);
  EXPECT_GE(out, 1);
  EXPECT_EQ(in, out);
  EXPECT_NEAR(first_in_dev_ft, 300.0, 20.0) << "trigger 3 ends within the slope's 300 ft";
  EXPECT_GT(by_urgency, 0) << "trigger 4 never acted";
  EXPECT_EQ(wrong, 0) << "speed brakes not as triggers 3 and 4 say";
  EXPECT_FALSE(a.ac.approach_speed_brakes());
}

}  // namespace
}  // namespace tgf

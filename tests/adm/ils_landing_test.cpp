// The ILS approach and landing in fast time (seed 5.2.3 Regions 9-11, 10.1.1, 10.1.5, 10.1.6,
// 12.11.2): localizer and glide-slope capture through the real RouteGuidance, the approach
// speed schedule with flaps and gear, flare, touchdown, rollout to the seed's removal speed and
// on to a stop, for a twin jet, a four-engine jet, a turboprop and the piston, at sea level ISA
// and at a 5,000 ft airport at ISA +20 K; a go-around and the aborting altitude command.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "adm/aircraft.h"
#include "adm/control/landing.h"
#include "adm/control/terminal_constants.h"
#include "adm/guidance/localizer.h"
#include "adm/guidance/route_guidance.h"
#include "core/error.h"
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
constexpr double kRunwayLength_m = 3048.0;  // a 10,000 ft runway

const perf::AircraftType& type(const char* code) {
  const perf::AircraftType* t = test::fleet_type(code);
  if (t == nullptr) throw std::runtime_error(std::string("fleet type missing: ") + code);
  return *t;
}

guidance::Localizer runway(double elevation_m) {
  return guidance::make_localizer("TEST/22", {deg_to_rad(40.6), deg_to_rad(-73.8)},
                                  deg_to_rad(kCourseDeg), kRunwayLength_m, elevation_m);
}

/// Level on a 25 deg intercept 12 nm out, 0.8 nm right of the final course, at h_agl above the
/// runway and `cas`, cleared for the ILS.
struct Arrival {
  Arrival(const perf::AircraftType& t, double mass_kg, double elevation_m, double dT_K,
          double h_agl_m, double cas_mps, bool nav_errors = false)
      : model(t, test::global_params(), kDt_s),
        env{nullptr, dT_K},
        loc(runway(elevation_m)),
        guidance(config(nav_errors), "TST123", kDt_s),
        ac(model, initial(loc, mass_kg, elevation_m + h_agl_m, cas_mps, dT_K), env) {
    ac.command_speed_cas(cas_mps);
    ac.command_heading(ac.state().psi_rad);
    guidance.ils_approach(loc, ac.state().psi_rad);
    ac.command_ils(loc, loc.gs_angle_rad, loc.tch_m);
  }
  static guidance::NavConfig config(bool errors) {
    guidance::NavConfig c;
    c.ils_error = errors;
    c.scenario_seed = 7;
    return c;
  }
  static dynamics::AircraftState initial(const guidance::Localizer& loc, double m, double h,
                                         double cas, double dT_K) {
    const double c = loc.course_rad;
    const nav::LatLon out = nav::rhumb_direct(loc.threshold, c + M_PI, nm_to_m(12.0));
    const nav::LatLon p = nav::rhumb_direct(out, c + 0.5 * M_PI, nm_to_m(0.8));
    dynamics::AircraftState x;
    x.position = {p.lat_rad, p.lon_rad, h};
    x.tas_mps = atmosphere::cas_to_tas(cas, h, dT_K);
    x.psi_rad = units::wrap_2pi(c - deg_to_rad(25.0));
    x.mass_kg = m;
    return x;
  }
  void tick() {
    guidance.update(ac, env);
    ac.step(env);
  }
  AircraftModel model;
  dynamics::Environment env;
  guidance::Localizer loc;
  guidance::RouteGuidance guidance;
  Aircraft ac;
};

struct LandingRun {
  double capture_d_m = -1;         ///< distance to the threshold at glide-slope capture
  double worst_dev_after_60s_m = 0;  ///< |h - h_GS| from 60 s after capture to the flare
  int dev_reversals = 0;           ///< sign changes of d|dev|/dt beyond 3 ft (monotone check)
  double config_set_agl_m = -1;    ///< height where gear down + landing flaps were first set
  double threshold_cas_mps = 0, v_ld_mps = 0;
  double threshold_agl_m = -1;  ///< height over the threshold
  Touchdown td;
  double removal_past_threshold_m = -1;
  double stop_past_threshold_m = -1;
  double worst_lateral_m = 0;      ///< |cross-track| at touchdown
  bool flaps_never_retract = true;
  double worst_over_limit_mps = -1e9;  ///< max CAS - V_lim of the flown configuration, airborne
  double worst_rise_mps = 0;           ///< max CAS above its lowest value since capture
  std::string phases;
};

LandingRun land(Arrival& a) {
  LandingRun r;
  Aircraft& ac = a.ac;
  FlightPhase last = ac.phase();
  r.phases = to_string(last);
  double t_capture = -1, t = 0;
  double prev_abs = -1, trend = 0, ref_abs = -1;
  int flaps_prev = control::flap_setting(ac.config());
  const control::FlapSpeeds limits = control::flap_speeds(ac.model().type(), ac.state().mass_kg);
  double min_since_capture = 1e9;
  for (int i = 0; i < 4000 && r.stop_past_threshold_m < 0; ++i) {
    const double along_before = ac.distance_past_threshold_m();
    const double cas_before =
        atmosphere::tas_to_cas(ac.state().tas_mps, ac.state().position.h_m, a.env.dT_K);
    a.tick();
    t += kDt_s;
    if (ac.phase() != last) {
      last = ac.phase();
      r.phases += std::string(" ") + to_string(last);
      if (last == FlightPhase::approach) {
        t_capture = t;
        r.capture_d_m = -ac.distance_past_threshold_m();
      }
    }
    const double h_agl = ac.state().position.h_m - a.loc.elev_m;
    if (std::getenv("TGF_ILS_TRACE") && i % 10 == 0)
      std::printf("t %.0f %s d %.2f nm H %.0f ft cas %.1f vdes %.1f T %.0f Tidle %.0f Tmax %.0f "
                  "cl %.3f cfg %d gear %d hd %.0f fpm dev %.1f ft\n",
                  t, to_string(ac.phase()), -ac.distance_past_threshold_m() / 1852, m_to_ft(h_agl),
                  mps_to_kt(cas_before), mps_to_kt(ac.last_step().speed_target),
                  ac.last_step().thrust_N, ac.last_step().thrust_idle_N,
                  ac.last_step().thrust_max_N, ac.last_step().cl,
                  control::flap_setting(ac.config()), ac.gear_down(),
                  units::mps_to_fpm(ac.last_step().hdot_desired_mps),
                  m_to_ft(ac.glide_slope_deviation_m()));
    const double cas_now =
        atmosphere::tas_to_cas(ac.state().tas_mps, ac.state().position.h_m, a.env.dT_K);
    if (!ac.on_ground()) {
      const int flown = control::flap_setting(ac.last_step().config);
      r.worst_over_limit_mps =
          std::max(r.worst_over_limit_mps, cas_now - limits.limit_cas_mps[flown]);
    }
    if (t_capture >= 0 && !ac.on_ground()) {
      min_since_capture = std::min(min_since_capture, cas_now);
      r.worst_rise_mps = std::max(r.worst_rise_mps, cas_now - min_since_capture);
    }
    const int f = control::flap_setting(ac.config());
    if (t_capture >= 0 && f < flaps_prev) r.flaps_never_retract = false;
    flaps_prev = f;
    if (r.config_set_agl_m < 0 && ac.gear_down() && ac.config() == perf::Config::landing)
      r.config_set_agl_m = h_agl;
    if (ac.phase() == FlightPhase::approach) {
      const double dev = ac.glide_slope_deviation_m();
      if (t - t_capture >= 60.0)
        r.worst_dev_after_60s_m = std::max(r.worst_dev_after_60s_m, std::abs(dev));
      // Monotone convergence: |dev| moves in one direction until it is inside 3 ft; a
      // reversal is a move of more than 3 ft against the established trend.
      const double ad = std::abs(dev);
      if (ref_abs < 0) ref_abs = ad;
      if (ad > ref_abs + ft_to_m(3.0)) {
        if (trend < 0) ++r.dev_reversals;
        trend = 1;
        ref_abs = ad;
      } else if (ad < ref_abs - ft_to_m(3.0)) {
        if (trend > 0) ++r.dev_reversals;
        trend = -1;
        ref_abs = ad;
      }
      prev_abs = ad;
    }
    const double along = ac.distance_past_threshold_m();
    if (along_before < 0 && along >= 0) {
      r.threshold_cas_mps = cas_before;
      r.threshold_agl_m = h_agl;
    }
    if (ac.rollout_finished() && r.removal_past_threshold_m < 0) {
      r.removal_past_threshold_m = along;
      r.td = ac.touchdown();
    }
    if (ac.phase() == FlightPhase::rollout && ac.state().tas_mps <= 0.0)
      r.stop_past_threshold_m = along;
    if (ac.phase() == FlightPhase::rollout && r.worst_lateral_m == 0) {
      const nav::Line l = nav::rhumb_inverse(a.loc.threshold,
                                             {ac.state().position.lat_rad, ac.state().position.lon_rad});
      r.worst_lateral_m = std::abs(l.s_m * std::sin(l.azi_rad - a.loc.course_rad));
    }
  }
  (void)prev_abs;
  r.v_ld_mps = ac.landing_speed_cas_mps();
  std::printf(
      "%s: capture %.1f nm, worst GS dev after 60 s %.1f ft, %d reversals, gear+LD at "
      "%.0f ft, CAS - V_lim <= %.1f kt, rise after capture %.1f kt, threshold %.1f kt "
      "(V_LD %.1f), touchdown %.0f m sink %.2f ft/s at %.1f kt, lateral %.1f m, removal "
      "%.0f m, stop %.0f m; %s\n",
      ac.model().type().code.c_str(), r.capture_d_m / 1852.0, m_to_ft(r.worst_dev_after_60s_m),
      r.dev_reversals, m_to_ft(r.config_set_agl_m), mps_to_kt(r.worst_over_limit_mps),
      mps_to_kt(r.worst_rise_mps), mps_to_kt(r.threshold_cas_mps), mps_to_kt(r.v_ld_mps),
      r.td.distance_past_threshold_m, m_to_ft(r.td.sink_rate_mps), mps_to_kt(r.td.cas_mps),
      r.worst_lateral_m, r.removal_past_threshold_m, r.stop_past_threshold_m, r.phases.c_str());
  return r;
}

// The bands and their sources:
//  * glide slope: 60 s after capture |h - h_GS| <= 20 ft (seed digest L§ "H. Landing" item 37,
//    Region 9 glide path), and the deviation converges without reversing (the issue's
//    "small and monotone"), at most one reversal of more than 3 ft (the gear and flap
//    extensions on the slope are disturbances, seed 12.11.2);
//  * gear down and landing flaps before 1,000 ft above the runway (seed 12.11.2 / digest
//    AT-12-27, the stabilised-approach gate);
//  * threshold speed within 5 kt of V_LD (issue 10; V_LD = 1.3 V_stall,LD, Tables 5.2/5.3);
//  * touchdown 150-900 m past the threshold (the touchdown zone of ICAO Annex 14, 900 m from
//    the threshold; 150 m: the threshold markings and aiming point region) at a sink rate
//    below 3 ft/s (digest L§ item 38);
//  * removal (5.55) and the stop inside the runway (10,000 ft here).
struct Case {
  const char* code;
  double mass_share;  ///< landing mass between m_min and m_max
};
const Case kCases[] = {{"A320", 0.5}, {"B744", 0.4}, {"AT72", 0.5}, {"C172", 0.6}};

double mass_of(const perf::AircraftType& t, double share) {
  const double lo = t.m_min_kg > 0 ? t.m_min_kg : 0.7 * t.m_ref_kg;
  const double hi = t.m_max_kg > 0 ? t.m_max_kg : 1.1 * t.m_ref_kg;
  return lo + share * (hi - lo);
}

void expect_bands(const LandingRun& r, const char* code, int max_reversals = 1) {
  SCOPED_TRACE(code);
  EXPECT_GT(r.capture_d_m, 0.0) << "never captured the glide slope";
  EXPECT_LE(m_to_ft(r.worst_dev_after_60s_m), 20.0);
  EXPECT_LE(r.dev_reversals, max_reversals);
  EXPECT_GT(m_to_ft(r.config_set_agl_m), 1000.0) << "gear + landing flaps not set by 1,000 ft";
  EXPECT_TRUE(r.flaps_never_retract);
  // Tables 10.1/10.2: never faster than the limit speed of the configuration flown.
  EXPECT_LE(mps_to_kt(r.worst_over_limit_mps), 1.0);
  // After capture the speed only comes down the schedule (no rise at capture beyond the nose-
  // over onto the slope: configured for landing before capture by the energy management, an
  // aircraft pitching down at idle gains up to about 3 kt before the thrust law takes it back;
  // the B744 worst, 3.1 kt).
  EXPECT_LE(mps_to_kt(r.worst_rise_mps), 3.5);
  EXPECT_NEAR(mps_to_kt(r.threshold_cas_mps), mps_to_kt(r.v_ld_mps), 5.0);
  // Over the threshold at the threshold crossing height (50 ft): the flare never starts so
  // late or so low that the aircraft has sunk below it (within 10 ft, one step's descent).
  EXPECT_GT(m_to_ft(r.threshold_agl_m), 40.0);
  EXPECT_LT(m_to_ft(r.threshold_agl_m), 60.0);
  if (std::string(code) == "C172") {
    // Cessna 172S POH section 4: normal landing approach 60-70 KIAS with flaps 30 at 2,550 lb;
    // at the test's 999 kg the same lift coefficients give 60-70 x sqrt(999/1157) = 56-65 kt.
    EXPECT_GE(mps_to_kt(r.threshold_cas_mps), 55.0);
    EXPECT_LE(mps_to_kt(r.threshold_cas_mps), 66.0);
  }
  ASSERT_TRUE(r.td.valid) << "no touchdown";
  // Well inside the 150-900 m zone: around the aiming point (kTouchdownAim, ICAO Annex 14).
  EXPECT_GE(r.td.distance_past_threshold_m, 300.0);
  EXPECT_LE(r.td.distance_past_threshold_m, 600.0);
  EXPECT_GT(r.td.sink_rate_mps, 0.0);
  EXPECT_LT(m_to_ft(r.td.sink_rate_mps), 3.0);
  EXPECT_LT(r.worst_lateral_m, ft_to_m(50.0)) << "digest AT-12-27: lateral < 50 ft at touchdown";
  EXPECT_GT(r.removal_past_threshold_m, r.td.distance_past_threshold_m);
  EXPECT_LT(r.removal_past_threshold_m, kRunwayLength_m);
  EXPECT_GT(r.stop_past_threshold_m, 0.0) << "never stopped";
  EXPECT_LT(r.stop_past_threshold_m, kRunwayLength_m);
  EXPECT_NE(r.phases.find("approach flare rollout"), std::string::npos) << r.phases;
}

class IlsLanding : public ::testing::TestWithParam<Case> {};

// Level at 2,500 ft above the runway at the approach schedule's 3,000 ft speed.
TEST_P(IlsLanding, SeaLevelIsa_Sec5_2_3) {
  const perf::AircraftType& t = type(GetParam().code);
  const double m = mass_of(t, GetParam().mass_share);
  const double cas = control::approach_schedule_cas_mps(t, test::global_params(), ft_to_m(3000), m);
  Arrival a(t, m, 0.0, 0.0, ft_to_m(2500), cas);
  expect_bands(land(a), t.code.c_str());
}

TEST_P(IlsLanding, HotAndHighAirport) {
  const perf::AircraftType& t = type(GetParam().code);
  const double m = mass_of(t, GetParam().mass_share);
  const double elev = ft_to_m(5000);
  const double cas = control::approach_schedule_cas_mps(t, test::global_params(), ft_to_m(3000), m);
  Arrival a(t, m, elev, 20.0, ft_to_m(2500), cas);
  const LandingRun r = land(a);
  expect_bands(r, t.code.c_str());
  // Same CAS, thinner hotter air: a higher true ground speed, so a longer roll than at sea
  // level (checked against the sea-level run of the same type).
  Arrival s(t, m, 0.0, 0.0, ft_to_m(2500), cas);
  const LandingRun r0 = land(s);
  EXPECT_GT(r.stop_past_threshold_m - r.td.distance_past_threshold_m,
            r0.stop_past_threshold_m - r0.td.distance_past_threshold_m);
}

// Issue 10: the ESPDU height (geometric height of the pressure altitude from the altimeter
// datum) does not step when the ILS clearance moves the datum from sea level to a 5,000 ft
// airport at ISA +20 K, where the two datums put the same pressure altitude about 350 ft apart;
// on the runway the wheels are at its elevation.
TEST(IlsLanding, EspduHeightContinuousWhenTheClearanceMovesTheDatum) {
  const perf::AircraftType& t = type("A320");
  const double m = mass_of(t, 0.6);
  const double elev = ft_to_m(5000), dT = 20.0;
  const double cas = control::approach_schedule_cas_mps(t, test::global_params(), ft_to_m(3000), m);
  Arrival a(t, m, elev, dT, ft_to_m(2500), cas);
  const double h0 = a.ac.state().position.h_m;
  const double jump_m =
      atmosphere::geometric_height_m(h0, dT, elev) - atmosphere::geometric_height_m(h0, dT, 0.0);
  ASSERT_GT(std::abs(jump_m), ft_to_m(300.0));  // what a switch of the datum would show
  EXPECT_EQ(a.ac.altimeter_datum_m(), 0.0);     // the clearance changes nothing at once
  auto z_of = [&] {
    return atmosphere::geometric_height_m(a.ac.state().position.h_m, dT, a.ac.altimeter_datum_m());
  };
  double z = z_of(), h = h0, worst_ratio = 0.0;
  bool landed = false;
  for (int i = 0; i < 4000 && !landed; ++i) {
    a.tick();
    const double z1 = z_of(), h1 = a.ac.state().position.h_m;
    // the height moves with the pressure altitude: T/T_ISA (about 1.08) plus the datum's blend
    if (std::abs(h1 - h) > 1e-3)
      worst_ratio = std::max(worst_ratio, std::abs(z1 - z) / std::abs(h1 - h));
    EXPECT_LE(std::abs(z1 - z), 1.3 * std::abs(h1 - h) + 1e-6) << "tick " << i;
    z = z1;
    h = h1;
    landed = a.ac.on_ground();
  }
  ASSERT_TRUE(landed);
  EXPECT_EQ(a.ac.altimeter_datum_m(), elev);
  EXPECT_NEAR(z, a.ac.state().position.h_m, 0.01);  // wheels on the runway at its elevation
  EXPECT_NEAR(z, elev, 0.5);
  EXPECT_GT(worst_ratio, 1.0);
}

// Issue 10: established at a commanded speed below the schedule (an A320 at 180 kt, say), the
// capture releases the speed and it only comes down from there, inside the limit speeds.
TEST_P(IlsLanding, CommandedSpeedBelowTheScheduleAtCapture) {
  const perf::AircraftType& t = type(GetParam().code);
  const double m = mass_of(t, GetParam().mass_share);
  const double cas = control::approach_schedule_cas_mps(t, test::global_params(), ft_to_m(1800), m);
  Arrival a(t, m, 0.0, 0.0, ft_to_m(2500), cas);
  // the capture from the slower speed may overshoot the slope once more before it settles
  expect_bands(land(a), t.code.c_str(), 2);
}

// With the ILS error models on (localizer and glide-slope bends, receiver biases) the aircraft
// still lands inside the bands.
TEST_P(IlsLanding, WithIlsErrors) {
  const perf::AircraftType& t = type(GetParam().code);
  const double m = mass_of(t, GetParam().mass_share);
  const double cas = control::approach_schedule_cas_mps(t, test::global_params(), ft_to_m(3000), m);
  Arrival a(t, m, 0.0, 0.0, ft_to_m(2500), cas, true);
  const LandingRun r = land(a);
  ASSERT_TRUE(r.td.valid);
  EXPECT_GE(r.td.distance_past_threshold_m, 150.0);
  EXPECT_LE(r.td.distance_past_threshold_m, 900.0);
  EXPECT_LT(m_to_ft(r.td.sink_rate_mps), 3.0);
  EXPECT_LT(r.stop_past_threshold_m, kRunwayLength_m);
}

INSTANTIATE_TEST_SUITE_P(OpenFleet, IlsLanding, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& p) { return std::string(p.param.code); });

struct GoAroundRun {
  bool climbed = false, clean = false, config_monotone = true, gear_up = false;
  double lowest_agl_m = 1e9, reached_s = -1;
};

GoAroundRun go_around(Arrival& a, double at_agl_m, bool by_altitude) {
  Aircraft& ac = a.ac;
  const double elev = a.loc.elev_m;
  for (int i = 0; i < 4000; ++i) {
    a.tick();
    if (ac.phase() == FlightPhase::approach &&
        ac.state().position.h_m - elev <= at_agl_m)
      break;
  }
  EXPECT_EQ(ac.phase(), FlightPhase::approach);
  const double target = elev + control::terminal::kMissedApproachHeight_m;
  if (by_altitude)
    ac.command_altitude(target);
  else
    ac.command_go_around();
  a.guidance.manager().hold_heading(a.loc.course_rad);
  EXPECT_EQ(ac.phase(), FlightPhase::airborne);
  GoAroundRun r;
  int flaps_prev = control::flap_setting(ac.config());
  bool gear_prev = ac.gear_down();
  for (int i = 0; i < 2400; ++i) {  // 20 min
    a.tick();
    const double agl = ac.state().position.h_m - elev;
    r.lowest_agl_m = std::min(r.lowest_agl_m, agl);
    const int f = control::flap_setting(ac.config());
    if (f > flaps_prev || flaps_prev - f > 1) r.config_monotone = false;
    if (ac.gear_down() && !gear_prev) r.config_monotone = false;
    flaps_prev = f;
    gear_prev = ac.gear_down();
    if (!ac.gear_down()) r.gear_up = true;
    if (r.reached_s < 0 && std::abs(ac.state().position.h_m - target) < ft_to_m(100))
      r.reached_s = (i + 1) * kDt_s;
    EXPECT_NE(ac.phase(), FlightPhase::approach);
  }
  r.climbed = r.reached_s > 0;
  r.clean = ac.config() == perf::Config::clean && !ac.gear_down();
  std::printf("%s go-around at %.0f ft: lowest %.0f ft, missed-approach altitude after %.0f s, "
              "clean %d\n",
              ac.model().type().code.c_str(), m_to_ft(at_agl_m), m_to_ft(r.lowest_agl_m),
              r.reached_s, r.clean);
  return r;
}

// A go-around (seed 5.2.3 "landing is aborted"; issue 10): climbs away, no configuration
// surprises (the gear only comes up, the flaps only retract, one step at a time), clean and at
// the missed-approach altitude (3,000 ft above the runway) within 10 minutes; it loses at most
// 100 ft below the go-around point (the spool-up of the engines).
TEST_P(IlsLanding, GoAroundClimbsAway) {
  const perf::AircraftType& t = type(GetParam().code);
  const double m = mass_of(t, GetParam().mass_share);
  const double cas = control::approach_schedule_cas_mps(t, test::global_params(), ft_to_m(3000), m);
  for (bool by_alt : {false, true}) {
    SCOPED_TRACE(by_alt ? "altitude command" : "GOAROUND");
    Arrival a(t, m, 0.0, 0.0, ft_to_m(2500), cas);
    const GoAroundRun r = go_around(a, ft_to_m(500), by_alt);
    EXPECT_TRUE(r.climbed);
    EXPECT_LT(r.reached_s, 600.0);
    EXPECT_GT(r.lowest_agl_m, ft_to_m(400));
    EXPECT_TRUE(r.config_monotone);
    EXPECT_TRUE(r.gear_up);
    EXPECT_TRUE(r.clean);
  }
}

// A heading on the glide slope is a vector-off (issue 10): the localizer and glide slope are
// broken off, the aircraft levels at its altitude and flies the heading; no capture again.
TEST(IlsCommands, HeadingOnTheApproachBreaksItOff) {
  const perf::AircraftType& t = type("A320");
  const double m = mass_of(t, 0.5);
  const double cas = control::approach_schedule_cas_mps(t, test::global_params(), ft_to_m(3000), m);
  Arrival a(t, m, 0.0, 0.0, ft_to_m(2500), cas);
  for (int i = 0; i < 4000; ++i) {
    a.tick();
    if (a.ac.phase() == FlightPhase::approach && a.ac.state().position.h_m < ft_to_m(1500)) break;
  }
  ASSERT_EQ(a.ac.phase(), FlightPhase::approach);
  const double h0 = a.ac.state().position.h_m;
  const double psi = units::wrap_2pi(a.loc.course_rad + deg_to_rad(60.0));
  a.ac.command_heading(psi);
  a.guidance.manager().hold_heading(psi);  // what the HDG handler does
  EXPECT_EQ(a.ac.phase(), FlightPhase::airborne);
  EXPECT_FALSE(a.ac.ils_armed());
  double lowest = h0, highest = h0;
  for (int i = 0; i < 360; ++i) {  // 3 min
    a.tick();
    lowest = std::min(lowest, a.ac.state().position.h_m);
    highest = std::max(highest, a.ac.state().position.h_m);
    EXPECT_EQ(a.ac.phase(), FlightPhase::airborne);
  }
  // levels within 150 ft of where it was told (the descent at 700 ft/min takes a few seconds
  // to stop) and holds it; the heading is flown.
  EXPECT_GT(m_to_ft(lowest), m_to_ft(h0) - 150.0);
  EXPECT_LT(m_to_ft(highest), m_to_ft(h0) + 100.0);
  EXPECT_NEAR(m_to_ft(a.ac.state().position.h_m), m_to_ft(h0), 50.0);
  EXPECT_NEAR(units::rad_to_deg(units::wrap_pi(a.ac.state().psi_rad - psi)), 0.0, 2.0);
  // On the landing roll a heading is refused.
}

TEST(IlsCommands, BadInputChangesNothing) {
  const perf::AircraftType& t = type("A320");
  const double m = mass_of(t, 0.5);
  const double cas = control::approach_schedule_cas_mps(t, test::global_params(), ft_to_m(3000), m);
  Arrival a(t, m, 0.0, 0.0, ft_to_m(2500), cas);
  const guidance::Localizer other = runway(100.0);
  EXPECT_THROW(a.ac.command_ils(other, deg_to_rad(0.5), ft_to_m(50)), Error);
  EXPECT_THROW(a.ac.command_ils(other, deg_to_rad(3.0), ft_to_m(300)), Error);
  EXPECT_EQ(a.ac.ils_runway().elevation_m, 0.0);  // the first clearance stands
  EXPECT_THROW(a.ac.command_go_around(ft_to_m(200)), Error);  // below 400 ft over the runway
  EXPECT_TRUE(a.ac.ils_armed());

  // Not on an approach: no go-around; on the runway: no ILS clearance.
  const AircraftModel model(t, test::global_params(), kDt_s);
  const dynamics::Environment env{nullptr, 0.0};
  Aircraft level(model, Arrival::initial(a.loc, m, ft_to_m(5000), kt_to_mps(220), 0.0), env);
  EXPECT_THROW(level.command_go_around(), Error);
  Aircraft parked(model, RunwayPosition{0.7, 0.1, 0.0, 1.0}, m, env);
  EXPECT_THROW(parked.command_ils(a.loc, deg_to_rad(3.0), ft_to_m(50)), Error);
  EXPECT_FALSE(parked.ils_armed());
}

// An altitude command before the glide slope keeps the clearance (the controller's "maintain
// 2,000 until established"); the capture still happens.
TEST(IlsCommands, AltitudeBeforeCaptureKeepsTheClearance) {
  const perf::AircraftType& t = type("A320");
  const double m = mass_of(t, 0.5);
  const double cas = control::approach_schedule_cas_mps(t, test::global_params(), ft_to_m(3000), m);
  Arrival a(t, m, 0.0, 0.0, ft_to_m(2500), cas);
  a.ac.command_altitude(ft_to_m(2000));
  EXPECT_TRUE(a.ac.ils_armed());
  for (int i = 0; i < 2000 && a.ac.phase() == FlightPhase::airborne; ++i) a.tick();
  EXPECT_EQ(a.ac.phase(), FlightPhase::approach);
}

// The ideal flare distance along the runway, integrated numerically (independent of the closed
// form in landing.cpp): dx = V_G dt, dH = h_dot_d dt from H_f to the ground.
double integrated_flare_distance_m(double vg, double hf, double r_gs,
                                   double c0 = control::terminal::kFlareTouchdownRate_mps) {
  double H = hf, x = 0.0;
  const double dt = 1e-3;
  while (H > 0.0) {
    H += dt * control::flare_rate_mps(H, hf, r_gs, c0);
    x += vg * dt;
  }
  return x;
}

TEST(FlareLaw, SeedCoefficientsAndTouchdownAim) {
  const double gs = deg_to_rad(3.0), tch = ft_to_m(50.0);
  // From 100 ft tangent to 11 ft/s it is the seed's 0.001 H^2 - 0.2 H - 1 ft/s.
  for (double H : {0.0, 10.0, 37.0, 64.0, 100.0})
    EXPECT_NEAR(control::flare_rate_mps(ft_to_m(H), ft_to_m(100.0), ft_to_m(11.0), ft_to_m(1.0)),
                control::flare_rate_mps(ft_to_m(H)), 1e-12);
  // The seed's flare from 100 ft at its design speed (126 kt) floats to about 850 m, the far
  // edge of the touchdown zone (the observation): the closed form against integration.
  const double v126 = units::ft_to_m(11.0) / std::tan(gs);
  const double x_seed =
      tch / std::tan(gs) +
      integrated_flare_distance_m(v126, ft_to_m(100.0), ft_to_m(11.0), ft_to_m(1.0)) -
      ft_to_m(100.0) / std::tan(gs);
  EXPECT_GT(x_seed, 800.0);
  const double x_100 = tch / std::tan(gs) +
                       integrated_flare_distance_m(v126, ft_to_m(100.0), ft_to_m(11.0)) -
                       ft_to_m(100.0) / std::tan(gs);
  EXPECT_NEAR(control::flare_touchdown_distance_m(v126, gs, tch, ft_to_m(100.0)), x_100, 2.0);
  // The flare height puts the ideal touchdown at the aiming point for every approach speed of
  // the fleet (piston 60 kt to heavy jet 160 kt), starting 15-100 ft up.
  for (double kt : {60.0, 90.0, 126.0, 140.0, 160.0}) {
    SCOPED_TRACE(kt);
    const double vg = kt_to_mps(kt), r = vg * std::tan(gs);
    const double hf = control::flare_height_m(vg, gs, tch);
    EXPECT_GE(m_to_ft(hf), 15.0 - 1e-9);
    EXPECT_LE(m_to_ft(hf), 100.0 + 1e-9);
    const double x =
        tch / std::tan(gs) + integrated_flare_distance_m(vg, hf, r) - hf / std::tan(gs);
    if (m_to_ft(hf) < 100.0 - 1e-6) {
      EXPECT_NEAR(x, control::terminal::kTouchdownAim_m, 3.0);
    }
    EXPECT_GT(x, 300.0);
    EXPECT_LT(x, 600.0);
    // Tangent at H_f, c0 at the wheels.
    EXPECT_NEAR(control::flare_rate_mps(hf, hf, r), -r, 1e-12);
    EXPECT_NEAR(control::flare_rate_mps(0.0, hf, r), -control::terminal::kFlareTouchdownRate_mps,
                1e-12);
  }
}

}  // namespace
}  // namespace tgf

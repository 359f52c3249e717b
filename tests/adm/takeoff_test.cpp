// Take-off in fast time (seed 5.2.2 Regions 12-14, 10.1.2, 10.1.5, 12.11.1): ground roll, rotation,
// lift-off, initial climb to 400 ft at take-off thrust and flaps, gear up, flap retraction in
// order, climb to the cleared altitude, for a twin jet, a four-engine jet, a turboprop and the
// piston, at sea level ISA and at a 5,000 ft airport at ISA +20 K.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "adm/aircraft.h"
#include "adm/control/takeoff.h"
#include "core/error.h"
#include "fleet_support.h"
#include "tests/adm/seed_step.h"

namespace tgf {
namespace {

using units::ft_to_m;
using units::kt_to_mps;
using units::m_to_ft;
using units::mps_to_kt;

using test::kDt_s;

struct TakeoffRun {
  double roll_m = 0;          ///< threshold to lift-off
  double liftoff_cas_mps = 0;
  double v_r_mps = 0;
  double gear_up_agl_m = -1;  ///< height where the gear came up
  double worst_sink_mps = 0;  ///< most negative h_dot between lift-off and the cleared altitude
  bool flaps_in_order = true;
  bool clean = false;
  double reached_s = -1;      ///< time to the cleared altitude (within 100 ft)
  double min_cas_airborne_mps = 1e9;    ///< lowest CAS from lift-off until the flaps are clean
  bool retract_as_speed_builds = true;  ///< each flap step up at a higher CAS than the last
  std::string phases;         ///< the phase sequence, space separated
};

TakeoffRun take_off(const perf::AircraftType& t, double mass_kg, double elevation_m, double dT_K) {
  const AircraftModel model(t, test::global_params(), kDt_s);
  const dynamics::Environment env{nullptr, dT_K};
  const RunwayPosition rwy{units::deg_to_rad(40.6), units::deg_to_rad(-73.8), elevation_m,
                           units::deg_to_rad(220)};
  Aircraft ac(model, rwy, mass_kg, env);
  TakeoffRun r;
  r.v_r_mps = ac.rotation_speed_cas_mps();
  EXPECT_EQ(ac.phase(), FlightPhase::parked);
  EXPECT_TRUE(ac.on_ground());
  ac.step(env);  // parked: nothing moves before the clearance
  EXPECT_EQ(ac.state().tas_mps, 0.0);
  ac.command_takeoff();
  const double cleared = elevation_m + ft_to_m(6000);
  const earth::Geodetic start = ac.state().position;
  FlightPhase last = ac.phase();
  r.phases = to_string(last);
  int flaps_prev = control::flap_setting(ac.last_step().config);
  bool airborne = false;
  double last_retract_cas = 0.0;
  for (int i = 0; i < 2400; ++i) {  // 20 min
    const bool was_ground = ac.on_ground();
    const bool gear_before = ac.gear_down();
    ac.step(env);
    const auto& x = ac.state();
    if (ac.phase() != last) {
      last = ac.phase();
      r.phases += std::string(" ") + to_string(last);
    }
    if (was_ground && !ac.on_ground()) {
      airborne = true;
      r.liftoff_cas_mps = atmosphere::tas_to_cas(x.tas_mps, x.position.h_m, dT_K);
      const double dn = (x.position.lat_rad - start.lat_rad) * earth::meridian_radius_m(start.lat_rad);
      const double de = (x.position.lon_rad - start.lon_rad) *
                        earth::prime_vertical_radius_m(start.lat_rad) * std::cos(start.lat_rad);
      r.roll_m = std::hypot(dn, de);
    }
    if (gear_before && !ac.gear_down()) r.gear_up_agl_m = x.position.h_m - elevation_m;
    const int f = control::flap_setting(ac.last_step().config);
    if (f > flaps_prev || flaps_prev - f > 1) r.flaps_in_order = false;
    const double cas = atmosphere::tas_to_cas(x.tas_mps, x.position.h_m, dT_K);
    if (f < flaps_prev) {
      if (cas <= last_retract_cas) r.retract_as_speed_builds = false;
      last_retract_cas = cas;
    }
    flaps_prev = f;
    if (airborne && (f > 0 || ac.gear_down()))
      r.min_cas_airborne_mps = std::min(r.min_cas_airborne_mps, cas);
    if (std::getenv("TGF_TO_TRACE") && i % 4 == 0)
      std::printf(
          "t %.0f %s H %.0f ft cas %.1f vdes %.1f cfg %d gear %d T %.0f region %d cl %.3f gam "
          "%.1f\n",
          (i + 1) * kDt_s, to_string(ac.phase()), m_to_ft(x.position.h_m - elevation_m),
          mps_to_kt(cas), mps_to_kt(ac.last_step().speed_target), f, ac.gear_down(),
          ac.last_step().thrust_N, static_cast<int>(ac.last_step().region), ac.last_step().cl,
          units::rad_to_deg(x.gamma_rad));
    if (airborne && r.reached_s < 0) {
      r.worst_sink_mps = std::min(r.worst_sink_mps, x.tas_mps * std::sin(x.gamma_rad));
      if (std::abs(x.position.h_m - cleared) < ft_to_m(100)) r.reached_s = (i + 1) * kDt_s;
    }
  }
  r.clean = ac.config() == perf::Config::clean && !ac.gear_down();
  std::printf(
      "%s m=%.0f kg elev=%.0f ft dT=%.0f: V_R %.1f kt, lift-off %.1f kt after %.0f m, "
      "gear up at %.0f ft, worst sink %.2f m/s, lowest CAS in flight %.1f kt, cleared "
      "altitude after %.0f s; %s\n",
      t.code.c_str(), mass_kg, m_to_ft(elevation_m), dT_K, mps_to_kt(r.v_r_mps),
      mps_to_kt(r.liftoff_cas_mps), r.roll_m, m_to_ft(r.gear_up_agl_m), r.worst_sink_mps,
      mps_to_kt(r.min_cas_airborne_mps), r.reached_s, r.phases.c_str());
  return r;
}

const perf::AircraftType& type(const char* code) {
  const perf::AircraftType* t = test::fleet_type(code);
  if (t == nullptr) throw std::runtime_error(std::string("fleet type missing: ") + code);
  return *t;
}

// Bands for the ground roll at MTOW, sea level ISA. The type files' take-off length is the
// manufacturer's take-off field length at MTOW (A320: 2,090 m; B744: Boeing D6-58326-1 3.3,
// 3,320 m; AT72: ATR 72-600 fact sheet, 1,333 m); the all-engines ground roll is shorter than
// the field length, which adds the air distance to 35 ft and the 15 % margin of CS 25.113, so
// it lies between 40 % and 100 % of it. C172: Cessna 172S POH section 5, ground roll 960 ft
// (293 m) at 2,550 lb, sea level, ISA, flaps 0-10: band 200-400 m.
struct Case {
  const char* code;
  double roll_lo_m, roll_hi_m;
};
const Case kCases[] = {
    {"A320", 0.40 * 2090, 2090}, {"B744", 0.40 * 3320, 3320},
    {"AT72", 0.40 * 1333, 1333}, {"C172", 200, 400}};

class Takeoff : public ::testing::TestWithParam<Case> {};

TEST_P(Takeoff, SeaLevelAtMtow_Sec5_2_2) {
  const Case& c = GetParam();
  const perf::AircraftType& t = type(c.code);
  const TakeoffRun r = take_off(t, t.m_max_kg, 0.0, 0.0);
  EXPECT_GE(r.roll_m, c.roll_lo_m);
  EXPECT_LE(r.roll_m, c.roll_hi_m);
  // lift-off at V_R (5.48-5.52: Region 13 ends at V_IAS >= V_R), within one step's gain
  EXPECT_GE(r.liftoff_cas_mps, r.v_r_mps);
  EXPECT_LE(mps_to_kt(r.liftoff_cas_mps - r.v_r_mps), 3.0);
  EXPECT_NEAR(r.v_r_mps, control::rotation_speed_cas_mps(t, test::global_params(), t.m_max_kg),
              1e-9);
  EXPECT_EQ(r.phases, "takeoff_roll rotation initial_climb airborne");
  EXPECT_NEAR(m_to_ft(r.gear_up_agl_m), 400.0, 40.0);  // 10.1.5
  EXPECT_GT(r.worst_sink_mps, -0.3) << "sank after lift-off";
  EXPECT_TRUE(r.flaps_in_order);
  // No speed dip after lift-off (issue 10): the climb-out holds at least V_R (CS 25.107: V2,
  // the take-off safety speed, is above V_R) until the flaps are clean, and each flap step
  // comes at a higher speed than the one before (10.1.2, 12.11.1: accelerate to retract).
  EXPECT_GE(mps_to_kt(r.min_cas_airborne_mps), mps_to_kt(r.v_r_mps) - 1.0);
  EXPECT_TRUE(r.retract_as_speed_builds);
  EXPECT_TRUE(r.clean);
  EXPECT_GT(r.reached_s, 0.0) << "never reached 6,000 ft above the runway";
}

// A 5,000 ft airport at ISA +20 K: thinner air, less thrust, higher true speeds: a longer roll
// than at sea level ISA (physics), still inside the field length's 1.7 x (density altitude
// about 7,400 ft), and the same sequence.
TEST_P(Takeoff, HotAndHighRollsLonger) {
  const Case& c = GetParam();
  const perf::AircraftType& t = type(c.code);
  const double m = t.m_ref_kg;
  const TakeoffRun sl = take_off(t, m, 0.0, 0.0);
  const TakeoffRun hh = take_off(t, m, ft_to_m(5000), 20.0);
  EXPECT_GT(hh.roll_m, 1.15 * sl.roll_m);
  EXPECT_LT(hh.roll_m, 1.7 * c.roll_hi_m);
  EXPECT_EQ(hh.phases, "takeoff_roll rotation initial_climb airborne");
  EXPECT_GT(hh.worst_sink_mps, -0.3);
  EXPECT_TRUE(hh.flaps_in_order);
  EXPECT_GE(mps_to_kt(hh.min_cas_airborne_mps), mps_to_kt(hh.v_r_mps) - 1.0);
  EXPECT_TRUE(hh.retract_as_speed_builds);
  EXPECT_GT(hh.reached_s, 0.0);
}

INSTANTIATE_TEST_SUITE_P(OpenFleet, Takeoff, ::testing::ValuesIn(kCases),
                         [](const auto& p) { return std::string(p.param.code); });

// Region 13's closed form (L§8.2): 0 at V_R - 20 kt, C_LR at V_R, zero slope at V_R.
TEST(TakeoffLaws, RotationLiftProfile_Eq5_48_5_52) {
  const double vr = kt_to_mps(150), clr = 1.2;
  EXPECT_EQ(control::rotation_lift(vr - kt_to_mps(25), vr, clr), 0.0);
  EXPECT_NEAR(control::rotation_lift(vr - kt_to_mps(20), vr, clr), 0.0, 1e-12);
  EXPECT_NEAR(control::rotation_lift(vr - kt_to_mps(10), vr, clr), 0.75 * clr, 1e-12);
  EXPECT_NEAR(control::rotation_lift(vr, vr, clr), clr, 1e-12);
  const double d = 1e-4;
  EXPECT_NEAR((control::rotation_lift(vr, vr, clr) - control::rotation_lift(vr - d, vr, clr)) / d,
              0.0, 1e-3);
  // C_LR: lift equals weight at V_R at sea level
  perf::AircraftType t;
  t.wing_area_m2 = 100;
  const double cl = control::rotation_lift_coefficient(t, 50000, vr);
  EXPECT_NEAR(0.5 * units::kRho0_kgpm3 * vr * vr * t.wing_area_m2 * cl, 50000 * units::kG0_mps2,
              1e-6);
}

TEST(TakeoffLaws, TakeoffOnlyFromTheRunway) {
  const perf::AircraftType& t = type("A320");
  const AircraftModel model(t, test::global_params(), kDt_s);
  const dynamics::Environment env{};
  Aircraft airborne(model, test::level_state(ft_to_m(3000), kt_to_mps(250), t.m_ref_kg), env);
  EXPECT_THROW(airborne.command_takeoff(), Error);
  EXPECT_EQ(airborne.phase(), FlightPhase::airborne);
  Aircraft parked(model, RunwayPosition{0.7, 0.1, 0.0, 1.0}, t.m_ref_kg, env);
  EXPECT_THROW(parked.command_takeoff(ft_to_m(100)), Error);  // below 400 ft over the runway
  EXPECT_EQ(parked.phase(), FlightPhase::parked);
  EXPECT_THROW(Aircraft(model, RunwayPosition{0.7, 0.1, 0.0, 1.0}, 2 * t.m_max_kg, env), Error);
  parked.command_takeoff(ft_to_m(4000));
  EXPECT_EQ(parked.phase(), FlightPhase::takeoff_roll);
  EXPECT_THROW(parked.command_takeoff(), Error);  // already rolling
  parked.command_altitude(ft_to_m(5000));         // during the roll: the cleared altitude
  for (int i = 0; i < 400 && parked.phase() != FlightPhase::airborne; ++i) parked.step(env);
  ASSERT_EQ(parked.phase(), FlightPhase::airborne);
  EXPECT_EQ(parked.targets().h_m, ft_to_m(5000));
  EXPECT_STREQ(to_string(FlightPhase::rollout), "rollout");
}

}  // namespace
}  // namespace tgf

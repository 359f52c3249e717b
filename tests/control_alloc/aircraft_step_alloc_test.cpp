// Aircraft::step() does not allocate (STYLE.md 15, after Drake's LimitMalloc).
// tests/support/alloc_counter.cpp counts this binary's heap allocations.
#include <gtest/gtest.h>

#include "tests/support/alloc_counter.h"

#include <atomic>
#include <cstdlib>
#include <new>

#include "../adm/fleet_support.h"
#include "adm/guidance/route_guidance.h"

namespace {
using tgf::test::g_allocations;
}  // namespace

namespace tgf {
namespace {

const nav::LatLon kThreshold04L{units::deg_to_rad(40.622), units::deg_to_rad(-73.7856)};
constexpr double kCourse04L_deg = 31.1;

// An A320 level at `alt_ft` and `cas_kt`, `out_nm` before KJFK 04L's threshold on its extended
// centreline and `offset_nm` left of it, heading 30 degrees into the localizer.
dynamics::AircraftState short_final_state(const perf::AircraftType& type, double out_nm,
                                          double offset_nm, double alt_ft, double cas_kt) {
  dynamics::AircraftState x =
      test::level_state(units::ft_to_m(alt_ft), units::kt_to_mps(cas_kt), type.m_ref_kg);
  const nav::LatLon p = nav::rhumb_direct(
      nav::rhumb_direct(kThreshold04L, units::deg_to_rad(kCourse04L_deg + 180.0),
                        units::nm_to_m(out_nm)),
      units::deg_to_rad(kCourse04L_deg + 270.0), units::nm_to_m(offset_nm));
  x.position.lat_rad = p.lat_rad;
  x.position.lon_rad = p.lon_rad;
  x.psi_rad = units::deg_to_rad(kCourse04L_deg + 30.0);
  return x;
}

TEST(AircraftStep, StepDoesNotAllocate) {
  const perf::AircraftType* type = test::fleet_type("A320");
  if (!type)
    GTEST_FAIL() << "open fleet type A320 missing from " << TGF_SOURCE_DIR << "/config/aircraft";
  const AircraftModel model(*type, test::global_params(), 0.5);
  dynamics::Environment env;
  Aircraft ac(model,
              test::level_state(units::ft_to_m(10000), units::kt_to_mps(250), type->m_ref_kg), env);
  ac.command_altitude(units::ft_to_m(20000), units::fpm_to_mps(1500));
  ac.command_heading(units::deg_to_rad(200), control::TurnDirection::left);
  ac.command_speed_cas_mach(units::kt_to_mps(300), 0.78);
  const long before = g_allocations.load();
  for (int i = 0; i < 2000; ++i) ac.step(env);
  EXPECT_EQ(g_allocations.load() - before, 0);
}

// The take-off (ground roll, rotation, lift-off, initial climb, flap retraction) allocates
// nothing per step.
TEST(AircraftStep, TakeoffDoesNotAllocate) {
  const perf::AircraftType* type = test::fleet_type("A320");
  ASSERT_NE(type, nullptr) << "open fleet type A320 not found in " << TGF_SOURCE_DIR;
  const AircraftModel model(*type, test::global_params(), 0.5);
  dynamics::Environment env;
  Aircraft ac(model, RunwayPosition{0.709, -1.288, 4.0, 0.54}, type->m_ref_kg, env);
  ac.command_takeoff();
  const long before = g_allocations.load();
  for (int i = 0; i < 1200; ++i) ac.step(env);
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(ac.phase(), FlightPhase::airborne);
  EXPECT_EQ(ac.config(), perf::Config::clean);
}

// RouteGuidance on an ILS localizer (ILS beam error, ILS FTE, the capture and the runway heading
// past the threshold): the per-tick update allocates nothing (the beam profile is built by
// ils_approach, before the ticks).
TEST(AircraftStep, LocalizerGuidanceDoesNotAllocate) {
  const perf::AircraftType* type = test::fleet_type("A320");
  if (!type)
    GTEST_FAIL() << "open fleet type A320 missing from " << TGF_SOURCE_DIR << "/config/aircraft";
  const AircraftModel model(*type, test::global_params(), 0.5);
  dynamics::Environment env;
  const auto loc = guidance::make_localizer("KJFK/04L", kThreshold04L,
                                            units::deg_to_rad(kCourse04L_deg), 3680);
  Aircraft ac(model, short_final_state(*type, 8, 1.5, 3000, 180), env);
  guidance::NavConfig cfg;
  cfg.ils_error = true;
  cfg.fte = nav::FteKind::fms;
  cfg.source = guidance::NavSource::gps;
  guidance::RouteGuidance g(cfg, "ALLOC1", 0.5);
  g.update(ac, env);
  g.ils_approach(loc, units::deg_to_rad(kCourse04L_deg + 30.0));
  bool on = false;
  const long before = g_allocations.load();
  for (int i = 0; i < 1600; ++i) {
    g.update(ac, env);
    ac.step(env);
    on = on || g.on_localizer();
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(on);
  EXPECT_TRUE(g.manager().status().route_complete);  // flew past the threshold
}

// The whole ILS landing (glide-slope capture, Regions 9-11 with the glide-slope error on, the
// rollout to the removal speed) allocates nothing per tick; command_ils is between ticks.
TEST(AircraftStep, IlsLandingDoesNotAllocate) {
  const perf::AircraftType* type = test::fleet_type("A320");
  if (!type)
    GTEST_FAIL() << "open fleet type A320 missing from " << TGF_SOURCE_DIR << "/config/aircraft";
  const AircraftModel model(*type, test::global_params(), 0.5);
  dynamics::Environment env;
  const auto loc = guidance::make_localizer("KJFK/04L", kThreshold04L,
                                            units::deg_to_rad(kCourse04L_deg), 3680);
  Aircraft ac(model, short_final_state(*type, 9, 1.0, 2000, 170), env);
  guidance::NavConfig cfg;
  cfg.ils_error = true;
  guidance::RouteGuidance g(cfg, "ALLOC2", 0.5);
  g.update(ac, env);
  g.ils_approach(loc, units::deg_to_rad(kCourse04L_deg + 30.0));
  ac.command_ils(loc, loc.gs_angle_rad, loc.tch_m);
  bool approach = false, flare = false;
  const long before = g_allocations.load();
  for (int i = 0; i < 2400 && !ac.rollout_finished(); ++i) {
    g.update(ac, env);
    ac.step(env);
    approach = approach || ac.phase() == FlightPhase::approach;
    flare = flare || ac.phase() == FlightPhase::flare;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(approach);
  EXPECT_TRUE(flare);
  EXPECT_TRUE(ac.rollout_finished());
}

// Prepare for approach from high (seed 10.2: the approach guidance's crossing planner, energy
// manager and speed brakes, then the capture from below) allocates nothing per tick.
TEST(AircraftStep, HighIlsArrivalDoesNotAllocate) {
  const perf::AircraftType* type = test::fleet_type("A320");
  if (!type)
    GTEST_FAIL() << "open fleet type A320 missing from " << TGF_SOURCE_DIR << "/config/aircraft";
  const AircraftModel model(*type, test::global_params(), 0.5);
  dynamics::Environment env;
  const nav::LatLon thr{units::deg_to_rad(40.622), units::deg_to_rad(-73.7856)};
  const auto loc = guidance::make_localizer("KJFK/04L", thr, units::deg_to_rad(31.1), 3680);
  dynamics::AircraftState x =
      test::level_state(units::ft_to_m(9000), units::kt_to_mps(260), type->m_ref_kg);
  const nav::LatLon p = nav::rhumb_direct(thr, units::deg_to_rad(211.1), units::nm_to_m(28));
  x.position.lat_rad = p.lat_rad;
  x.position.lon_rad = p.lon_rad;
  x.psi_rad = units::deg_to_rad(31.1);
  Aircraft ac(model, x, env);
  guidance::RouteGuidance g(guidance::NavConfig{}, "ALLOC3", 0.5);
  g.update(ac, env);
  g.ils_approach(loc, units::deg_to_rad(31.1));
  ac.command_ils(loc, loc.gs_angle_rad, loc.tch_m);
  bool brakes = false, approach = false;
  const long before = g_allocations.load();
  for (int i = 0; i < 2400 && !approach; ++i) {
    g.update(ac, env);
    ac.step(env);
    brakes = brakes || ac.approach_speed_brakes();
    approach = ac.phase() == FlightPhase::approach;
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_TRUE(brakes);
  EXPECT_TRUE(approach);
}

}  // namespace
}  // namespace tgf

// The vertical guidance per tick (crossing planner, approach energy manager, the aircraft's
// vertical seam and the speed-limit schedule) does not allocate (STYLE.md 15).
#include <gtest/gtest.h>

#include "tests/support/alloc_counter.h"

#include <array>

#include "../adm/fleet_support.h"
#include "adm/atmosphere.h"
#include "adm/guidance/vertical/approach_energy.h"
#include "adm/guidance/vertical/crossing_planner.h"

namespace tgf {
namespace {

using test::g_allocations;

TEST(VerticalGuidance, PlannerSeamAndEnergyManagerDoNotAllocate) {
  const perf::AircraftType* type = test::fleet_type("A320");
  ASSERT_TRUE(type) << "open fleet type A320 not found";
  const AircraftModel model(*type, test::global_params(), 0.5);
  dynamics::Environment env;
  const double h0 = units::ft_to_m(35000);
  Aircraft ac(model, test::level_state(h0, atmosphere::mach_to_cas(0.78, h0), type->m_ref_kg), env);
  ac.set_speed_limit_rule({false});
  ac.command_speed_schedule();
  vertical::CrossingPlanner planner(*type, test::global_params());
  vertical::ApproachEnergyManager energy(*type, type->m_ref_kg);
  energy.set_state(vertical::ApproachState::prepare);
  std::array<vertical::PlannedFix, 3> fixes{{
      {1, units::nm_to_m(60), {vertical::AltitudeRestriction::at_or_below(units::ft_to_m(24000)), {}}},
      {2, units::nm_to_m(90),
       {vertical::AltitudeRestriction::window(units::ft_to_m(13000), units::ft_to_m(15000)),
        vertical::SpeedRestriction::cas(units::kt_to_mps(280))}},
      {3, units::nm_to_m(120), {vertical::AltitudeRestriction::at(units::ft_to_m(10000)), {}}},
  }};
  const long before = g_allocations.load();
  for (int i = 0; i < 4000; ++i) {
    const auto& x = ac.state();
    vertical::PlannerInput in;
    in.h_m = x.position.h_m;
    in.tas_mps = x.tas_mps;
    in.cas_mps = atmosphere::tas_to_cas(x.tas_mps, x.position.h_m);
    in.ground_speed_mps = x.tas_mps;
    in.mass_kg = x.mass_kg;
    in.descent_cas_mps = units::kt_to_mps(300);
    in.descent_mach = 0.78;
    in.fixes = fixes;
    ac.set_vertical(planner.step(in));
    ac.step(env);
    for (auto& f : fixes) f.distance_m -= x.tas_mps * 0.5;
    vertical::EnergyInputs e;
    e.tas_mps = x.tas_mps;
    e.cas_mps = in.cas_mps;
    e.h_above_runway_m = x.position.h_m;
    e.thrust_N = ac.last_step().thrust_N;
    e.drag_N = ac.last_step().thrust_N * 1.2;
    e.mass_kg = x.mass_kg;
    e.cl = ac.last_step().cl;
    e.x_raw_m = fixes[2].distance_m;
    e.target_tas_mps = units::kt_to_mps(140);
    energy.step(e, 0.5);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace tgf

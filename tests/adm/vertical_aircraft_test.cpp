// The aircraft's vertical guidance seam (Aircraft::set_vertical) and the speed-limit rule
// parameter (Aircraft::set_speed_limit_rule), closed loop with the open fleet (issue 11 items 1
// and 3).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "adm/atmosphere.h"
#include "adm/guidance/vertical/crossing_planner.h"
#include "core/error.h"
#include "fleet_support.h"

namespace tgf {
namespace {

using units::ft_to_m;
using units::kt_to_mps;
using units::m_to_ft;
using units::mps_to_kt;
using units::nm_to_m;

class VerticalSeam : public ::testing::Test {
 protected:
  void SetUp() override {
    type_ = test::fleet_type("A320");
    ASSERT_TRUE(type_) << "A320 not in the open fleet";
    model_ = std::make_unique<AircraftModel>(*type_, test::global_params(), 0.5);
  }
  const perf::AircraftType* type_ = nullptr;
  std::unique_ptr<AircraftModel> model_;
  dynamics::Environment env_;
};

TEST_F(VerticalSeam, BadTargetIsRefusedAndChangesNothing) {
  Aircraft ac(*model_, test::level_state(ft_to_m(20000), kt_to_mps(280), type_->m_ref_kg), env_);
  vertical::VerticalTarget v;
  v.active = true;
  v.h_m = std::nan("");
  EXPECT_THROW(ac.set_vertical(v), Error);
  v.h_m = type_->h_mo_m + 1000;
  EXPECT_THROW(ac.set_vertical(v), Error);
  v.h_m = ft_to_m(10000);
  v.vs_commanded = true;
  v.vs_mps = -3;
  EXPECT_THROW(ac.set_vertical(v), Error);
  EXPECT_FALSE(ac.vertical_target().active);
  // Inactive: the pilot's targets fly (the aircraft holds FL200).
  ac.set_vertical({});
  double t = 0;
  test::fly(ac, env_, 120, t, [](const test::Sample&) {});
  EXPECT_NEAR(m_to_ft(ac.state().position.h_m), 20000, 20);
}

// The planner fed each tick through the seam, a 50 kt tail wind: FL350 to 11,000 ft / 250 kt
// at a fix 160 nm ahead, met within 200 ft and 10 kt; afterwards the pilot's targets return.
TEST_F(VerticalSeam, PlannerThroughTheSeamMeetsTheRestriction) {
  const double h0 = ft_to_m(35000);
  const dynamics::WindField wind = dynamics::WindField::constant(std::numbers::pi, kt_to_mps(50));
  const dynamics::Environment env{&wind, 0.0};
  Aircraft ac(*model_, test::level_state(h0, atmosphere::mach_to_cas(0.78, h0), type_->m_ref_kg),
              env);
  ac.command_speed_cas_mach(kt_to_mps(290), 0.78);
  vertical::CrossingPlanner planner(*type_, test::global_params());
  std::array<vertical::PlannedFix, 1> fix{
      {{1, nm_to_m(160),
        {vertical::AltitudeRestriction::at(ft_to_m(11000)), vertical::SpeedRestriction::cas(kt_to_mps(250))}}}};
  double h_fix_ft = 0, cas_fix_kt = 0;
  for (int i = 0; i < 4 * 3600 * 2 && fix[0].distance_m > 0.0; ++i) {
    const auto& x = ac.state();
    const auto c = atmosphere::conditions(x.position.h_m);
    const double gs = x.tas_mps * std::cos(x.gamma_rad) + wind.at(x.position.h_m).north_mps;
    vertical::PlannerInput in;
    in.h_m = x.position.h_m;
    in.tas_mps = x.tas_mps;
    in.cas_mps = atmosphere::tas_to_cas(x.tas_mps, c);
    in.ground_speed_mps = gs;
    in.mass_kg = x.mass_kg;
    in.descent_cas_mps = kt_to_mps(290);
    in.descent_mach = 0.78;
    in.fixes = fix;
    ac.set_vertical(planner.step(in));
    ac.step(env);
    fix[0].distance_m -= gs * 0.5;
    h_fix_ft = m_to_ft(ac.state().position.h_m);
    cas_fix_kt = mps_to_kt(atmosphere::tas_to_cas(ac.state().tas_mps, ac.state().position.h_m));
  }
  EXPECT_LE(fix[0].distance_m, 0.0);
  EXPECT_NEAR(h_fix_ft, 11000, 200);
  EXPECT_NEAR(cas_fix_kt, 250, 10);
  EXPECT_DOUBLE_EQ(ac.targets().h_m, h0) << "the pilot's targets are kept";
}

// Rule on (default): a scheduled climb stays at 250 kt below 10,000 ft; off, it flies the
// type's APF climb CAS there (300 kt for the A320).
TEST_F(VerticalSeam, SpeedLimitRuleIsAParameterOfTheSchedule) {
  for (const bool on : {true, false}) {
    Aircraft ac(*model_, test::level_state(ft_to_m(6500), kt_to_mps(250), type_->m_ref_kg), env_);
    ac.set_speed_limit_rule({on});
    ac.command_speed_schedule();
    ac.command_altitude(ft_to_m(9500));
    double t = 0, max_kt = 0;
    test::fly(ac, env_, 600, t, [&](const test::Sample& s) { max_kt = std::max(max_kt, mps_to_kt(s.cas_mps)); });
    if (on) {
      EXPECT_LE(max_kt, 258.0) << "the climb's entry transient only";
      EXPECT_NEAR(mps_to_kt(test::sample_of(ac, env_, t).cas_mps), 250, 3.0);
    } else {
      EXPECT_NEAR(mps_to_kt(test::sample_of(ac, env_, t).cas_mps),
                  mps_to_kt(type_->average_speeds().v_cl1_cas_mps), 5.0);
    }
  }
}

}  // namespace
}  // namespace tgf

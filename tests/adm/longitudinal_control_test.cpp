// Open-loop rules of the longitudinal step: spool lag, limits and anti-windup, bumpless
// transfer, CVS speed brakes and break-outs, throttle per region.
// Seed 4.2, 5.1-5.3; spec/ch3-6-longitudinal.md §7.7, §9, §12.2-12.3, §14 E31, F33.
// The plant is frozen (constant measurements) so each rule is seen in isolation; the closed
// loop is tested in behaviour_test.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "adm/control/longitudinal_control.h"
#include "core/units.h"
#include "tests/adm/md80_support.h"

namespace tgf::control {
namespace {

using units::fpm_to_mps;
using units::ft_to_m;
using units::kt_to_mps;

using test::md80_like;

class LongitudinalStep : public ::testing::Test {
 protected:
  LongitudinalStep() : gains_(design_longitudinal_gains(md80_like(), ModalTargets{})) {
    in_.h_m = ft_to_m(10000);
    in_.tas_mps = kt_to_mps(290);
    in_.cas_mps = kt_to_mps(250);
    in_.mach = 0.44;
    in_.mass_kg = units::lb_to_kg(130000);
    in_.thrust_max_N = units::lbf_to_n(33700 * 0.8);
    in_.thrust_idle_N = 0.06 * in_.thrust_max_N;
    in_.drag_N = units::lbf_to_n(7000);
    in_.cl_max = 1.0;
    target_ = {in_.h_m, SpeedUnit::cas, in_.cas_mps, false, 0.0};
    initialise_longitudinal(s_, in_, 0.45, in_.drag_N, target_);
  }
  LongitudinalOutput step() { return longitudinal_step(gains_, params_, target_, in_, dt_, s_); }
  LongitudinalGains gains_;
  LongitudinalParams params_;
  LongitudinalInputs in_;
  LongitudinalTarget target_;
  LongitudinalState s_;
  double dt_ = 0.5;
};

TEST_F(LongitudinalStep, TrimmedStartIsRegion7AndHoldsTrim_Sec12_2) {
  const LongitudinalOutput o = step();
  EXPECT_EQ(o.region, Region::level);
  EXPECT_NEAR(o.cl, 0.45, 1e-12);
  EXPECT_NEAR(o.thrust_N, in_.drag_N, 1e-9);
}

// §14 F33: in every step |dT| <= T_max dt / k_lag; idle -> max reaches 95 % of the step after
// about 0.95 (1 - C_idle) k_lag (about 18 s for 20 s and C_idle = 0.06).
TEST_F(LongitudinalStep, SpoolLagLimitsThrustRate_Eq5_56) {
  initialise_longitudinal(s_, in_, 0.45, in_.thrust_idle_N, target_);
  target_.h_m += ft_to_m(5000);    // LOW
  target_.speed += kt_to_mps(30);  // SLOW: Region 1, full thrust
  double prev = in_.thrust_idle_N, t = 0, t95 = -1;
  const double step95 = in_.thrust_idle_N + 0.95 * (in_.thrust_max_N - in_.thrust_idle_N);
  for (int i = 0; i < 100; ++i) {
    const LongitudinalOutput o = step();
    t += dt_;
    EXPECT_EQ(o.region, Region::climb_accelerate);
    EXPECT_LE(std::abs(o.thrust_N - prev), in_.thrust_max_N * dt_ / params_.spool_time_s + 1e-6);
    if (t95 < 0 && o.thrust_N >= step95) t95 = t;
    prev = o.thrust_N;
  }
  EXPECT_NEAR(t95, 0.95 * (1 - 0.06) * 20.0, dt_);
  EXPECT_NEAR(prev, in_.thrust_max_N, 1e-6);
}

TEST_F(LongitudinalStep, PistonSpoolsIdleToMaxWithinTwoSeconds_Eq5_56) {
  params_.spool_time_s = spool_time_s(perf::EngineType::piston);
  initialise_longitudinal(s_, in_, 0.45, in_.thrust_idle_N, target_);
  target_.h_m += ft_to_m(5000);
  target_.speed += kt_to_mps(30);
  double thrust = 0;
  for (int i = 0; i < 4; ++i) thrust = step().thrust_N;  // 2 s
  EXPECT_NEAR(thrust, in_.thrust_max_N, 1e-6);
  EXPECT_EQ(spool_time_s(perf::EngineType::jet), 20.0);
  EXPECT_EQ(spool_time_s(perf::EngineType::turboprop), 5.0);
}

// L§12.3: C_L is clamped to [C_L,min, C_L,max] and the integrator does not wind up: when the
// error reverses, C_L leaves the limit at once.
TEST_F(LongitudinalStep, LiftCoefficientLimitedWithoutWindup_Sec12_3) {
  in_.cl_max = 0.5;
  in_.gamma_rad = -0.05;  // sinking fast while the law asks for level flight
  for (int i = 0; i < 200; ++i) EXPECT_LE(step().cl, 0.5 + 1e-12);
  EXPECT_NEAR(s_.cl_prev, 0.5, 1e-12);
  in_.gamma_rad = 0.05;  // now climbing: the law wants less lift
  const LongitudinalOutput o = step();
  EXPECT_LT(o.cl, 0.5 - 0.01);
  in_.gamma_rad = 0.3;  // zooming up: the law would push to negative lift; C_L,min = 0
  for (int i = 0; i < 50; ++i) EXPECT_GE(step().cl, params_.cl_min);
}

// L§12.2: on a region change the integrators take over the previous outputs.
TEST_F(LongitudinalStep, RegionChangeIsBumpless_Sec12_2) {
  target_.h_m += ft_to_m(3000);  // LOW, at speed: Region 6 (speed only, full thrust)
  const double cl_before = s_.cl_prev;
  const LongitudinalOutput o = step();
  EXPECT_EQ(o.region, Region::steady_climb);
  EXPECT_NEAR(o.cl, cl_before, 1e-9);  // ramp starts at the measured speed: no error yet
}

// §7.7 / §14 E31: dual CVS deploys the speed brakes when FAST (e_s < -10 kt), retracts them
// within 5 kt, and breaks out when still 15 kt fast with the brakes out.
TEST_F(LongitudinalStep, CvsSpeedBrakesAndBreakOut_Sec7_7) {
  target_.h_m -= ft_to_m(10000);
  target_.vs_commanded = true;
  target_.vs_mps = fpm_to_mps(4000);
  EXPECT_EQ(step().region, Region::cvs_dual);
  in_.cas_mps = target_.speed + kt_to_mps(11);  // FAST
  LongitudinalOutput o = step();
  EXPECT_EQ(o.region, Region::cvs_dual);
  EXPECT_EQ(o.spoiler_fraction, 1.0);
  in_.cas_mps = target_.speed + kt_to_mps(7);  // between 5 and 10 kt: keep them out
  EXPECT_EQ(step().spoiler_fraction, 1.0);
  in_.cas_mps = target_.speed + kt_to_mps(4);  // within SP_error / 2: retract
  EXPECT_EQ(step().spoiler_fraction, 0.0);
  in_.cas_mps = target_.speed + kt_to_mps(11);
  EXPECT_EQ(step().spoiler_fraction, 1.0);
  in_.cas_mps = target_.speed + kt_to_mps(16);  // 1.5 SP_error with brakes: break out
  o = step();
  EXPECT_FALSE(is_cvs(o.region));
  EXPECT_EQ(o.spoiler_fraction, 0.0);
  EXPECT_TRUE(s_.cvs_broken_out);
  target_.vs_mps = fpm_to_mps(3000);  // a new vertical command re-arms the CVS
  in_.cas_mps = target_.speed;
  EXPECT_EQ(step().region, Region::cvs_dual);
}

// §7.7: dual CVS that becomes SLOW (thrust cannot hold speed and rate) breaks out into a
// speed-controlled climb.
TEST_F(LongitudinalStep, CvsSlowBreaksOutIntoSpeedControlledClimb_Sec7_7) {
  target_.h_m += ft_to_m(10000);
  target_.vs_commanded = true;
  target_.vs_mps = fpm_to_mps(4000);
  EXPECT_EQ(step().region, Region::cvs_dual);
  in_.cas_mps = target_.speed - kt_to_mps(11);
  const Region r = step().region;
  EXPECT_TRUE(r == Region::climb_accelerate || r == Region::steady_climb) << region_name(r);
}

// [PROPOSED L§7.7] the CVS hands over to the plane where K_h,nom |e3| <= |h_dot_c|.
TEST_F(LongitudinalStep, CvsEndsWhereTheCaptureTakesOver_Sec7_7) {
  target_.vs_commanded = true;
  target_.vs_mps = fpm_to_mps(1000);
  target_.h_m = in_.h_m + ft_to_m(150);  // 7 x 150 = 1050 ft/min > 1000: still CVS
  EXPECT_EQ(step().region, Region::cvs_dual);
  target_.h_m = in_.h_m + ft_to_m(140);  // 980 ft/min: the plane's capture
  EXPECT_EQ(step().region, Region::level);
}

// The CVS rate is ramped at 200 ft/min/s from the current rate [PROPOSED L§7.7].
TEST_F(LongitudinalStep, CvsRateIsRamped_Sec7_7) {
  target_.h_m += ft_to_m(10000);
  target_.vs_commanded = true;
  target_.vs_mps = fpm_to_mps(1000);
  for (int i = 1; i <= 12; ++i) {
    step();
    EXPECT_NEAR(units::mps_to_fpm(s_.hdot_desired_mps), std::min(1000.0, 100.0 * i), 1e-6);
  }
}

// §14 D19 at the output: a preset-idle region drives the thrust to idle.
TEST_F(LongitudinalStep, SteadyDescentGoesToIdle_Table5_1) {
  target_.h_m -= ft_to_m(5000);  // HIGH, at speed: Region 3
  double thrust = 0;
  for (int i = 0; i < 100; ++i) {
    const LongitudinalOutput o = step();
    EXPECT_EQ(o.region, Region::steady_descent);
    thrust = o.thrust_N;
  }
  EXPECT_NEAR(thrust, in_.thrust_idle_N, 1e-6);
}

}  // namespace
}  // namespace tgf::control

// The named steps of longitudinal_step, each alone against the seed's rule it implements.
// Seed 5.1-5.3; spec/ch3-6-longitudinal.md §6.2-6.4, §7.4-7.7, §9, §12.2-12.3.
// Frozen plant: hand-built inputs and state, so each step's arithmetic is checked from the
// equation, not from another run of the law.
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

class LongitudinalSteps : public ::testing::Test {
 protected:
  LongitudinalSteps() : g_(design_longitudinal_gains(md80_like(), ModalTargets{})) {
    in_.h_m = ft_to_m(10000);
    in_.tas_mps = kt_to_mps(290);
    in_.cas_mps = kt_to_mps(250);
    in_.mach = 0.44;
    in_.mass_kg = units::lb_to_kg(130000);
    in_.thrust_max_N = units::lbf_to_n(33700 * 0.8);
    in_.thrust_idle_N = 0.06 * in_.thrust_max_N;
    in_.drag_N = units::lbf_to_n(7000);
    in_.cl_max = 1.0;
    t_ = {in_.h_m, SpeedUnit::cas, in_.cas_mps, false, 0.0};
    initialise_longitudinal(s_, in_, 0.45, in_.drag_N, t_);
  }
  LongitudinalMeasures measure() { return measure_errors(p_, t_, in_, dt_, s_); }
  LongitudinalGains g_;
  LongitudinalParams p_;
  LongitudinalInputs in_;
  LongitudinalTarget t_;
  LongitudinalState s_;
  double dt_ = 0.5;
};

// (5.41)-(5.44): e3 = h_c - h, e_s = V_c - V, h_dot = V sin(gamma); a new altitude resets K_h.
TEST_F(LongitudinalSteps, MeasureErrors_Eq5_41_5_44) {
  in_.gamma_rad = 0.02;
  t_.h_m += 300.0;
  t_.speed += 4.0;
  s_.kh.initialised = true;
  const LongitudinalMeasures m = measure();
  EXPECT_DOUBLE_EQ(m.e3_m, 300.0);
  EXPECT_DOUBLE_EQ(m.e_s, 4.0);
  EXPECT_DOUBLE_EQ(m.hdot_mps, in_.tas_mps * std::sin(0.02));
  EXPECT_DOUBLE_EQ(m.speed, in_.cas_mps);
  EXPECT_FALSE(s_.kh.initialised);  // new vertical command
  EXPECT_EQ(s_.h_c_prev_m, t_.h_m);
  // outside the altitude band the plane sees the plain speed error
  EXPECT_DOUBLE_EQ(m.e_plane, m.e_s);
  // (5.40) filtered energy rate: first-order lag with tau = 5 s, dt = 0.5 s
  const double edot = units::kG0_mps2 * m.hdot_mps;  // V constant: V_dot = 0
  EXPECT_NEAR(s_.edot_filtered, edot * dt_ / capture::kEnergyFilterTau_s, 1e-9);
  // Mach governs: the speed is the Mach number
  t_.unit = SpeedUnit::mach;
  t_.speed = 0.46;
  EXPECT_NEAR(measure().e_s, 0.02, 1e-12);
}

// Table 5.1 / L§7.5: LOW and SLOW is Region 1; HIGH and at speed is Region 3; the CVS runs
// while K_h,nom |e3| > |h_dot_c| (L§7.7) and starts dual when at speed.
TEST_F(LongitudinalSteps, SelectRegion_Table5_1) {
  t_.h_m += ft_to_m(2000);
  t_.speed += kt_to_mps(20);
  EXPECT_EQ(select_region(measure(), t_, s_), Region::climb_accelerate);
  t_ = {in_.h_m - ft_to_m(2000), SpeedUnit::cas, in_.cas_mps, false, 0.0};
  EXPECT_EQ(select_region(measure(), t_, s_), Region::steady_descent);
  t_.vs_commanded = true;
  t_.vs_mps = fpm_to_mps(1000);  // 7 x 2000 = 14000 ft/min > 1000
  EXPECT_EQ(select_region(measure(), t_, s_), Region::cvs_dual);
  t_.h_m = in_.h_m - ft_to_m(100);  // 700 ft/min < 1000: the plane's capture
  EXPECT_EQ(select_region(measure(), t_, s_), Region::level);
  // dual CVS that becomes FAST asks for the speed brakes (L§7.7)
  s_.region = Region::cvs_dual;
  t_.h_m = in_.h_m - ft_to_m(5000);
  t_.speed = in_.cas_mps - kt_to_mps(11);
  EXPECT_EQ(select_region(measure(), t_, s_), Region::cvs_dual);
  EXPECT_TRUE(s_.speed_brakes);
}

// L§12.2: a ramp region starts its desired speed at the measured speed; the rate ramp at the
// measured h_dot; K_h resets outside 2, 5, 7; CAS <-> Mach restarts the ramp.
TEST_F(LongitudinalSteps, EnterRegionRestartsRamps_Sec12_2) {
  s_.speed_desired = 0.0;
  s_.vs_desired_mps = 99.0;
  s_.kh.initialised = true;
  s_.cvs_timer_s = 7.0;
  in_.gamma_rad = 0.01;
  const LongitudinalMeasures m = measure();
  enter_region(Region::steady_climb, Region::climb_accelerate, m, t_, dt_, s_);
  EXPECT_DOUBLE_EQ(s_.speed_desired, in_.cas_mps);
  EXPECT_FALSE(s_.kh.initialised);
  EXPECT_DOUBLE_EQ(s_.cvs_timer_s, dt_);  // restarted, then this step counted
  enter_region(Region::climb_accelerate, Region::steady_climb, m, t_, dt_, s_);
  EXPECT_DOUBLE_EQ(s_.vs_desired_mps, m.hdot_mps);
  // staying in a region keeps the ramp where it is
  s_.speed_desired = 1.0;
  enter_region(Region::steady_climb, Region::steady_climb, m, t_, dt_, s_);
  EXPECT_DOUBLE_EQ(s_.speed_desired, 1.0);
  // ... unless the governing unit changes
  t_.unit = SpeedUnit::mach;
  enter_region(Region::steady_climb, Region::steady_climb, measure(), t_, dt_, s_);
  EXPECT_DOUBLE_EQ(s_.speed_desired, in_.mach);
  EXPECT_EQ(s_.ramp_unit, SpeedUnit::mach);
}

// (5.36): the desired speed moves toward the command at no more than 1 kt/s and never past it;
// not in a speed-only-free region, not on the step the ramp starts.
TEST_F(LongitudinalSteps, DesiredSpeedRamp_Eq5_36) {
  t_.speed = in_.cas_mps + kt_to_mps(20);
  const LongitudinalMeasures m = measure();
  s_.speed_desired = in_.cas_mps;
  desired_speed_step(p_, Region::steady_climb, Region::climb_accelerate, m, t_, dt_, s_);
  EXPECT_DOUBLE_EQ(s_.speed_desired, in_.cas_mps);  // ramp starts this step: stays
  double prev = s_.speed_desired;
  for (int i = 0; i < 200; ++i) {
    desired_speed_step(p_, Region::steady_climb, Region::steady_climb, m, t_, dt_, s_);
    EXPECT_GE(s_.speed_desired, prev - 1e-12);
    EXPECT_LE(s_.speed_desired - prev, capture::kCasRamp_mps2 * dt_ + 1e-9);
    EXPECT_LE(s_.speed_desired, t_.speed + 1e-9);
    prev = s_.speed_desired;
  }
  EXPECT_NEAR(s_.speed_desired, t_.speed, kt_to_mps(0.5));
  s_.speed_desired = 5.0;
  desired_speed_step(p_, Region::climb_accelerate, Region::climb_accelerate, m, t_, dt_, s_);
  EXPECT_DOUBLE_EQ(s_.speed_desired, 5.0);  // Region 1 has no speed ramp
}

// (5.34) K_h capture in Region 7 at nominal K_h = 7/min; (5.46) energy share in Region 1;
// Region 55 floor of 500 ft/min; 0 in a speed-only region.
TEST_F(LongitudinalSteps, DesiredAltitudeRate_Eq5_34_5_46) {
  t_.h_m += 15.0;  // inside 70 ft: nominal K_h (at once with dt = 0, Figure 5.3)
  LongitudinalMeasures m = measure();
  EXPECT_NEAR(desired_altitude_rate(Region::level, m, in_, 0.0, s_),
              capture::kKhNominal_per_s * 15.0, 1e-9);
  EXPECT_NEAR(s_.hdot_desired_mps, capture::kKhNominal_per_s * 15.0, 1e-9);
  EXPECT_EQ(desired_altitude_rate(Region::steady_climb, m, in_, dt_, s_), 0.0);
  // Region 55 (LOW and FAST): K_h = 1/min e3, at least 500 ft/min; ramped from h_dot (0 here)
  s_.vs_desired_mps = fpm_to_mps(500);
  EXPECT_NEAR(desired_altitude_rate(Region::climb_decelerate, m, in_, dt_, s_), fpm_to_mps(500),
              1e-9);
  // Region 1: (T - D) V / (m g (1 + ER)), reached through the 200 ft/min/s ramp
  s_.thrust_prev_N = in_.thrust_max_N;
  const double share = (in_.thrust_max_N - in_.drag_N) * in_.tas_mps /
                       (in_.mass_kg * units::kG0_mps2 * (1.0 + plane::kEnergyRatioRegion1));
  s_.vs_desired_mps = share - 0.1;
  EXPECT_NEAR(desired_altitude_rate(Region::climb_accelerate, m, in_, dt_, s_), share, 1e-9);
}

// (5.29) altitude-rate law: C_L = k_p e + I, I += k_i e dt; entry from a non-K_h region takes
// I = C_L,prev (bumpless, L§12.2). (5.30) speed-only law with -k_b h_dot in the feedback path.
TEST_F(LongitudinalSteps, LiftCoefficientLaw_Eq5_29_5_30) {
  const LongitudinalMeasures m = measure();
  s_.cl_prev = 0.5;
  const double hd = 1.0;  // h_dot = 0: e = 1 m/s
  const double cl =
      lift_coefficient_law(g_, Region::climb_accelerate, Region::steady_climb, hd, m,
                           SpeedUnit::cas, dt_, s_);
  EXPECT_NEAR(s_.cl_integrator, 0.5 + g_.hdot.ki_hdot * 1.0 * dt_, 1e-12);
  EXPECT_NEAR(cl, g_.hdot.kp_hdot * 1.0 + s_.cl_integrator, 1e-12);
  // speed-only (Region 6): desired speed 2 m/s above the measured one
  s_.speed_desired = m.speed + 2.0;
  s_.cl_prev = 0.4;
  const SpeedOnlyGains& k = g_.speed_cas;
  const double cl6 = lift_coefficient_law(g_, Region::steady_climb, Region::climb_accelerate, 0.0,
                                          m, SpeedUnit::cas, dt_, s_);
  EXPECT_NEAR(cl6, k.kp * 2.0 + 0.4 + k.ki * 2.0 * dt_, 1e-12);
  EXPECT_LT(cl6, 0.4);  // too slow: less lift (nose down) to accelerate
}

// (5.33) dual law thrust PI with mass-scaled gains; otherwise the region's preset throttle.
TEST_F(LongitudinalSteps, ThrustLaw_Eq5_33_Table5_1) {
  const LongitudinalMeasures m = measure();
  ThrustDemand d =
      thrust_law(g_, p_, Region::climb_accelerate, Region::level, m, in_, SpeedUnit::cas, dt_, s_);
  EXPECT_FALSE(d.feedback);
  EXPECT_EQ(d.thrust_N, in_.thrust_max_N);
  d = thrust_law(g_, p_, Region::steady_descent, Region::level, m, in_, SpeedUnit::cas, dt_, s_);
  EXPECT_EQ(d.thrust_N, in_.thrust_idle_N);
  // Region 7 entered from 3: I_T takes the previous thrust, then integrates the speed error
  s_.thrust_prev_N = 20000.0;
  s_.speed_desired = m.speed + 1.0;
  const double sc = thrust_gain_scale(g_, in_.mass_kg);
  d = thrust_law(g_, p_, Region::level, Region::steady_descent, m, in_, SpeedUnit::cas, dt_, s_);
  EXPECT_TRUE(d.feedback);
  EXPECT_NEAR(s_.thrust_integrator, 20000.0 + g_.dual_cas.ki_thrust * sc * 1.0 * dt_, 1e-9);
  EXPECT_NEAR(d.thrust_N, g_.dual_cas.kp_thrust * sc * 1.0 + s_.thrust_integrator, 1e-9);
  EXPECT_GT(d.thrust_N, 20000.0);  // slow: more thrust
}

// L§12.3 and (5.56): C_L clamped with back-calculation; thrust rate <= T_max dt / k_lag,
// inside [idle, max]; the feedback integrator takes the clipped part.
TEST_F(LongitudinalSteps, LimitsAndAntiWindup_Sec12_3_Eq5_56) {
  s_.cl_integrator = 1.3;
  s_.thrust_prev_N = in_.thrust_idle_N;
  s_.thrust_integrator = 5.0 * in_.thrust_max_N;
  const LimitedControls u =
      apply_limits(p_, in_, 1.4, {5.0 * in_.thrust_max_N, true}, dt_, s_);
  EXPECT_EQ(u.cl, in_.cl_max);
  EXPECT_NEAR(s_.cl_integrator, 1.3 - 0.4, 1e-12);
  const double dT = in_.thrust_max_N * dt_ / p_.spool_time_s;
  EXPECT_NEAR(u.thrust_N, in_.thrust_idle_N + dT, 1e-9);
  EXPECT_NEAR(s_.thrust_integrator, u.thrust_N, 1e-6);  // wound back to the flown thrust
  const LimitedControls lo = apply_limits(p_, in_, -0.2, {-1.0, false}, 100.0, s_);
  EXPECT_EQ(lo.cl, p_.cl_min);
  EXPECT_EQ(lo.thrust_N, in_.thrust_idle_N);  // never below idle
}

// L§7.7: brakes stay out only in a CVS; the idle-CVS clock runs while the energy still rises
// and restarts on a region entry.
TEST_F(LongitudinalSteps, SpeedBrakes_Sec7_7) {
  s_.speed_brakes = true;
  s_.edot_filtered = 1.0;
  EXPECT_EQ(speed_brake_step(Region::cvs_idle, false, dt_, s_), 1.0);
  EXPECT_EQ(speed_brake_step(Region::cvs_idle, false, dt_, s_), 1.0);
  EXPECT_DOUBLE_EQ(s_.brake_timer_s, 2 * dt_);
  EXPECT_EQ(speed_brake_step(Region::cvs_dual, true, dt_, s_), 1.0);
  EXPECT_DOUBLE_EQ(s_.brake_timer_s, dt_);
  s_.edot_filtered = -1.0;  // energy falling: the clock stops
  speed_brake_step(Region::cvs_idle, false, dt_, s_);
  EXPECT_EQ(s_.brake_timer_s, 0.0);
  EXPECT_EQ(speed_brake_step(Region::steady_descent, true, dt_, s_), 0.0);
  EXPECT_FALSE(s_.speed_brakes);
}

}  // namespace
}  // namespace tgf::control

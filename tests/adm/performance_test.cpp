// Pure-function tests of the BADA 3 performance model (performance.h) on synthetic coefficients:
// the digest's numbers (spec/ch2-dynamics.md 17.5) and the BADA 3.12 manual's formulas worked by
// hand. The model against EUROCONTROL's own tables is in ptf_golden_test.cpp.

#include <gtest/gtest.h>

#include <cmath>

#include "adm/atmosphere.h"
#include "adm/performance/performance.h"
#include "tests/adm/reference_units.h"

namespace {
using namespace tgf;
using perf::Config;

using test::kFt;  // independent of units.h (reference_units.h)
using test::kKt;
constexpr double kG0 = 9.80665;

// A synthetic twin jet in SI, with the digest's engine coefficients (17.5).
perf::AircraftType synthetic_jet() {
  perf::AircraftType t;
  t.code = "TEST";
  t.engine_type = perf::EngineType::jet;
  t.m_ref_kg = 60000;
  t.m_min_kg = 40000;
  t.m_max_kg = 75000;
  t.vmo_cas_mps = 340 * kKt;
  t.mmo = 0.82;
  t.h_mo_m = 39000 * kFt;
  t.h_max_m = 35000 * kFt;
  t.gt_m_per_K = -40 * kFt;
  t.gw_m_per_kg = 0.3 * kFt;
  t.wing_area_m2 = 120;
  t.clbo = 1.5;
  t.k_buffet = 0.9;
  const double vs[5] = {150, 130, 125, 115, 110};
  const double cd0[5] = {0.025, 0.0, 0.0, 0.045, 0.08};
  const double cd2[5] = {0.045, 0.0, 0.0, 0.043, 0.037};
  for (int i = 0; i < 5; ++i) {
    t.config[static_cast<std::size_t>(i)] = {vs[i] * kKt, cd0[i], cd2[i], cd0[i] != 0.0};
  }
  t.gear_cd0 = 0.02;
  t.spoiler_cd2 = 0.01;
  t.spoiler_cd0 = 0.03;
  t.ctc = {1.0e5, 5.0e4 * kFt, 1.0e-10 / (kFt * kFt), 0.0, 0.0};
  t.ctdes_low = 0.05;
  t.ctdes_high = 0.01;
  t.hp_des_m = 5000 * kFt;
  t.ctdes_app = 0.15;
  t.ctdes_ld = 0.3;
  t.cf1 = 0.7 / 60.0 / 1000.0;  // 0.7 kg/(min kN)
  t.cf2 = 1000 * kKt;
  t.cf3 = 10.0 / 60.0;  // 10 kg/min
  t.cf4 = 80000 * kFt;
  t.cfcr = 0.95;
  perf::ProcedureSpeeds s;
  s.v_cl1_cas_mps = 290 * kKt;
  s.v_cl2_cas_mps = 300 * kKt;
  s.m_cl = 0.78;
  s.v_cr1_cas_mps = 260 * kKt;
  s.v_cr2_cas_mps = 280 * kKt;
  s.m_cr = 0.78;
  s.m_des = 0.78;
  s.v_des2_cas_mps = 300 * kKt;
  s.v_des1_cas_mps = 240 * kKt;
  t.speeds = {s, s, s};
  return t;
}

const perf::GlobalParams kG{};

TEST(Performance, JetMaxClimbThrustMatchesDigest) {
  const auto t = synthetic_jet();
  EXPECT_NEAR(perf::max_climb_thrust_N(t, 0.0, 100.0, 0.0), 100000.0, 1e-6);
  EXPECT_NEAR(perf::max_climb_thrust_N(t, 10000 * kFt, 100.0, 0.0), 81000.0, 1e-6);
  EXPECT_NEAR(perf::max_climb_thrust_N(t, 35000 * kFt, 100.0, 0.0), 42250.0, 1e-6);
  EXPECT_NEAR(perf::max_cruise_thrust_N(t, kG, 35000 * kFt, 100.0, 0.0), 0.95 * 42250.0, 1e-6);
}

TEST(Performance, TemperatureCorrectionOfThrustIsClippedToForty) {
  auto t = synthetic_jet();
  t.ctc[3] = 10.0;                                                             // C_Tc4 [K]
  t.ctc[4] = 0.01;                                                             // C_Tc5 [1/K]
  EXPECT_NEAR(perf::max_climb_thrust_N(t, 0.0, 100.0, 5.0), 100000.0, 1e-6);   // below C_Tc4
  EXPECT_NEAR(perf::max_climb_thrust_N(t, 0.0, 100.0, 30.0), 80000.0, 1e-6);   // 1 - 0.2
  EXPECT_NEAR(perf::max_climb_thrust_N(t, 0.0, 100.0, 100.0), 60000.0, 1e-6);  // clipped 0.4
  t.ctc[4] = -0.01;  // a negative C_Tc5 counts as 0
  EXPECT_NEAR(perf::max_climb_thrust_N(t, 0.0, 100.0, 30.0), 100000.0, 1e-6);
}

TEST(Performance, TurbopropAndPistonThrustLawsAndTheirLowSpeedGuard) {
  auto tp = synthetic_jet();
  tp.engine_type = perf::EngineType::turboprop;
  tp.ctc = {4.0e6 * kKt, 40000 * kFt, 2500.0, 0.0, 0.0};  // N kt, ft, N
  // 200 kt at 10000 ft: 4e6/200 (1 - 0.25) + 2500 = 17500 N.
  EXPECT_NEAR(perf::max_climb_thrust_N(tp, 10000 * kFt, 200 * kKt, 0.0), 17500.0, 1e-6);
  const double t0 = perf::max_climb_thrust_N(tp, 0.0, 0.0, 0.0);
  EXPECT_TRUE(std::isfinite(t0));
  EXPECT_DOUBLE_EQ(t0, perf::max_climb_thrust_N(tp, 0.0, perf::kThrustLawMinTas_mps, 0.0));
  auto pi = synthetic_jet();
  pi.engine_type = perf::EngineType::piston;
  pi.ctc = {1000.0, 25000 * kFt, 9000 * kKt, 0.0, 0.0};  // N, ft, N kt
  // 100 kt at 5000 ft: 1000 (1 - 0.2) + 9000/100 = 890 N.
  EXPECT_NEAR(perf::max_climb_thrust_N(pi, 5000 * kFt, 100 * kKt, 0.0), 890.0, 1e-6);
  EXPECT_TRUE(std::isfinite(perf::max_climb_thrust_N(pi, 0.0, 0.0, 0.0)));
}

TEST(Performance, DescentThrustByAltitudeAndConfiguration) {
  auto t = synthetic_jet();
  const double v = 150.0;
  const double h_low = 2000 * kFt, h_high = 12000 * kFt;
  const double tmax_low = perf::max_climb_thrust_N(t, h_low, v, 0.0);
  const double tmax_high = perf::max_climb_thrust_N(t, h_high, v, 0.0);
  // Complete AP/LD data: hp_des 5000 ft is raised to H_max,app = 8000 ft.
  EXPECT_NEAR(perf::descent_thrust_altitude_m(t, kG), 8000 * kFt, 1e-9);
  EXPECT_NEAR(perf::descent_thrust_N(t, kG, h_high, v, 0.0, Config::clean), 0.01 * tmax_high, 1e-9);
  EXPECT_NEAR(perf::descent_thrust_N(t, kG, h_low, v, 0.0, Config::clean), 0.05 * tmax_low, 1e-9);
  EXPECT_NEAR(perf::descent_thrust_N(t, kG, h_low, v, 0.0, Config::approach), 0.15 * tmax_low,
              1e-9);
  EXPECT_NEAR(perf::descent_thrust_N(t, kG, h_low, v, 0.0, Config::landing), 0.3 * tmax_low, 1e-9);
  // Without a gear increment the data are not complete: hp_des stays 5000 ft.
  t.gear_cd0 = 0.0;
  EXPECT_NEAR(perf::descent_thrust_altitude_m(t, kG), 5000 * kFt, 1e-9);
  const double h_6000 = 6000 * kFt;
  EXPECT_NEAR(perf::descent_thrust_N(t, kG, h_6000, v, 0.0, Config::landing),
              0.01 * perf::max_climb_thrust_N(t, h_6000, v, 0.0), 1e-9);
}

TEST(Performance, DragPolarShapeGearSpoilerAndCleanFallback) {
  auto t = synthetic_jet();
  // C_L = 0 gives C_D0; the polar is symmetric in C_L (digest 17.5).
  EXPECT_DOUBLE_EQ(perf::drag_coefficient(t, Config::clean, 0.0, false, 0.0), 0.025);
  EXPECT_DOUBLE_EQ(perf::drag_coefficient(t, Config::clean, 0.5, false, 0.0),
                   perf::drag_coefficient(t, Config::clean, -0.5, false, 0.0));
  EXPECT_NEAR(perf::drag_coefficient(t, Config::clean, 0.5, false, 0.0), 0.025 + 0.045 * 0.25,
              1e-15);
  // TO and IC fly the clean polar; approach and landing their own; gear and spoiler add.
  EXPECT_DOUBLE_EQ(perf::drag_coefficient(t, Config::takeoff, 0.5, false, 0.0),
                   perf::drag_coefficient(t, Config::clean, 0.5, false, 0.0));
  EXPECT_NEAR(perf::drag_coefficient(t, Config::approach, 1.0, false, 0.0), 0.045 + 0.043, 1e-15);
  EXPECT_NEAR(perf::drag_coefficient(t, Config::landing, 1.0, true, 0.0), 0.08 + 0.02 + 0.037,
              1e-15);
  EXPECT_NEAR(perf::drag_coefficient(t, Config::clean, 1.0, false, 0.5),
              0.025 + 0.015 + (0.045 + 0.005), 1e-15);
  // A type without approach/landing data uses the clean polar everywhere.
  t.config[3] = {115 * kKt, 0.0, 0.0, false};
  t.config[4] = {110 * kKt, 0.0, 0.0, false};
  t.gear_cd0 = 0.0;
  EXPECT_FALSE(perf::has_high_lift_polars(t));
  EXPECT_DOUBLE_EQ(perf::drag_coefficient(t, Config::landing, 0.7, true, 0.0),
                   perf::drag_coefficient(t, Config::clean, 0.7, false, 0.0));
  // Forces: C_L = 2 m g / (rho V^2 S), D = 0.5 rho V^2 S C_D.
  EXPECT_NEAR(perf::lift_coefficient(t, 60000, 100.0, 1.0), 2 * 60000 * kG0 / (1e4 * 120), 1e-12);
  EXPECT_NEAR(perf::drag_N(t, 0.05, 100.0, 1.0), 0.5 * 1e4 * 120 * 0.05, 1e-9);
}

TEST(Performance, JetFuelFlowMatchesDigest) {
  const auto t = synthetic_jet();
  const double v = 450 * kKt, h = 35000 * kFt;
  // eta = 0.7 (1 + 450/1000) = 1.015 kg/(min kN); at 40 kN, 40.6 kg/min.
  EXPECT_NEAR(perf::nominal_fuel_flow_kgps(t, 40000.0, v) * 60.0, 40.6, 1e-9);
  // f_min = 10 (1 - 35000/80000) = 5.625 kg/min, and it floors the climb and approach flows.
  EXPECT_NEAR(perf::minimum_fuel_flow_kgps(t, h) * 60.0, 5.625, 1e-9);
  EXPECT_NEAR(perf::fuel_flow_kgps(t, perf::ThrustMode::climb, Config::clean, 1000.0, v, h) * 60,
              5.625, 1e-9);
  EXPECT_NEAR(perf::fuel_flow_kgps(t, perf::ThrustMode::climb, Config::clean, 40000.0, v, h) * 60,
              40.6, 1e-9);
  EXPECT_NEAR(perf::fuel_flow_kgps(t, perf::ThrustMode::cruise, Config::clean, 40000.0, v, h) * 60,
              40.6 * 0.95, 1e-9);
  EXPECT_NEAR(perf::fuel_flow_kgps(t, perf::ThrustMode::descent, Config::clean, 40000.0, v, h) * 60,
              5.625, 1e-9);
  EXPECT_NEAR(
      perf::fuel_flow_kgps(t, perf::ThrustMode::descent, Config::approach, 40000.0, v, h) * 60,
      40.6, 1e-9);
}

TEST(Performance, TurbopropAndPistonFuelLaws) {
  auto tp = synthetic_jet();
  tp.engine_type = perf::EngineType::turboprop;
  // C_f1 = 3.5 kg/(min kN) per 1000 kt, C_f2 = 2000 kt: at 200 kt
  // eta = 3.5 (1 - 0.1) 0.2 = 0.63 kg/(min kN); at 20 kN: 12.6 kg/min.
  tp.cf1 = 3.5 / 60.0 / 1000.0 / (1000 * kKt);
  tp.cf2 = 2000 * kKt;
  EXPECT_NEAR(perf::nominal_fuel_flow_kgps(tp, 20000.0, 200 * kKt) * 60, 12.6, 1e-9);
  auto pi = synthetic_jet();
  pi.engine_type = perf::EngineType::piston;
  pi.cf1 = 0.5 / 60.0;
  pi.cf3 = 0.3 / 60.0;
  EXPECT_NEAR(perf::nominal_fuel_flow_kgps(pi, 1234.0, 50.0) * 60, 0.5, 1e-12);
  EXPECT_NEAR(perf::minimum_fuel_flow_kgps(pi, 3000.0) * 60, 0.3, 1e-12);
  EXPECT_NEAR(
      perf::fuel_flow_kgps(pi, perf::ThrustMode::descent, Config::landing, 500.0, 30.0, 0.0) * 60,
      0.3, 1e-12);
}

// The buffet Mach in closed form (issue 12) against the root found by bisection in long double
// (no iteration shared with the code under test), over the whole range of depths x = a / a_max.
TEST(Performance, BuffetMachClosedFormMatchesBisectionOverEveryDepth) {
  auto t = synthetic_jet();
  for (const double k : {0.3, 0.9, 2.2}) {
    for (const double clbo : {0.8, 1.4, 1.9}) {
      t.k_buffet = k;
      t.clbo = clbo;
      const long double s = clbo / (3.0L * k), a_max = 4.0L * k * s * s * s;
      for (double x = 0.001; x < 1.0; x += 0.0037) {
        const long double a = x * a_max;
        // a = m g0 / (S p 0.7/nz): the pressure that gives this a at 60 t
        const double p = static_cast<double>(60000.0L * kG0 / (t.wing_area_m2 * a * 0.7L / 1.2L));
        const long double a_used = 60000.0L * kG0 / (t.wing_area_m2 * p * (0.7L / 1.2L));
        long double lo = 0.0L, hi = 2.0L * s;
        for (int i = 0; i < 200; ++i) {
          const long double m = 0.5L * (lo + hi);
          ((k * m - clbo) * m * m + a_used > 0.0L ? lo : hi) = m;
        }
        const double expected = static_cast<double>(0.5L * (lo + hi));
        const double got = perf::low_speed_buffet_mach(t, 60000.0, p);
        // Near x = 1 the root is a double root: its condition number grows as 1/sqrt(1 - x).
        const double tol = x < 0.99 ? 1e-13 : 1e-9;
        ASSERT_NEAR(got / expected, 1.0, tol) << "k " << k << " clbo " << clbo << " x " << x;
      }
      // beyond the deepest point no root: NaN
      const double p_low = static_cast<double>(60000.0L * kG0 / (t.wing_area_m2 * 1.01L * a_max * 0.7L / 1.2L));
      EXPECT_TRUE(std::isnan(perf::low_speed_buffet_mach(t, 60000.0, p_low)));
    }
  }
}

TEST(Performance, EnvelopeStallMinMaxSpeedsAndMaxAltitude) {
  const auto t = synthetic_jet();
  // V_stall scales with sqrt(m / m_ref); V_min = 1.3 V_stall (1.2 in take-off) below 15000 ft.
  EXPECT_NEAR(perf::stall_speed_cas_mps(t, Config::clean, 60000 * 1.21), 150 * kKt * 1.1, 1e-9);
  EXPECT_NEAR(perf::min_speed_cas_mps(t, kG, Config::clean, 60000, 0.0, 0.0), 1.3 * 150 * kKt,
              1e-9);
  EXPECT_NEAR(perf::min_speed_cas_mps(t, kG, Config::takeoff, 60000, 0.0, 0.0), 1.2 * 125 * kKt,
              1e-9);
  // Above 15000 ft the low-speed buffet may govern: a root of k M^3 - C_Lbo M^2 + a = 0.
  const double h = 39000 * kFt, p = atmosphere::pressure(h);
  const double mb = perf::low_speed_buffet_mach(t, 75000, p);
  ASSERT_TRUE(std::isfinite(mb));
  const double a = 75000 * kG0 / (120 * p * 0.7 / 1.2);
  EXPECT_NEAR(t.k_buffet * mb * mb * mb - t.clbo * mb * mb + a, 0.0, 1e-9);
  for (double m = 0.01; m < mb - 1e-6; m += 0.01) {  // no smaller positive root
    EXPECT_GT(t.k_buffet * m * m * m - t.clbo * m * m + a, 0.0) << m;
  }
  EXPECT_NEAR(perf::min_speed_cas_mps(t, kG, Config::clean, 75000, h, 0.0),
              std::max(1.3 * perf::stall_speed_cas_mps(t, Config::clean, 75000),
                       atmosphere::mach_to_cas(mb, h)),
              1e-9);
  auto no_buffet = t;  // no buffet data: no limit
  no_buffet.k_buffet = 0.0;
  EXPECT_TRUE(std::isnan(perf::low_speed_buffet_mach(no_buffet, 75000, p)));
  // V_max: V_MO below the V_MO/M_MO crossover, M_MO above, continuous across it.
  const double hx = atmosphere::crossover_altitude(t.vmo_cas_mps, t.mmo);
  EXPECT_DOUBLE_EQ(perf::max_speed_cas_mps(t, hx - 100, 0.0), t.vmo_cas_mps);
  EXPECT_NEAR(perf::max_speed_cas_mps(t, hx + 1e-6, 0.0), t.vmo_cas_mps, 1e-3);
  EXPECT_NEAR(perf::max_speed_cas_mps(t, 11000, 0.0), atmosphere::mach_to_cas(0.82, 11000.0), 1e-9);
  // h_max = min(h_MO, H_max + G_t max(0, dT - C_Tc4) + G_w (m_max - m)).
  EXPECT_NEAR(perf::max_altitude_m(t, 75000, 0.0), 35000 * kFt, 1e-9);
  EXPECT_NEAR(perf::max_altitude_m(t, 65000, 0.0), (35000 + 0.3 * 10000) * kFt, 1e-9);
  EXPECT_NEAR(perf::max_altitude_m(t, 65000, 20.0), (35000 + 3000 - 800) * kFt, 1e-9);
  EXPECT_NEAR(perf::max_altitude_m(t, 40000, 0.0), 39000 * kFt, 1e-9);  // capped at h_MO
  auto ga = t;
  ga.h_max_m = 0.0;
  EXPECT_NEAR(perf::max_altitude_m(ga, 75000, 0.0), 39000 * kFt, 1e-9);
}

TEST(Performance, ReducedClimbPowerBelowEightyPercentOfMaxAltitude) {
  const auto t = synthetic_jet();
  // Jet C_red = 0.15: at m = 50000 kg, 1 - 0.15 (75000 - 50000)/(75000 - 40000).
  EXPECT_NEAR(perf::reduced_climb_power(t, kG, 50000, 1000.0, 0.0), 1 - 0.15 * 25.0 / 35.0, 1e-12);
  const double h80 = 0.8 * perf::max_altitude_m(t, 50000, 0.0);
  EXPECT_DOUBLE_EQ(perf::reduced_climb_power(t, kG, 50000, h80 + 1.0, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(perf::reduced_climb_power(t, kG, 75000, 1000.0, 0.0), 1.0);
}

TEST(Performance, EnergyShareFactorAndTotalEnergyRate) {
  using perf::SpeedHold;
  // kappa R beta_T / (2 g0), beta_T = -0.0065 K/m.
  const double c = 1.4 * 287.05287 * -0.0065 / (2 * kG0);
  EXPECT_DOUBLE_EQ(perf::energy_share_factor(SpeedHold::tas, true, 3000, 0.5, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(perf::energy_share_factor(SpeedHold::accelerating, true, 3000, 0.5, 0.0), 0.3);
  EXPECT_DOUBLE_EQ(perf::energy_share_factor(SpeedHold::accelerating, false, 3000, 0.5, 0.0), 1.7);
  EXPECT_DOUBLE_EQ(perf::energy_share_factor(SpeedHold::decelerating, true, 3000, 0.5, 0.0), 1.7);
  EXPECT_DOUBLE_EQ(perf::energy_share_factor(SpeedHold::decelerating, false, 3000, 0.5, 0.0), 0.3);
  EXPECT_DOUBLE_EQ(perf::energy_share_factor(SpeedHold::mach, true, 12000, 0.8, 0.0), 1.0);
  EXPECT_NEAR(perf::energy_share_factor(SpeedHold::mach, true, 8000, 0.8, 0.0),
              1.0 / (1.0 + c * 0.64), 1e-12);
  // With an ISA offset the lapse term is scaled by (T - dT)/T.
  const double T = 288.15 - 0.0065 * 8000 + 15;
  EXPECT_NEAR(perf::energy_share_factor(SpeedHold::mach, true, 8000, 0.8, 15.0),
              1.0 / (1.0 + c * 0.64 * (T - 15) / T), 1e-12);
  // Constant CAS: the compressible term, 1 at M = 0, below 1 when climbing fast.
  const double m = 0.6, b = 1 + 0.2 * m * m;
  const double cas_term = std::pow(b, -2.5) * (std::pow(b, 3.5) - 1);
  EXPECT_NEAR(perf::energy_share_factor(SpeedHold::cas, true, 5000, m, 0.0),
              1.0 / (1.0 + c * m * m + cas_term), 1e-12);
  EXPECT_NEAR(perf::energy_share_factor(SpeedHold::cas, true, 12000, m, 0.0),
              1.0 / (1.0 + cas_term), 1e-12);
  EXPECT_NEAR(perf::energy_share_factor(SpeedHold::cas, true, 0, 0.0, 0.0), 1.0, 1e-12);
  // ROCD = (T - dT)/T (Thr - D) V ESF C_pow,red / (m g0).
  EXPECT_NEAR(perf::total_energy_rocd_mps(60000, 50000, 100, 50000, 1.0, 0.0, 0.0),
              1e6 / (50000 * kG0), 1e-12);
  EXPECT_NEAR(perf::total_energy_rocd_mps(60000, 50000, 100, 50000, 0.9, 0.0, 15.0, 0.95),
              288.15 / 303.15 * 1e6 * 0.9 * 0.95 / (50000 * kG0), 1e-12);
  EXPECT_LT(perf::total_energy_rocd_mps(5000, 50000, 100, 50000, 1.0, 0.0, 0.0), 0.0);
}

TEST(Performance, JetSpeedSchedulesByAltitudeBand) {
  const auto t = synthetic_jet();
  const double m = 60000;
  const double v_to = 1.3 * 125 * kKt;  // C_v_min V_stall,TO at m_ref
  const auto cl = [&](double ft) { return perf::climb_speed(t, kG, ft * kFt, m, 0.0); };
  EXPECT_NEAR(cl(0).cas_mps, v_to + 5 * kKt, 1e-9);
  EXPECT_NEAR(cl(2000).cas_mps, v_to + 10 * kKt, 1e-9);
  EXPECT_NEAR(cl(3500).cas_mps, v_to + 30 * kKt, 1e-9);
  EXPECT_NEAR(cl(4500).cas_mps, v_to + 60 * kKt, 1e-9);
  EXPECT_NEAR(cl(5500).cas_mps, std::min(v_to + 80 * kKt, 250 * kKt), 1e-9);
  EXPECT_NEAR(cl(8000).cas_mps, 250 * kKt, 1e-9);  // min(V_cl1, 250)
  EXPECT_NEAR(cl(15000).cas_mps, 300 * kKt, 1e-9);
  EXPECT_FALSE(cl(15000).use_mach);
  const auto high = cl(37000);
  EXPECT_TRUE(high.use_mach);
  EXPECT_DOUBLE_EQ(high.mach, 0.78);
  EXPECT_NEAR(high.cas_mps, atmosphere::mach_to_cas(0.78, 37000 * kFt), 1e-9);

  const auto cr = [&](double ft) { return perf::cruise_speed(t, ft * kFt, m, 0.0); };
  EXPECT_NEAR(cr(2000).cas_mps, 170 * kKt, 1e-9);
  EXPECT_NEAR(cr(4000).cas_mps, 220 * kKt, 1e-9);
  EXPECT_NEAR(cr(10000).cas_mps, 250 * kKt, 1e-9);
  EXPECT_NEAR(cr(20000).cas_mps, 280 * kKt, 1e-9);
  EXPECT_TRUE(cr(39000).use_mach);

  const double v_ld = 1.3 * 110 * kKt;
  const auto de = [&](double ft) { return perf::descent_speed(t, kG, ft * kFt, m, 0.0); };
  EXPECT_NEAR(de(500).cas_mps, v_ld + 5 * kKt, 1e-9);
  EXPECT_NEAR(de(1200).cas_mps, v_ld + 10 * kKt, 1e-9);
  EXPECT_NEAR(de(1800).cas_mps, v_ld + 20 * kKt, 1e-9);
  EXPECT_NEAR(de(2500).cas_mps, v_ld + 50 * kKt, 1e-9);
  EXPECT_NEAR(de(4000).cas_mps, std::min(240 * kKt, 220 * kKt), 1e-9);
  EXPECT_NEAR(de(8000).cas_mps, 240 * kKt, 1e-9);
  EXPECT_NEAR(de(20000).cas_mps, 300 * kKt, 1e-9);
  EXPECT_TRUE(de(39000).use_mach);
}

TEST(Performance, ConfigurationLogic) {
  const auto t = synthetic_jet();
  EXPECT_EQ(perf::climb_config(kG, 0.0), Config::takeoff);
  EXPECT_EQ(perf::climb_config(kG, 400 * kFt), Config::takeoff);
  EXPECT_EQ(perf::climb_config(kG, 401 * kFt), Config::initial_climb);
  EXPECT_EQ(perf::climb_config(kG, 2000 * kFt), Config::initial_climb);
  EXPECT_EQ(perf::climb_config(kG, 2001 * kFt), Config::clean);
  const double m = 60000;
  const double vmin_ap = 1.3 * 115 * kKt, vmin_cr = 1.3 * 150 * kKt;
  // Landing: below 3000 ft and slower than V_min,AP + 10 kt.
  EXPECT_EQ(perf::descent_config(t, kG, 2000 * kFt, vmin_ap + 5 * kKt, m, 0.0), Config::landing);
  // Approach: below 8000 ft and slower than V_min,CR + 10 kt.
  EXPECT_EQ(perf::descent_config(t, kG, 2000 * kFt, vmin_ap + 15 * kKt, m, 0.0), Config::approach);
  EXPECT_EQ(perf::descent_config(t, kG, 5000 * kFt, vmin_ap + 5 * kKt, m, 0.0), Config::approach);
  EXPECT_EQ(perf::descent_config(t, kG, 5000 * kFt, vmin_cr + 15 * kKt, m, 0.0), Config::clean);
  EXPECT_EQ(perf::descent_config(t, kG, 9000 * kFt, vmin_ap, m, 0.0), Config::clean);
  // Heights are above the runway.
  EXPECT_EQ(perf::descent_config(t, kG, 7000 * kFt, vmin_ap + 5 * kKt, m, 0.0, 5000 * kFt),
            Config::landing);
}

}  // namespace

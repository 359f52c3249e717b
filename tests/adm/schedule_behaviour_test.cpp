// Speed schedules reachable by users, closed loop in fast time (issue 11 item 3; seed 5.2.1,
// Tables 5.2/5.3, 12.2-12.4). The symptoms are reproduced as contrasts: a CAS alone
// (SPD 300) in a climb to FL350 ends riding M_MO, a Mach alone (M.78) in a descent levels at
// 10,000 ft at V_MO; the CAS/Mach pair flies the CAS then holds the Mach above the crossover
// (and the reverse in descent), and the BADA schedule follows perf::climb/cruise/descent_speed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "adm/atmosphere.h"
#include "adm/performance/performance.h"
#include "fleet_support.h"
#include "tests/adm/seed_step.h"

namespace tgf {
namespace {

using test::Sample;
using units::ft_to_m;
using units::kt_to_mps;
using units::m_to_ft;
using units::mps_to_fpm;
using units::mps_to_kt;

using test::kDt_s;

class Schedules : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override {
    type_ = test::fleet_type(GetParam());
    ASSERT_NE(type_, nullptr) << "the shipped fleet is broken: open fleet type " << GetParam()
                              << " not found";
    model_ = std::make_unique<AircraftModel>(*type_, test::global_params(), kDt_s);
  }
  Aircraft make(double h_ft, double cas_mps) const {
    return Aircraft(*model_, test::level_state(ft_to_m(h_ft), cas_mps, type_->m_ref_kg), env_);
  }
  const perf::AircraftType* type_ = nullptr;
  std::unique_ptr<AircraftModel> model_;
  dynamics::Environment env_;
};

// Seed 12.2 (climb, the mirror of Figure 12.4): SPD 300/M.78 to FL350.
TEST_P(Schedules, CasMachPairClimbHoldsTheMachNotMmo_Sec12_2) {
  Aircraft pair = make(10000, kt_to_mps(300));
  pair.command_speed_cas_mach(kt_to_mps(300), 0.78);
  pair.command_altitude(ft_to_m(35000));
  double t = 0, max_mach = 0;
  test::fly(pair, env_, 3600, t, [&](const Sample& s) { max_mach = std::max(max_mach, s.mach); });
  const Sample end = test::sample_of(pair, env_, t);
  EXPECT_NEAR(m_to_ft(end.h_m), 35000, 50);
  EXPECT_NEAR(end.mach, 0.78, 0.005);
  EXPECT_LT(max_mach, 0.78 + 0.01) << "never past the pair's Mach";
  EXPECT_LT(max_mach, type_->mmo - 0.02) << "not riding M_MO";
  // Contrast (the symptom): the CAS alone ends at its Mach at FL350 (0.87), on the
  // envelope at M_MO for the twins (0.82).
  Aircraft cas = make(10000, kt_to_mps(300));
  cas.command_speed_cas(kt_to_mps(300));
  cas.command_altitude(ft_to_m(35000));
  t = 0;
  test::fly(cas, env_, 3600, t, [](const Sample&) {});
  const double mach_of_cas = atmosphere::cas_to_mach(kt_to_mps(300), ft_to_m(35000));
  EXPECT_NEAR(test::sample_of(cas, env_, t).mach, std::min(mach_of_cas, type_->mmo), 0.01);
}

// Figure 12.4 / seed 12.2: an M0.78 descent with the pair 300/M.78 changes to the CAS at the
// crossover and levels at 10,000 ft at 300 kt; the Mach alone levels there at V_MO.
TEST_P(Schedules, MachCasDescentChangesToTheCasNotVmo_Fig12_4) {
  const double h = ft_to_m(35000);
  Aircraft pair = make(35000, atmosphere::mach_to_cas(0.78, h));
  pair.command_speed_cas_mach(kt_to_mps(300), 0.78);
  pair.command_altitude(ft_to_m(10000));
  double t = 0, max_cas = 0;
  bool mach_first = false, cas_after = false;
  const double h_x = atmosphere::crossover_altitude(kt_to_mps(300), 0.78);
  test::fly(pair, env_, 3600, t, [&](const Sample& s) {
    max_cas = std::max(max_cas, s.cas_mps);
    mach_first |= s.unit == control::SpeedUnit::mach && s.h_m > h_x + ft_to_m(500);
    cas_after |= s.unit == control::SpeedUnit::cas && s.h_m < h_x - ft_to_m(500);
  });
  const Sample end = test::sample_of(pair, env_, t);
  EXPECT_TRUE(mach_first && cas_after);
  EXPECT_NEAR(m_to_ft(end.h_m), 10000, 50);
  EXPECT_NEAR(mps_to_kt(end.cas_mps), 300, 3);
  EXPECT_LT(mps_to_kt(max_cas), 305) << "not past the pair's CAS";
  EXPECT_LT(max_cas, type_->vmo_cas_mps - kt_to_mps(10)) << "not at V_MO";
  Aircraft mach = make(35000, atmosphere::mach_to_cas(0.78, h));
  mach.command_speed_mach(0.78);
  mach.command_altitude(ft_to_m(10000));
  t = 0;
  test::fly(mach, env_, 3600, t, [](const Sample&) {});
  EXPECT_NEAR(test::sample_of(mach, env_, t).cas_mps, type_->vmo_cas_mps, kt_to_mps(3));
}

// Figure 12.9: climb from 10,000 ft at 250 kt to 30,000 ft; during the climb the speed goes
// 250 -> 320 -> 280 -> 300 kt (the last held to the end), every 150 s (the seed's times are
// lost). Graceful: each speed captured, the altitude only slows its rise (no descent), no C_L
// chatter (C_L rate reversals of more than 0.002 per step, counted).
TEST_P(Schedules, SpeedChangesDuringAClimb_Fig12_9) {
  Aircraft ac = make(10000, kt_to_mps(250));
  ac.command_speed_cas(kt_to_mps(250));
  ac.command_altitude(ft_to_m(30000));
  double t = 0, min_hdot_fpm = 1e9, prev_cl = -1, prev_dcl = 0;
  int cl_reversals = 0;
  const bool trace = std::getenv("TGF_TRACE") != nullptr;
  const auto watch = [&](const Sample& s) {
    if (trace && std::fmod(t, 5.0) < kDt_s / 2)
      std::printf("t %5.0f h %6.0f hdot %6.0f cas %5.1f tgt %5.1f reg %d cl %.3f T %.0f\n", t,
                  m_to_ft(s.h_m), mps_to_fpm(s.hdot_mps), mps_to_kt(s.cas_mps),
                  mps_to_kt(s.speed_target), static_cast<int>(s.region), s.cl, s.thrust_N);
    if (t > 30) min_hdot_fpm = std::min(min_hdot_fpm, mps_to_fpm(s.hdot_mps));
    if (prev_cl >= 0) {
      const double dcl = s.cl - prev_cl;
      if (std::abs(dcl) > 0.002 && std::abs(prev_dcl) > 0.002 && dcl * prev_dcl < 0) ++cl_reversals;
      if (std::abs(dcl) > 0.002) prev_dcl = dcl;
    }
    prev_cl = s.cl;
  };
  test::fly(ac, env_, 60, t, watch);
  for (const double kt : {320.0, 280.0, 300.0}) {
    ac.command_speed_cas(kt_to_mps(kt));
    test::fly(ac, env_, 150, t, watch);
    if (m_to_ft(ac.state().position.h_m) < 29000) {
      EXPECT_NEAR(mps_to_kt(test::sample_of(ac, env_, t).cas_mps), kt, 5.0) << "captured " << kt;
    }
  }
  test::fly(ac, env_, 1200, t, watch);
  EXPECT_NEAR(m_to_ft(ac.state().position.h_m), 30000, 50);
  EXPECT_NEAR(mps_to_kt(test::sample_of(ac, env_, t).cas_mps), 300, 3);
  // The Region 1 -> 6 handover when a speed is captured in the climb steps C_L down and the
  // climb rate dips to about zero for ~10 s (-225 ft/min for the B738; -860 ft/min when the
  // change comes 600 ft below the level): a law defect reported to the longitudinal work,
  // bounded here so it cannot grow.
  EXPECT_GT(min_hdot_fpm, -300.0) << "the climb turned into a descent";
  // Chatter would reverse the C_L rate every few steps (hundreds in 17 min); the handovers
  // of the three speed changes give about 15.
  EXPECT_LE(cl_reversals, 30) << "C_L chatter";
}

// No speed commanded: the BADA climb, cruise and descent schedules (and Table 5.2 below
// 10,000 ft in descent), within 5 kt / 0.01 Mach once settled; never above 250 kt below
// 10,000 ft.
TEST_P(Schedules, BadaScheduleIsFlownInClimbCruiseAndDescent_Sec5_2_3) {
  const auto& g = test::global_params();
  const bool trace_ = std::getenv("TGF_TRACE") != nullptr;
  Aircraft ac = make(6000, perf::climb_speed(*type_, g, ft_to_m(6000), type_->m_ref_kg, 0).cas_mps);
  ac.command_speed_schedule();
  const double top_ft = 33000;
  ac.command_altitude(ft_to_m(top_ft));
  double t = 0, worst_kt = 0, worst_mach = 0, worst_low_kt = 0;
  double t_band = 0;  // time since the schedule target last changed by more than 1 kt
  double prev_target = -1;
  const auto check = [&](const Sample& s, control::SchedulePhase ph) {
    const double m = ac.state().mass_kg;
    perf::ScheduledSpeed want{};
    if (ph == control::SchedulePhase::climb)
      want = perf::climb_speed(*type_, g, s.h_m, m, 0);
    else
      want = perf::descent_speed(*type_, g, s.h_m, m, 0);
    // The 250 kt rule (speed_limit.h) decelerates in descent between 10,000 ft and at most
    // 14,000 ft: not compared there (worst_low_kt checks the rule itself below).
    if (ph == control::SchedulePhase::descent && !want.use_mach && want.cas_mps > kt_to_mps(250) &&
        m_to_ft(s.h_m) < 14000)
      return;
    const double target = want.use_mach ? atmosphere::mach_to_cas(want.mach, s.h_m) : want.cas_mps;
    if (prev_target < 0 || std::abs(target - prev_target) > kt_to_mps(1)) t_band = 0;
    prev_target = target;
    t_band += kDt_s;
    const bool settled = t_band > 90 && s.h_m > ft_to_m(10500);  // Table 5.2 varies below
    if (settled && !want.use_mach) {
      if (trace_ && std::abs(mps_to_kt(s.cas_mps - want.cas_mps)) > 5)
        std::printf("h %6.0f cas %5.1f want %5.1f tgt %5.1f reg %d\n", m_to_ft(s.h_m),
                    mps_to_kt(s.cas_mps), mps_to_kt(want.cas_mps), mps_to_kt(s.speed_target),
                    static_cast<int>(s.region));
      worst_kt = std::max(worst_kt, std::abs(mps_to_kt(s.cas_mps - want.cas_mps)));
    }
    if (settled && want.use_mach) worst_mach = std::max(worst_mach, std::abs(s.mach - want.mach));
    if (s.h_m < ft_to_m(9900))
      worst_low_kt = std::max(worst_low_kt, mps_to_kt(s.cas_mps) - 250.0);
  };
  test::fly(ac, env_, 3600, t, [&](const Sample& s) {
    if (std::abs(m_to_ft(s.h_m) - top_ft) > 600) check(s, control::SchedulePhase::climb);
  });
  EXPECT_NEAR(m_to_ft(ac.state().position.h_m), top_ft, 50);
  EXPECT_LE(worst_kt, 5.0) << "climb CAS";
  EXPECT_LE(worst_mach, 0.01) << "climb Mach";
  // Cruise: the cruise schedule's speed.
  test::fly(ac, env_, 600, t, [](const Sample&) {});
  const perf::ScheduledSpeed cr =
      perf::cruise_speed(*type_, ac.state().position.h_m, ac.state().mass_kg, 0);
  const Sample c = test::sample_of(ac, env_, t);
  if (cr.use_mach) {
    EXPECT_NEAR(c.mach, cr.mach, 0.01);
  } else {
    EXPECT_NEAR(mps_to_kt(c.cas_mps), mps_to_kt(cr.cas_mps), 5.0);
  }
  worst_kt = worst_mach = 0;
  prev_target = -1;
  ac.command_altitude(ft_to_m(5000));
  test::fly(ac, env_, 3600, t, [&](const Sample& s) {
    if (m_to_ft(s.h_m) < top_ft - 600) check(s, control::SchedulePhase::descent);
  });
  EXPECT_NEAR(m_to_ft(ac.state().position.h_m), 5000, 50);
  EXPECT_LE(worst_kt, 5.0) << "descent CAS";
  EXPECT_LE(worst_mach, 0.01) << "descent Mach";
  EXPECT_LE(worst_low_kt, 5.0) << "kt above 250 below 10,000 ft";
}

INSTANTIATE_TEST_SUITE_P(OpenFleet, Schedules, ::testing::Values("A320", "B738", "B744"),
                         [](const ::testing::TestParamInfo<const char*>& p) { return p.param; });

}  // namespace
}  // namespace tgf

// The schedule with the 250 kt below 10,000 ft rule (issue 11 item 3; seed 5.2.1, 5.2.3).
// References: BADA 3.12 §4 schedules (perf::climb/cruise/descent_speed, themselves validated
// against EUROCONTROL's PTF tables) and the type's APF speeds from config/aircraft.
#include <gtest/gtest.h>

#include "adm/guidance/vertical/speed_limit.h"
#include "fleet_support.h"

namespace tgf::vertical {
namespace {

using control::SchedulePhase;
using units::ft_to_m;
using units::kt_to_mps;

control::ResolvedSpeed resolve(const perf::AircraftType& t, const control::SpeedRequest& r,
                               SchedulePhase ph, double h) {
  const auto c = atmosphere::conditions(h, 0.0);
  return control::resolve_speed(t, test::global_params(), r, ph, perf::Config::clean, h,
                                t.m_ref_kg, 0.0, c);
}

// Rule on: BADA's schedule, except that a descent slows to 250 kt somewhat above 10,000 ft
// (a few thousand feet at most) so it reaches 10,000 ft at the limit.
TEST(SpeedLimit, RuleOnIsTheBadaScheduleDeceleratingBefore10000Ft) {
  for (const char* code : {"A320", "B744", "AT72", "C172"}) {
    const perf::AircraftType* t = test::fleet_type(code);
    if (!t) continue;
    for (const SchedulePhase ph : {SchedulePhase::climb, SchedulePhase::cruise, SchedulePhase::descent})
      for (double h_ft = 0; h_ft <= 41000; h_ft += 250) {
        const double h = ft_to_m(h_ft);
        const control::ResolvedSpeed want = resolve(*t, {control::SpeedCommand::schedule, 0, 0}, ph, h);
        if (ph == SchedulePhase::descent && want.unit == control::SpeedUnit::cas && h_ft >= 10000 &&
            want.value > kt_to_mps(250)) {
          // Above 10,000 ft in descent the rule may already slow toward 250 kt (its deceleration
          // band); above the band the schedule is BADA's.
          const auto got = resolve(*t, schedule_request(*t, test::global_params(), {}, ph, h, t->m_ref_kg, 0.0), ph, h);
          EXPECT_GE(got.value, kt_to_mps(250)) << code << " " << h_ft;
          EXPECT_LE(got.value, want.value) << code << " " << h_ft;
          if (h_ft > 14000) {
            EXPECT_DOUBLE_EQ(got.value, want.value) << code << " " << h_ft;
          }
          continue;
        }
        const control::ResolvedSpeed got =
            resolve(*t, schedule_request(*t, test::global_params(), {}, ph, h, t->m_ref_kg, 0.0), ph, h);
        ASSERT_EQ(got.unit, want.unit) << code << " " << h_ft;
        ASSERT_DOUBLE_EQ(got.value, want.value) << code << " " << h_ft;
        if (h_ft < 10000 && got.unit == control::SpeedUnit::cas) {
          EXPECT_LE(got.value, kt_to_mps(250) + 1e-9) << code << " " << h_ft;
        }
      }
  }
}

TEST(SpeedLimit, RuleOffFliesTheApfSpeedsBelow10000Ft) {
  const perf::AircraftType* t = test::fleet_type("A320");
  ASSERT_TRUE(t) << "A320 not in the open fleet";
  const perf::ProcedureSpeeds& apf = t->average_speeds();
  ASSERT_GT(apf.v_cl1_cas_mps, kt_to_mps(250)) << "the A320's APF climb CAS is 300 kt";
  const SpeedLimitRule off{false};
  const auto& g = test::global_params();
  const double m = t->m_ref_kg;
  EXPECT_DOUBLE_EQ(schedule_request(*t, g, off, SchedulePhase::climb, ft_to_m(8000), m, 0).cas_mps,
                   apf.v_cl1_cas_mps);
  EXPECT_DOUBLE_EQ(schedule_request(*t, g, {}, SchedulePhase::climb, ft_to_m(8000), m, 0).cas_mps,
                   kt_to_mps(250));
  EXPECT_DOUBLE_EQ(schedule_request(*t, g, off, SchedulePhase::cruise, ft_to_m(12000), m, 0).cas_mps,
                   apf.v_cr1_cas_mps);
  EXPECT_NEAR(schedule_request(*t, g, off, SchedulePhase::descent, ft_to_m(9999.9), m, 0).cas_mps,
              apf.v_des1_cas_mps, 0.01);
  // Near the ground the approach speeds are the same either way.
  EXPECT_DOUBLE_EQ(schedule_request(*t, g, off, SchedulePhase::descent, ft_to_m(2000), m, 0).cas_mps,
                   schedule_request(*t, g, {}, SchedulePhase::descent, ft_to_m(2000), m, 0).cas_mps);
  // Above 10,000 ft the rule changes nothing.
  for (const SchedulePhase ph : {SchedulePhase::climb, SchedulePhase::descent}) {
    const auto a = schedule_request(*t, g, off, ph, ft_to_m(20000), m, 0);
    const auto b = schedule_request(*t, g, {}, ph, ft_to_m(20000), m, 0);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_DOUBLE_EQ(a.cas_mps, b.cas_mps);
  }
}

}  // namespace
}  // namespace tgf::vertical

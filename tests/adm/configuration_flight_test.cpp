// Configurations in flight: an aircraft asked for a speed below its clean minimum extends its
// flaps (and the gear in the landing configuration) and flies that speed with the
// configuration's polar and stall speed; a faster command retracts them; below the landing
// configuration's minimum a command is refused.  Seed 2.11, 10.1.1, 10.1.5; issue 10 item 1.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "adm/aircraft.h"
#include "core/error.h"
#include "fleet_support.h"
#include "tests/adm/seed_step.h"

namespace tgf {
namespace {

using units::ft_to_m;
using units::kt_to_mps;
using units::mps_to_kt;

const perf::AircraftType& type(const char* code) {
  const perf::AircraftType* t = test::fleet_type(code);
  if (t == nullptr) throw std::runtime_error(std::string("fleet type missing: ") + code);
  return *t;
}

using test::kDt_s;

// Issue 10: "CRE ... 3000 180 on an A320 is rejected because the clean minimum speed is 191 kt".
// Created at 180 kt at 3,000 ft it is trimmed in a flap setting whose minimum speed is below
// 180 kt, holds speed and altitude, and reports that configuration in its flown controls.
TEST(ConfigurationFlight, A320CreatedAt180ktFliesWithFlaps) {
  const perf::AircraftType& t = type("A320");
  const AircraftModel model(t, test::global_params(), kDt_s);
  const dynamics::Environment env{};
  const double h = ft_to_m(3000);
  Aircraft ac(model, test::level_state(h, kt_to_mps(180), t.m_ref_kg), env);
  EXPECT_NE(ac.config(), perf::Config::clean);
  const double vmin = perf::min_speed_cas_mps(t, test::global_params(), ac.config(), t.m_ref_kg,
                                              h, 0.0);
  EXPECT_LE(vmin, kt_to_mps(180));
  for (int i = 0; i < 600; ++i) ASSERT_EQ(ac.step(env), dynamics::StepStatus::ok);
  const double cas = atmosphere::tas_to_cas(ac.state().tas_mps, ac.state().position.h_m);
  EXPECT_NEAR(mps_to_kt(cas), 180.0, 1.0);
  EXPECT_NEAR(units::m_to_ft(ac.state().position.h_m), 3000.0, 20.0);
  EXPECT_EQ(ac.last_controls().config, ac.config());
  EXPECT_EQ(ac.last_step().config, ac.config());
}

// A clean A320 at 250 kt asked for 160 kt: the flaps extend in order (never skipping, never
// above the next setting's limit speed), the landing configuration brings the gear, the speed
// settles on 160 kt at constant altitude; 250 kt again retracts everything in reverse order.
TEST(ConfigurationFlight, A320SlowsToApproachSpeedAndBack) {
  const perf::AircraftType& t = type("A320");
  const AircraftModel model(t, test::global_params(), kDt_s);
  const dynamics::Environment env{};
  const double h = ft_to_m(3000);
  Aircraft ac(model, test::level_state(h, kt_to_mps(250), t.m_ref_kg), env);
  ASSERT_EQ(ac.config(), perf::Config::clean);
  ac.command_speed_cas(kt_to_mps(150));
  const control::FlapSpeeds fs = control::flap_speeds(t, t.m_ref_kg);
  int prev = 0;
  double h_dev = 0.0;
  for (int i = 0; i < 800; ++i) {
    ASSERT_EQ(ac.step(env), dynamics::StepStatus::ok);
    const int f = control::flap_setting(ac.last_step().config);
    const double cas = atmosphere::tas_to_cas(ac.state().tas_mps, ac.state().position.h_m);
    EXPECT_LE(f - prev, 1) << "step " << i;
    EXPECT_GE(f, prev) << "no retraction while slowing, step " << i;
    if (f > prev) {
      EXPECT_LE(cas, fs.limit_cas_mps[f] + 0.5) << "extended above V_lim," << f;
    }
    if (ac.last_step().gear_down) {
      EXPECT_EQ(f, 4);
    }
    prev = f;
    h_dev = std::max(h_dev, std::abs(ac.state().position.h_m - h));
  }
  EXPECT_EQ(ac.config(), perf::Config::landing);
  EXPECT_TRUE(ac.gear_down());
  EXPECT_TRUE(ac.last_controls().gear_down);
  EXPECT_NEAR(mps_to_kt(atmosphere::tas_to_cas(ac.state().tas_mps, h)), 150.0, 1.5);
  EXPECT_LT(units::m_to_ft(h_dev), 150.0);

  ac.command_speed_cas(kt_to_mps(250));
  for (int i = 0; i < 800; ++i) {
    ASSERT_EQ(ac.step(env), dynamics::StepStatus::ok);
    const int f = control::flap_setting(ac.last_step().config);
    EXPECT_LE(prev - f, 1);
    EXPECT_LE(f, prev) << "no extension while speeding up, step " << i;
    if (f < 4) {
      EXPECT_FALSE(ac.last_step().gear_down);
    }
    prev = f;
  }
  EXPECT_EQ(ac.config(), perf::Config::clean);
  EXPECT_NEAR(mps_to_kt(atmosphere::tas_to_cas(ac.state().tas_mps, ac.state().position.h_m)),
              250.0, 1.5);
}

// Below 1.3 V_stall,LD a command is refused with an error naming the limit, and nothing changes.
TEST(ConfigurationFlight, CommandBelowLandingMinimumIsRefused) {
  const perf::AircraftType& t = type("A320");
  const AircraftModel model(t, test::global_params(), kDt_s);
  const dynamics::Environment env{};
  Aircraft ac(model, test::level_state(ft_to_m(3000), kt_to_mps(250), t.m_ref_kg), env);
  const double vmin = ac.min_command_cas_mps();
  EXPECT_NEAR(vmin, 1.3 * perf::stall_speed_cas_mps(t, perf::Config::landing, t.m_ref_kg), 1e-9);
  const control::SpeedRequest before = ac.targets().speed;
  try {
    ac.command_speed_cas(vmin - kt_to_mps(2));
    FAIL() << "accepted a speed below V_min,LD";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("V_min,LD"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ac.targets().speed.cas_mps, before.cas_mps);
  EXPECT_NO_THROW(ac.command_speed_cas(vmin + kt_to_mps(1)));
}

// Every shipped type can slow to 10 kt above its landing minimum at 3,000 ft and hold it.
TEST(ConfigurationFlight, EveryFleetTypeFliesItsApproachSpeed) {
  for (const perf::AircraftType* t : test::fleet_types()) {
    const AircraftModel model(*t, test::global_params(), kDt_s);
    const dynamics::Environment env{};
    const double h = ft_to_m(3000);
    const double v_cr = perf::min_speed_cas_mps(*t, test::global_params(), perf::Config::clean,
                                                 t->m_ref_kg, h, 0.0);
    Aircraft ac(model, test::level_state(h, v_cr + kt_to_mps(20), t->m_ref_kg), env);
    const double want = ac.min_command_cas_mps() + kt_to_mps(10);
    ac.command_speed_cas(want);
    for (int i = 0; i < 1200; ++i) ASSERT_EQ(ac.step(env), dynamics::StepStatus::ok) << t->code;
    const double cas = atmosphere::tas_to_cas(ac.state().tas_mps, ac.state().position.h_m);
    EXPECT_NEAR(mps_to_kt(cas), mps_to_kt(want), 2.0) << t->code;
    EXPECT_NEAR(units::m_to_ft(ac.state().position.h_m), 3000.0, 50.0) << t->code;
    // flown in a setting whose minimum speed the target respects, clean only if it can
    const double v_cfg = perf::min_speed_cas_mps(*t, test::global_params(), ac.config(),
                                                 ac.state().mass_kg, h, 0.0);
    EXPECT_LE(v_cfg, want + 1e-6) << t->code;
    if (want < v_cr) {
      EXPECT_NE(ac.config(), perf::Config::clean) << t->code;
    }
  }
}

}  // namespace
}  // namespace tgf

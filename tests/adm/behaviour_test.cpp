// Closed-loop behaviour of the control laws with the open fleet, in fast time.
// Seed chapter 12 (verification scenarios) and the digests' testable behaviours
// (spec/ch3-6-longitudinal.md §14, spec/ch10-12-vertical-fte-validation.md AT-12-xx,
// spec/ch7-9-lateral-guidance-nav.md §1). One medium jet (A320), one heavy jet (B744), one
// turboprop (AT72) and one piston (C172), with type-appropriate speeds.
// Thresholds are the acceptance criteria: speed within 5 kt once settled, level-off
// overshoot <= 50 ft, crossover without a jump > 5 kt, level speed changes within 100 ft and
// without oscillation, 1000 ft/min held within 100 ft/min, heading changes rolled within about
// 3 s and captured with < 2 deg overshoot in the right direction, random commands never leave
// the envelope nor produce NaN.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "adm/atmosphere.h"
#include "adm/performance/performance.h"
#include "core/error.h"
#include "fleet_support.h"
#include "tests/adm/seed_step.h"

namespace tgf {
namespace {

using test::Sample;
using units::deg_to_rad;
using units::fpm_to_mps;
using units::ft_to_m;
using units::kt_to_mps;
using units::m_to_ft;
using units::mps_to_fpm;
using units::mps_to_kt;
using units::rad_to_deg;

using test::kDt_s;

struct Profile {
  const char* code;
  double climb_from_ft, climb_to_ft, climb_cas_kt;
  double desc_from_ft, desc_to_ft, desc_cas_kt;
  double level_ft, fast_kt, slow_kt;
  double vs_from_ft, vs_to_ft, vs_cas_kt, vs_fpm;
  bool jet;  // Mach and CAS/Mach scenarios
};
// Type-appropriate speeds: the jets fly the seed's 280 kt climb and 300 kt descent (Figures
// 12.2-12.3) and 350 -> 250 kt (Figure 12.5); the turboprop and the piston fly their own.
const Profile kProfiles[] = {
    {"A320", 10000, 30000, 280, 30000, 10000, 300, 10000, 350, 250, 10000, 16000, 250, 1000, true},
    {"B744", 10000, 30000, 280, 30000, 10000, 300, 10000, 350, 250, 10000, 16000, 250, 1000, true},
    {"AT72", 5000, 17000, 170, 17000, 5000, 220, 10000, 240, 180, 5000, 10000, 180, 1000, false},
    {"C172", 2000, 8000, 75, 8000, 3000, 110, 5000, 120, 90, 2000, 5000, 80, 500, false},
    // Beyond the four: the other medium and heavy jets and the other turboprop.
    {"B738", 10000, 30000, 280, 30000, 10000, 300, 10000, 340, 250, 10000, 16000, 250, 1000, true},
    {"B77W", 10000, 30000, 280, 30000, 10000, 300, 10000, 340, 250, 10000, 16000, 250, 1000, true},
    {"DH8D", 5000, 17000, 180, 17000, 5000, 230, 10000, 250, 190, 5000, 10000, 190, 1000, false},
};

void PrintTo(const Profile& p, std::ostream* os) {
  *os << p.code;
}

class Behaviour : public ::testing::TestWithParam<Profile> {
 protected:
  void SetUp() override {
    type_ = test::fleet_type(GetParam().code);
    if (!type_)
      GTEST_FAIL() << "open fleet type " << GetParam().code << " missing from " << TGF_SOURCE_DIR
                   << "/config/aircraft";
    model_ = std::make_unique<AircraftModel>(*type_, test::global_params(), kDt_s);
  }
  double mass() const { return type_->m_ref_kg; }
  Aircraft make(double h_ft, double cas_kt) const {
    return Aircraft(*model_, test::level_state(ft_to_m(h_ft), kt_to_mps(cas_kt), mass()), env_);
  }
  const perf::AircraftType* type_ = nullptr;
  std::unique_ptr<AircraftModel> model_;
  dynamics::Environment env_;
};

/// The CAS/Mach and Mach scenarios: flown by the jets only.
class JetBehaviour : public Behaviour {};

std::string name_of(const ::testing::TestParamInfo<Profile>& p) {
  return p.param.code;
}

// Figures 12.2/12.3 (constant-CAS climb and descent), §14 C15, D21, D22.
void check_constant_cas_change(Aircraft& ac, const dynamics::Environment& env, double to_ft,
                               double cas_kt, double max_minutes) {
  ac.command_speed_cas(kt_to_mps(cas_kt));
  ac.command_altitude(ft_to_m(to_ft));
  const double from_ft = m_to_ft(ac.state().position.h_m);
  const bool climb = to_ft > from_ft;
  double t = 0, worst_dev_kt = 0, overshoot_ft = 0, t_arrive = -1;
  bool nan = false;
  test::fly(ac, env, max_minutes * 60.0, t, [&](const Sample& s) {
    nan |= !std::isfinite(s.h_m) || !std::isfinite(s.cas_mps);
    const double h_ft = m_to_ft(s.h_m);
    const double togo_ft = climb ? to_ft - h_ft : h_ft - to_ft;
    // Settled: 60 s after the start and still 1000 ft from the cleared level.
    if (t > 60.0 && togo_ft > 1000.0)
      worst_dev_kt = std::max(worst_dev_kt, std::abs(mps_to_kt(s.cas_mps) - cas_kt));
    overshoot_ft = std::max(overshoot_ft, -togo_ft);
    if (t_arrive < 0 && std::abs(togo_ft) < 20.0) t_arrive = t;
  });
  EXPECT_FALSE(nan);
  EXPECT_GT(t_arrive, 0.0) << "did not reach " << to_ft << " ft in " << max_minutes << " min";
  EXPECT_LE(worst_dev_kt, 5.0) << "CAS deviation once settled";
  EXPECT_LE(overshoot_ft, 50.0) << "level-off overshoot";
  EXPECT_NEAR(m_to_ft(ac.state().position.h_m), to_ft, 20.0) << "holds the cleared level";
  EXPECT_NEAR(mps_to_kt(test::sample_of(ac, env, t).cas_mps), cas_kt, 2.0);
}

TEST_P(Behaviour, ConstantCasClimbHoldsSpeedAndLevelsOff_Fig12_2) {
  const Profile& p = GetParam();
  Aircraft ac = make(p.climb_from_ft, p.climb_cas_kt);
  check_constant_cas_change(ac, env_, p.climb_to_ft, p.climb_cas_kt, 60);
}

TEST_P(Behaviour, ConstantCasDescentHoldsSpeedAndLevelsOff_Fig12_3) {
  const Profile& p = GetParam();
  Aircraft ac = make(p.desc_from_ft, p.desc_cas_kt);
  check_constant_cas_change(ac, env_, p.desc_to_ft, p.desc_cas_kt, 40);
}

// The same climb at the server's default 0.1 s step: the gains are designed once, for any dt.
TEST_P(Behaviour, ConstantCasClimbAtTenthSecondStep_Fig12_2) {
  const Profile& p = GetParam();
  const AircraftModel fine(*type_, test::global_params(), 0.1);
  Aircraft ac(fine, test::level_state(ft_to_m(p.climb_from_ft), kt_to_mps(p.climb_cas_kt), mass()),
              env_);
  check_constant_cas_change(ac, env_, p.climb_to_ft, p.climb_cas_kt, 60);
}

// Seed 12.2: CAS/Mach climb and Mach/CAS descent change over at the crossover altitude without
// a speed jump (AT-12-04/05).
void check_crossover(Aircraft& ac, const dynamics::Environment& env, double to_ft, double cas_kt,
                     double mach) {
  ac.command_speed_cas_mach(kt_to_mps(cas_kt), mach);
  ac.command_altitude(ft_to_m(to_ft));
  const double h_x = atmosphere::crossover_altitude(kt_to_mps(cas_kt), mach);
  const double from = ac.state().position.h_m;
  double t = 0, worst_kt = 0, worst_step_kt = 0, prev_cas = -1, overshoot_ft = 0;
  bool saw_cas = false, saw_mach = false;
  test::fly(ac, env, 3600, t, [&](const Sample& s) {
    const double to = ft_to_m(to_ft);
    const bool climb = to > from;
    const double togo_m = climb ? to - s.h_m : s.h_m - to;
    overshoot_ft = std::max(overshoot_ft, -m_to_ft(togo_m));
    // The pair's CAS at this altitude: the CAS below the crossover, the Mach's CAS above.
    const auto c = atmosphere::conditions(s.h_m);
    const double want = std::min(kt_to_mps(cas_kt), atmosphere::mach_to_cas(mach, c));
    if (t > 60 && togo_m > ft_to_m(1000))
      worst_kt = std::max(worst_kt, std::abs(mps_to_kt(s.cas_mps - want)));
    if (prev_cas > 0)
      worst_step_kt = std::max(worst_step_kt, std::abs(mps_to_kt(s.cas_mps - prev_cas)));
    prev_cas = s.cas_mps;
    if (std::abs(s.h_m - h_x) > ft_to_m(500)) {
      saw_cas |= s.unit == control::SpeedUnit::cas && s.h_m < h_x;
      saw_mach |= s.unit == control::SpeedUnit::mach && s.h_m > h_x;
    }
  });
  EXPECT_TRUE(saw_cas && saw_mach) << "flew both sides of the crossover at " << m_to_ft(h_x);
  EXPECT_LE(worst_kt, 5.0) << "speed off the CAS/Mach pair (crossover " << m_to_ft(h_x) << " ft)";
  EXPECT_LE(worst_step_kt, 1.0) << "largest CAS change in one step";
  EXPECT_LE(overshoot_ft, 50.0);
  EXPECT_NEAR(m_to_ft(ac.state().position.h_m), to_ft, 20.0);
}

TEST_P(JetBehaviour, CasMachClimbChangesOverAtCrossover_Sec12_2) {
  Aircraft ac = make(10000, 300);
  check_crossover(ac, env_, 35000, 300, 0.78);
}

TEST_P(JetBehaviour, MachCasDescentChangesOverAtCrossover_Fig12_4) {
  const double h = ft_to_m(35000);
  Aircraft ac(*model_, test::level_state(h, atmosphere::mach_to_cas(0.78, h), mass()), env_);
  check_crossover(ac, env_, 10000, 300, 0.78);
}

// Figures 12.5-12.8 and §14 D23-D25: level speed changes hold altitude within 100 ft and reach
// the target without oscillation (the error changes sign at most once, overshoot small).
struct LevelChange {
  double worst_dh_ft = 0, overshoot = 0, final_err = 0;
  int sign_changes = 0;
  bool reached = false;
};
LevelChange level_change(Aircraft& ac, const dynamics::Environment& env, bool mach, double target,
                         double reach_tol, double seconds) {
  if (mach)
    ac.command_speed_mach(target);
  else
    ac.command_speed_cas(kt_to_mps(target));
  const double h0 = ac.state().position.h_m;
  LevelChange r;
  double t = 0;
  const auto speed = [&](const Sample& s) { return mach ? s.mach : mps_to_kt(s.cas_mps); };
  const double start = speed(test::sample_of(ac, env, 0));
  const double dir = target > start ? 1.0 : -1.0;
  double prev_err = dir * (target - start);
  test::fly(ac, env, seconds, t, [&](const Sample& s) {
    r.worst_dh_ft = std::max(r.worst_dh_ft, std::abs(m_to_ft(s.h_m - h0)));
    const double err = dir * (target - speed(s));  // > 0 until the target is passed
    if (std::abs(err) < reach_tol) r.reached = true;
    r.overshoot = std::max(r.overshoot, -err);
    if ((err < -reach_tol / 4) != (prev_err < -reach_tol / 4)) ++r.sign_changes;
    prev_err = err;
    r.final_err = std::abs(err);
  });
  return r;
}

TEST_P(Behaviour, LevelDecelerationHoldsAltitude_Fig12_5) {
  const Profile& p = GetParam();
  Aircraft ac = make(p.level_ft, p.fast_kt);
  const LevelChange r = level_change(ac, env_, false, p.slow_kt, 1.0, 400);
  EXPECT_TRUE(r.reached);
  EXPECT_LE(r.worst_dh_ft, 100.0);
  EXPECT_LE(r.overshoot, 3.0) << "kt past the target";
  EXPECT_LE(r.sign_changes, 1) << "oscillation";
  EXPECT_LE(r.final_err, 1.0);
}

TEST_P(Behaviour, LevelAccelerationHoldsAltitude_Fig12_6) {
  const Profile& p = GetParam();
  Aircraft ac = make(p.level_ft, p.slow_kt);
  const LevelChange r = level_change(ac, env_, false, p.fast_kt - 10, 1.0, 500);
  EXPECT_TRUE(r.reached);
  EXPECT_LE(r.worst_dh_ft, 100.0);
  EXPECT_LE(r.overshoot, 3.0) << "kt past the target";
  EXPECT_LE(r.sign_changes, 1) << "oscillation";
  EXPECT_LE(r.final_err, 1.0);
}

// Figures 12.7/12.8: M0.80 -> M0.60 at FL300 and back.
TEST_P(JetBehaviour, MachChangesAtFL300HoldAltitude_Fig12_7_12_8) {
  const double h = ft_to_m(30000);
  // A late-cruise mass (1.1 m_min), at which M0.60 at FL300 is above the buffet-limited minimum
  // speed of every jet of the fleet (the heavy's minimum at m_ref is about M0.66; the envelope
  // clamp is tested separately).
  const double m = 1.1 * type_->m_min_kg;
  ASSERT_LT(atmosphere::cas_to_mach(perf::min_speed_cas_mps(*type_, test::global_params(),
                                                            perf::Config::clean, m, h, 0.0),
                                    h),
            0.59);
  Aircraft ac(*model_, test::level_state(h, atmosphere::mach_to_cas(0.80, h), m), env_);
  const LevelChange down = level_change(ac, env_, true, 0.60, 0.003, 500);
  EXPECT_TRUE(down.reached);
  EXPECT_LE(down.worst_dh_ft, 100.0);
  EXPECT_LE(down.overshoot, 0.005);
  EXPECT_LE(down.sign_changes, 1);
  EXPECT_LE(down.final_err, 0.003);
  const LevelChange up = level_change(ac, env_, true, 0.80, 0.003, 600);
  EXPECT_TRUE(up.reached);
  EXPECT_LE(up.worst_dh_ft, 100.0);
  EXPECT_LE(up.overshoot, 0.005);
  EXPECT_LE(up.sign_changes, 1);
  EXPECT_LE(up.final_err, 0.003);
}

// L§12.3: a speed below the envelope is not flown: the target is clamped to the minimum speed
// of the configuration flown. The command is 0.8 of the clean minimum (or just above the
// landing-configuration minimum, below which commands are refused): the flaps come out and
// the target never goes below the minimum of the setting flown.
TEST_P(Behaviour, SpeedBelowEnvelopeIsClampedToMinimumSpeed_Sec12_3) {
  const Profile& p = GetParam();
  Aircraft ac = make(p.level_ft, p.slow_kt);
  const perf::GlobalParams& g = test::global_params();
  const auto v_min_in = [&](const Sample& s, perf::Config cfg) {  // at the current mass
    return perf::min_speed_cas_mps(*type_, g, cfg, ac.state().mass_kg, s.h_m, 0.0);
  };
  const auto v_min = [&](const Sample& s) { return v_min_in(s, ac.last_step().config); };
  const Sample s0 = test::sample_of(ac, env_, 0);
  const double v_cmd =
      std::max(0.8 * v_min_in(s0, perf::Config::clean), ac.min_command_cas_mps() + kt_to_mps(1));
  EXPECT_THROW(ac.command_speed_cas(ac.min_command_cas_mps() - kt_to_mps(1)), Error);
  ac.command_speed_cas(v_cmd);
  double t = 0, worst_below_kt = -1e9;
  test::fly(ac, env_, 400, t, [&](const Sample& s) {
    EXPECT_GE(s.speed_target, v_min(s) - 0.01);  // target from the step start
    worst_below_kt = std::max(worst_below_kt, mps_to_kt(v_min(s) - s.cas_mps));
  });
  EXPECT_NEAR(ac.last_step().speed_target,
              std::max(v_cmd, v_min(test::sample_of(ac, env_, t))), 0.01);
  EXPECT_LT(worst_below_kt, 3.0) << "kt below the minimum speed";
  EXPECT_NEAR(m_to_ft(ac.state().position.h_m), p.level_ft, 100.0);
}

// Figure 4.20, §14 E28: a commanded vertical speed is held (dual-control CVS) within 100 ft/min
// once settled, speed held by the throttle, and the level-off at the target is clean.
TEST_P(Behaviour, CommandedVerticalSpeedIsHeld_Fig4_20) {
  const Profile& p = GetParam();
  Aircraft ac = make(p.vs_from_ft, p.vs_cas_kt);
  ac.command_altitude(ft_to_m(p.vs_to_ft), fpm_to_mps(p.vs_fpm));
  double t = 0, worst_fpm = 0, worst_kt = 0, overshoot_ft = 0;
  bool cvs = false;
  test::fly(ac, env_, 1200, t, [&](const Sample& s) {
    const double togo_ft = p.vs_to_ft - m_to_ft(s.h_m);
    cvs |= control::is_cvs(s.region);
    if (t > 30 && togo_ft > 500) {
      worst_fpm = std::max(worst_fpm, std::abs(mps_to_fpm(s.hdot_mps) - p.vs_fpm));
      worst_kt = std::max(worst_kt, std::abs(mps_to_kt(s.cas_mps) - p.vs_cas_kt));
    }
    overshoot_ft = std::max(overshoot_ft, -togo_ft);
  });
  EXPECT_TRUE(cvs);
  EXPECT_LE(worst_fpm, 100.0) << "vertical speed once settled";
  EXPECT_LE(worst_kt, 5.0) << "speed held by the throttle";
  EXPECT_LE(overshoot_ft, 50.0);
  EXPECT_NEAR(m_to_ft(ac.state().position.h_m), p.vs_to_ft, 20.0);
}

// Seed 7.3 and Figure 8.11: heading changes of 30, 90, 180 and 270 deg, with and without a
// commanded direction. Rolls to the nominal bank within about 3 s, turns the right way, and
// captures with less than 2 deg overshoot.
TEST_P(Behaviour, HeadingChangesTurnTheRightWayAndCapture_Sec7_3) {
  const Profile& p = GetParam();
  const double phi_nom = test::global_params().bank_nom_other_rad;
  struct Turn {
    double change_deg;
    control::TurnDirection dir;
    double expected_deg;  // signed heading change flown (+ right)
  };
  const Turn turns[] = {
      {30, control::TurnDirection::shortest, 30},   {90, control::TurnDirection::shortest, 90},
      {180, control::TurnDirection::shortest, 180},  // tie: right [PROPOSED]
      {270, control::TurnDirection::shortest, -90}, {30, control::TurnDirection::left, -330},
      {90, control::TurnDirection::left, -270},     {180, control::TurnDirection::left, -180},
      {270, control::TurnDirection::left, -90},     {270, control::TurnDirection::right, 270},
      {-30, control::TurnDirection::right, 330},
  };
  for (const Turn& tc : turns) {
    Aircraft ac = make(p.level_ft, p.slow_kt);
    const double psi0 = ac.state().psi_rad;
    ac.command_heading(units::wrap_2pi(psi0 + deg_to_rad(tc.change_deg)), tc.dir);
    double t = 0, turned = 0, prev_psi = psi0, t_bank = -1, worst_dh = 0;
    double max_past_deg = 0;
    const double h0 = ac.state().position.h_m;
    test::fly(ac, env_, 600, t, [&](const Sample& s) {
      turned += units::wrap_pi(s.psi_rad - prev_psi);
      prev_psi = s.psi_rad;
      if (t_bank < 0 && std::abs(s.phi_rad) >= 0.9 * phi_nom) t_bank = t;
      const double past =
          std::copysign(1.0, tc.expected_deg) * (rad_to_deg(turned) - tc.expected_deg);
      max_past_deg = std::max(max_past_deg, past);
      worst_dh = std::max(worst_dh, std::abs(m_to_ft(s.h_m - h0)));
    });
    const std::string what =
        std::to_string(tc.change_deg) + " deg, dir " + std::to_string(static_cast<int>(tc.dir));
    EXPECT_NEAR(rad_to_deg(turned), tc.expected_deg, 0.5) << what;
    if (std::abs(tc.expected_deg) > 20) {
      EXPECT_GT(t_bank, 0.0) << what;
      EXPECT_LE(t_bank, 3.5) << what << ": time to 90 % of the nominal bank";
    }
    EXPECT_LT(max_past_deg, 2.0) << what << ": overshoot";
    EXPECT_LE(worst_dh, 100.0) << what << ": altitude in the turn";
  }
}

// No speed commanded: the aircraft climbs on its type's climb schedule (CAS below FL100 and
// above, Mach above the crossover) and descends on the descent schedule / Tables 5.2-5.3,
// within 5 kt (0.01 Mach) of the schedule once settled after each schedule change.
TEST_P(Behaviour, ScheduleIsFlownWhenNoSpeedIsCommanded_Sec5_2_3) {
  const Profile& p = GetParam();
  const double top_ft = p.jet ? 35000 : p.climb_to_ft;
  for (const bool climb : {true, false}) {
    SCOPED_TRACE(climb ? "climb" : "descent");
    Aircraft ac = climb ? make(p.climb_from_ft, p.climb_cas_kt) : make(top_ft, p.desc_cas_kt);
    ac.command_speed_schedule();
    const double to_ft = climb ? top_ft : p.climb_from_ft;
    ac.command_altitude(ft_to_m(to_ft));
    double t = 0, t_change = 0, prev_target = -1, worst_kt = 0, worst_mach = 0;
    int checked = 0;
    test::fly(ac, env_, 3600, t, [&](const Sample& s) {
      // A schedule step (FL100, crossover) or a Table 5.2 slope restarts the settling time.
      if (std::abs(s.speed_target - prev_target) > 1e-3 * std::abs(prev_target)) t_change = t;
      prev_target = s.speed_target;
      if (t - t_change < 150 || std::abs(to_ft - m_to_ft(s.h_m)) < 1000) return;
      ++checked;
      if (s.unit == control::SpeedUnit::cas)
        worst_kt = std::max(worst_kt, std::abs(mps_to_kt(s.cas_mps - s.speed_target)));
      else
        worst_mach = std::max(worst_mach, std::abs(s.mach - s.speed_target));
    });
    EXPECT_GT(checked, 100) << "settled samples";
    EXPECT_LE(worst_kt, 5.0);
    EXPECT_LE(worst_mach, 0.01);
    EXPECT_NEAR(m_to_ft(ac.state().position.h_m), to_ft, 20.0);
  }
}

// Figure 12.9, AT-12-10, §14 D26: speed changes during a climb are graceful: each speed is
// captured with <= 5 kt overshoot, the altitude never goes down by more than 50 ft, and the
// ramps keep C_L from "violent" stick inputs: the digest's C_L change per step <= 0.1 for the
// jets (MD-80 at C_L ~ 0.4, i.e. about 0.25 g), and for every type a load-factor change per step
// |dC_L| / C_L <= 0.25 [PROPOSED: the same 0.25 g, scaled to the type's own C_L].
TEST_P(Behaviour, ClimbWithSpeedChangesIsSmooth_Fig12_9) {
  const Profile& p = GetParam();
  const double v0 = p.jet ? 250 : p.climb_cas_kt;
  const double speeds[3] = {p.jet ? 320 : v0 + 20, p.jet ? 280 : v0 - 5, p.jet ? 300 : v0 + 10};
  const double at_s[3] = {30, 400, 700};
  Aircraft ac = make(p.climb_from_ft, v0);
  ac.command_altitude(ft_to_m(p.climb_to_ft));
  double t = 0, max_dcl = 0, max_dn = 0, prev_cl = ac.last_step().cl, h_max = 0, worst_drop_ft = 0;
  double overshoot_kt[3] = {0, 0, 0};
  double prev_cmd = v0;
  for (int k = 0; k < 3; ++k) {
    test::fly(ac, env_, at_s[k] - t, t, [&](const Sample& s) {
      max_dcl = std::max(max_dcl, std::abs(s.cl - prev_cl));
      max_dn = std::max(max_dn, std::abs(s.cl - prev_cl) / prev_cl);
      prev_cl = s.cl;
      h_max = std::max(h_max, s.h_m);
      worst_drop_ft = std::max(worst_drop_ft, m_to_ft(h_max - s.h_m));
      if (k > 0) {
        const double dir = speeds[k - 1] > prev_cmd ? 1.0 : -1.0;
        overshoot_kt[k - 1] =
            std::max(overshoot_kt[k - 1], dir * (mps_to_kt(s.cas_mps) - speeds[k - 1]));
      }
    });
    if (k > 0) prev_cmd = speeds[k - 1];
    ac.command_speed_cas(kt_to_mps(speeds[k]));
  }
  test::fly(ac, env_, 1800, t, [&](const Sample& s) {
    max_dcl = std::max(max_dcl, std::abs(s.cl - prev_cl));
    max_dn = std::max(max_dn, std::abs(s.cl - prev_cl) / prev_cl);
    prev_cl = s.cl;
    const double dir = speeds[2] > prev_cmd ? 1.0 : -1.0;
    overshoot_kt[2] = std::max(overshoot_kt[2], dir * (mps_to_kt(s.cas_mps) - speeds[2]));
  });
  for (int k = 0; k < 3; ++k) EXPECT_LE(overshoot_kt[k], 5.0) << "speed " << speeds[k];
  EXPECT_LE(worst_drop_ft, 50.0);
  if (p.jet) {
    EXPECT_LE(max_dcl, 0.1) << "largest C_L change in one step";
  }
  EXPECT_LE(max_dn, 0.25) << "largest relative C_L (load factor) change in one step";
  EXPECT_NEAR(m_to_ft(ac.state().position.h_m), p.climb_to_ft, 20.0);
  EXPECT_NEAR(mps_to_kt(test::sample_of(ac, env_, t).cas_mps), speeds[2], 2.0);
}

// Random sequences of valid commands (fixed seed) never leave the envelope, never make NaN:
// in calm ISA air, and on a hot day (ISA +15 K) in a sheared wind (10 kt at the surface to
// 100 kt at FL350, veering).
TEST_P(Behaviour, RandomCommandsStayInsideTheEnvelope) {
  const Profile& p = GetParam();
  const perf::AircraftType& t = *type_;
  const perf::GlobalParams& g = test::global_params();
  const dynamics::WindField wind({{0.0, deg_to_rad(270), kt_to_mps(10)},
                                  {ft_to_m(10000), deg_to_rad(250), kt_to_mps(40)},
                                  {ft_to_m(35000), deg_to_rad(280), kt_to_mps(100)}});
  const dynamics::Environment calm{}, windy{&wind, 15.0};
  for (const dynamics::Environment* env : {&calm, &windy}) {
    SCOPED_TRACE(env->wind ? "ISA+15, sheared wind" : "calm ISA");
    std::mt19937 rng(20261212u);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double h_lo = ft_to_m(2000);
    const double h_hi =
        std::min(t.h_mo_m, perf::max_altitude_m(t, mass(), env->dT_K)) - ft_to_m(2000);
    Aircraft ac(*model_, test::level_state(ft_to_m(p.level_ft), kt_to_mps(p.slow_kt), mass()),
                *env);
    double time = 0;
    int commands = 0, violations = 0;
    bool nan = false;
    double worst_over_kt = -1e9, worst_under_kt = -1e9, worst_mach_over = -1e9;
    for (int k = 0; k < 40; ++k) {
      const double r = u01(rng);
      if (r < 0.35) {
        const double h = h_lo + (h_hi - h_lo) * u01(rng);
        if (u01(rng) < 0.3)
          ac.command_altitude(h, fpm_to_mps(500 + 1500 * u01(rng)));
        else
          ac.command_altitude(h);
      } else if (r < 0.6) {
        const double vmin = perf::min_speed_cas_mps(t, g, perf::Config::clean, mass(),
                                                    ac.state().position.h_m, env->dT_K);
        ac.command_speed_cas(vmin + (t.vmo_cas_mps - vmin) * u01(rng));
      } else if (r < 0.7 && p.jet) {
        ac.command_speed_mach(0.5 + (t.mmo - 0.5) * u01(rng));
      } else if (r < 0.8) {
        ac.command_speed_schedule();
      } else {
        const auto dir = static_cast<control::TurnDirection>(rng() % 3);
        ac.command_heading(2 * std::numbers::pi * u01(rng), dir);
      }
      ++commands;
      test::fly(ac, *env, 60 + 120 * u01(rng), time, [&](const Sample& s) {
        nan |= !(std::isfinite(s.h_m) && std::isfinite(s.cas_mps) && std::isfinite(s.cl) &&
                 std::isfinite(s.thrust_N) && std::isfinite(s.psi_rad) && std::isfinite(s.phi_rad));
        const double vmin = perf::stall_speed_cas_mps(t, perf::Config::clean, ac.state().mass_kg);
        const double vmax = perf::max_speed_cas_mps(t, s.h_m, env->dT_K);
        worst_over_kt = std::max(worst_over_kt, mps_to_kt(s.cas_mps - vmax));
        worst_under_kt = std::max(worst_under_kt, mps_to_kt(vmin - s.cas_mps));
        worst_mach_over = std::max(worst_mach_over, s.mach - t.mmo);
        if (s.cl > ac.model().cl_limit(perf::Config::clean) + 1e-9 || s.h_m < 0) ++violations;
      });
    }
    EXPECT_FALSE(nan);
    EXPECT_EQ(violations, 0);
    EXPECT_LE(worst_over_kt, 5.0) << "CAS above V_MO";
    EXPECT_LE(worst_mach_over, 0.01) << "Mach above M_MO";
    EXPECT_LE(worst_under_kt, -5.0) << "CAS must stay 5 kt above the 1-g stall speed";
    EXPECT_EQ(commands, 40);
  }
}

INSTANTIATE_TEST_SUITE_P(OpenFleet, Behaviour, ::testing::ValuesIn(kProfiles), name_of);
std::vector<Profile> jets() {
  std::vector<Profile> v;
  for (const Profile& p : kProfiles)
    if (p.jet) v.push_back(p);
  return v;
}
INSTANTIATE_TEST_SUITE_P(OpenFleet, JetBehaviour, ::testing::ValuesIn(jets()), name_of);

}  // namespace
}  // namespace tgf

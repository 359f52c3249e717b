// Crossing restrictions and top of descent flown closed loop with the open fleet in fast time
// (seed 10.3; issue 11 item 1). A synthetic straight northbound route: the distances to the
// restricted fixes fall with the ground speed each step, as the route manager's along-track
// distance to go would. The planner's targets reach the aircraft through Aircraft::set_vertical.
// Acceptance (issue 11): each restriction met within 200 ft and 10 kt at its fix for a twin
// jet, a four-engine jet and a turboprop, calm and with a 50 kt tail wind; descent begins near
// the computed top of descent (not at once, not late); no level-off/descent oscillation; a
// restriction that cannot be met is predicted with its amount.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "adm/atmosphere.h"
#include "adm/guidance/vertical/crossing_planner.h"
#include "fleet_support.h"
#include "tests/adm/seed_step.h"

namespace tgf::vertical {
namespace {

using units::ft_to_m;
using units::kt_to_mps;
using units::m_to_ft;
using units::m_to_nm;
using units::mps_to_fpm;
using units::mps_to_kt;
using units::nm_to_m;

using test::kDt_s;

struct Crossing {
  std::uint32_t id = 0;
  double h_ft = 0, cas_kt = 0;
};

struct Flight {
  std::vector<Crossing> crossed;
  double tod_predicted_m = 0;   // first computed distance from the start to the TOD
  double descent_start_m = -1;  // ground distance flown when the descent began
  double climb_start_s = -1;
  int descent_entries = 0;      // times the aircraft entered a descent (hysteresis)
  int vs_reversals = 0;         // descending <-> climbing reversals
  VerticalTarget first;
  std::vector<double> hdot_fpm;  // every step
};

class Harness {
 public:
  /// Level at h_ft flying the pair cas_kt / mach (whichever governs there).
  Harness(const perf::AircraftType& t, double h_ft, double cas_kt, double mach, double tail_kt)
      : type_(t),
        model_(t, test::global_params(), kDt_s),
        wind_(dynamics::WindField::constant(std::numbers::pi, kt_to_mps(tail_kt))),
        env_{&wind_, 0.0},
        ac_(model_,
            test::level_state(ft_to_m(h_ft),
                              std::min(kt_to_mps(cas_kt), atmosphere::mach_to_cas(mach, ft_to_m(h_ft))),
                              t.m_ref_kg),
            env_),
        planner_(t, test::global_params()) {
    own_speed(cas_kt, mach);
  }

  /// The pilot's own descent speed (a CAS/Mach pair); the aircraft starts flying it.
  void own_speed(double cas_kt, double mach) {
    cas_ = kt_to_mps(cas_kt);
    mach_ = mach;
    ac_.command_speed_cas_mach(cas_, mach_);
  }

  Flight fly(std::vector<PlannedFix> fixes, double max_s) {
    Flight f;
    double flown_m = 0, t = 0;
    bool down = false, up = false;
    std::size_t next = 0;  // first fix still ahead
    while (t < max_s && next < fixes.size()) {
      const auto& x = ac_.state();
      const auto c = atmosphere::conditions(x.position.h_m);
      const double gs = x.tas_mps * std::cos(x.gamma_rad) + wind_.at(x.position.h_m).north_mps;
      PlannerInput in;
      in.h_m = x.position.h_m;
      in.tas_mps = x.tas_mps;
      in.cas_mps = atmosphere::tas_to_cas(x.tas_mps, c);
      in.ground_speed_mps = gs;
      in.mass_kg = x.mass_kg;
      in.descent_cas_mps = cas_;
      in.descent_mach = mach_;
      in.fixes = std::span<const PlannedFix>(fixes).subspan(next);
      const VerticalTarget v = planner_.step(in);
      if (t == 0) {
        f.first = v;
        f.tod_predicted_m = v.tod_distance_m;
      }
      apply(v);
      ac_.step(env_);
      if (trace_ && std::fmod(t, 20.0) < kDt_s / 2)
        std::printf("t %6.0f d %6.1f h %6.0f hdot %6.0f cas %5.1f ph %d vs %5.0f htgt %6.0f spd %d %5.1f reg %d tod %6.1f miss %d %6.0f\n", t,
                    m_to_nm(fixes[next].distance_m), m_to_ft(ac_.state().position.h_m),
                    mps_to_fpm(ac_.state().tas_mps * std::sin(ac_.state().gamma_rad)),
                    mps_to_kt(in.cas_mps), static_cast<int>(v.phase), mps_to_fpm(v.vs_mps),
                    m_to_ft(v.h_m), static_cast<int>(v.speed.kind), mps_to_kt(v.speed.value),
                    static_cast<int>(ac_.last_step().region), m_to_nm(v.tod_distance_m),
                    v.miss_index, m_to_ft(v.miss_m));
      t += kDt_s;
      flown_m += gs * kDt_s;
      for (auto& fx : fixes) fx.distance_m -= gs * kDt_s;
      const double hdot_fpm = mps_to_fpm(ac_.state().tas_mps * std::sin(ac_.state().gamma_rad));
      f.hdot_fpm.push_back(hdot_fpm);
      if (!down && hdot_fpm < -300) {
        down = true;
        ++f.descent_entries;
        if (f.descent_start_m < 0) f.descent_start_m = flown_m;
        if (up) ++f.vs_reversals;
        up = false;
      } else if (down && hdot_fpm > -50) {
        down = false;
      }
      if (!up && hdot_fpm > 300) {
        up = true;
        if (f.climb_start_s < 0) f.climb_start_s = t;
        if (f.descent_entries > 0 && !down) ++f.vs_reversals;
      } else if (up && hdot_fpm < 50) {
        up = false;
      }
      while (next < fixes.size() && fixes[next].distance_m <= 0.0) {
        const auto& s = ac_.state();
        Crossing cr;
        cr.id = fixes[next].id;
        cr.h_ft = m_to_ft(s.position.h_m);
        cr.cas_kt = mps_to_kt(atmosphere::tas_to_cas(s.tas_mps, s.position.h_m));
        f.crossed.push_back(cr);
        ++next;
      }
    }
    return f;
  }

  Aircraft& aircraft() { return ac_; }
  const perf::AircraftType& type() const { return type_; }

 private:
  void apply(const VerticalTarget& v) { ac_.set_vertical(v); }

  const perf::AircraftType& type_;
  AircraftModel model_;
  dynamics::WindField wind_;
  dynamics::Environment env_;
  Aircraft ac_;
  CrossingPlanner planner_;
  bool trace_ = std::getenv("TGF_TRACE") != nullptr;
  double cas_ = 0, mach_ = 0;
};

PlannedFix fix(std::uint32_t id, double d_nm, AltitudeRestriction a, SpeedRestriction s = {}) {
  return {id, nm_to_m(d_nm), {a, s}};
}

struct Case {
  const char* code;
  double h_ft, cas_kt, mach;      // start: level, flying its descent pair
  double fix_nm, fix_ft, fix_kt;  // one "at" restriction with a speed
  double tail_kt;
};
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.code << "_tail" << c.tail_kt;
}
std::string name_of(const ::testing::TestParamInfo<Case>& p) {
  return std::string(p.param.code) + "_tail" + std::to_string(static_cast<int>(p.param.tail_kt));
}

class CrossingRestriction : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    type_ = test::fleet_type(GetParam().code);
    ASSERT_NE(type_, nullptr) << "the shipped fleet is broken: open fleet type " << GetParam().code
                              << " not found";
  }
  const perf::AircraftType* type_ = nullptr;
};

TEST_P(CrossingRestriction, MetAtTheFixAfterADescentFromTheTopOfDescent_Sec10_3) {
  const Case& c = GetParam();
  Harness hn(*type_, c.h_ft, c.cas_kt, c.mach, c.tail_kt);
  const Flight f = hn.fly(
      {fix(1, c.fix_nm, AltitudeRestriction::at(ft_to_m(c.fix_ft)),
           SpeedRestriction::cas(kt_to_mps(c.fix_kt)))},
      4 * 3600);
  ASSERT_EQ(f.crossed.size(), 1u);
  EXPECT_NEAR(f.crossed[0].h_ft, c.fix_ft, 200.0) << "altitude at the fix";
  EXPECT_NEAR(f.crossed[0].cas_kt, c.fix_kt, 10.0) << "CAS at the fix";
  EXPECT_EQ(f.first.miss_index, -1) << "a reachable restriction is not reported missed";
  EXPECT_EQ(f.first.phase, VerticalPhase::level_to_tod) << "stays at its altitude first";
  // The descent starts at the computed TOD less the seed's 1 nm lead: not at once, not late.
  ASSERT_GT(f.descent_start_m, 0.0);
  const double expected_m = f.tod_predicted_m - nm_to_m(1.0);
  EXPECT_GT(f.descent_start_m, nm_to_m(5.0)) << "descended at once";
  EXPECT_NEAR(m_to_nm(f.descent_start_m), m_to_nm(expected_m), 3.0)
      << "TOD predicted " << m_to_nm(f.tod_predicted_m) << " nm from the start";
  EXPECT_EQ(f.descent_entries, 1) << "level-off/descent oscillation";
  EXPECT_EQ(f.vs_reversals, 0);
}

// Twin jets, a four-engine jet and turboprops of the open fleet, calm and 50 kt tail wind.
const Case kCases[] = {
    {"A320", 35000, 290, 0.78, 160, 11000, 250, 0},  {"A320", 35000, 290, 0.78, 160, 11000, 250, 50},
    {"B738", 35000, 290, 0.78, 160, 11000, 250, 0},  {"B738", 35000, 290, 0.78, 160, 11000, 250, 50},
    {"B744", 35000, 300, 0.84, 170, 11000, 250, 0},  {"B744", 35000, 300, 0.84, 170, 11000, 250, 50},
    {"AT72", 20000, 220, 0.5, 90, 8000, 180, 0},     {"AT72", 20000, 220, 0.5, 90, 8000, 180, 50},
    {"DH8D", 22000, 240, 0.55, 100, 8000, 200, 0},    {"DH8D", 22000, 240, 0.55, 100, 8000, 200, 50},
};
INSTANTIATE_TEST_SUITE_P(OpenFleet, CrossingRestriction, ::testing::ValuesIn(kCases), name_of);

class CrossingScenario : public ::testing::Test {
 protected:
  const perf::AircraftType* type(const char* code) {
    const perf::AircraftType* t = test::fleet_type(code);
    if (!t) ADD_FAILURE() << "open fleet type " << code << " not found";
    return t;
  }
};

// A STAR-like arrival from FL350: at or below FL240, a window FL130-FL150 at 280 kt, then
// 10,000 ft at 250 kt; planned in order, each met, descents without reversals.
TEST_F(CrossingScenario, StarWithThreeRestrictionsIsFlownInOrder) {
  for (const double tail_kt : {0.0, 50.0}) {
    const perf::AircraftType* t = type("A320");
    if (!t) return;
    Harness hn(*t, 35000, 300, 0.78, tail_kt);
    const Flight f = hn.fly(
        {fix(1, 120, AltitudeRestriction::at_or_below(ft_to_m(24000))),
         fix(2, 160, AltitudeRestriction::window(ft_to_m(13000), ft_to_m(15000)),
             SpeedRestriction::cas(kt_to_mps(280))),
         fix(3, 200, AltitudeRestriction::at(ft_to_m(10000)), SpeedRestriction::cas(kt_to_mps(250)))},
        4 * 3600);
    ASSERT_EQ(f.crossed.size(), 3u);
    EXPECT_LE(f.crossed[0].h_ft, 24000 + 200.0) << "tail " << tail_kt;
    EXPECT_GE(f.crossed[1].h_ft, 13000 - 200.0) << "tail " << tail_kt;
    EXPECT_LE(f.crossed[1].h_ft, 15000 + 200.0) << "tail " << tail_kt;
    EXPECT_LE(f.crossed[1].cas_kt, 280 + 10.0) << "tail " << tail_kt;
    EXPECT_NEAR(f.crossed[2].h_ft, 10000, 200.0) << "tail " << tail_kt;
    EXPECT_NEAR(f.crossed[2].cas_kt, 250, 10.0) << "tail " << tail_kt;
    EXPECT_EQ(f.first.miss_index, -1);
    EXPECT_EQ(f.vs_reversals, 0) << "tail " << tail_kt;
    EXPECT_LE(f.descent_entries, 3) << "tail " << tail_kt;
  }
}

/// Vertical-speed sign changes of a time history (dt steps): a sign is descending (< -300 ft/min),
/// level (within +-100 ft/min) or climbing (> 300 ft/min) once held 10 s; counts the changes of
/// sign and the descent -> level -> descent reversals.
struct SignChanges {
  int changes = 0, descent_level_descent = 0;
};
SignChanges count_sign_changes(const std::vector<double>& hdot_fpm) {
  SignChanges c;
  int held = 0, candidate = 0, held_n = 0;
  int before_level = 0;  // the sign before the present level segment
  const int hold_n = static_cast<int>(10.0 / kDt_s);
  for (const double v : hdot_fpm) {
    const int sgn = v < -300 ? -1 : v > 300 ? 1 : std::abs(v) <= 100 ? 0 : candidate;
    if (sgn == candidate) {
      ++held_n;
    } else {
      candidate = sgn;
      held_n = 1;
    }
    if (held_n == hold_n && candidate != held) {
      ++c.changes;
      if (candidate == 0) before_level = held;
      if (held == 0 && candidate == -1 && before_level == -1) ++c.descent_level_descent;
      held = candidate;
    }
  }
  return c;
}

// The oscillation check, on a plain descent with restrictions: from FL250 at 300 kt,
// at or below FL200 40 nm ahead, then 10,000 ft at 250 kt 95 nm ahead (a continuous descent is
// possible): counted from the vertical speed itself, at most one descent -> level -> descent
// reversal and no climb, with and without a 50 kt tail wind, for the three engine types.
TEST_F(CrossingScenario, PlainDescentWithRestrictionsDoesNotOscillate) {
  for (const char* code : {"A320", "B744", "AT72"}) {
    for (const double tail_kt : {0.0, 50.0}) {
      const perf::AircraftType* t = type(code);
      if (!t) return;
      const bool prop = t->engine_type == perf::EngineType::turboprop;
      Harness hn(*t, prop ? 20000 : 25000, prop ? 240 : 300, prop ? 0.5 : 0.78, tail_kt);
      const Flight f = hn.fly(
          {fix(1, 40, AltitudeRestriction::at_or_below(ft_to_m(prop ? 16000 : 20000))),
           fix(2, 95, AltitudeRestriction::at(ft_to_m(10000)),
               SpeedRestriction::cas(kt_to_mps(prop ? 200 : 250)))},
          3 * 3600);
      const SignChanges c = count_sign_changes(f.hdot_fpm);
      std::printf("%s tail %.0f: %d sign changes, %d descent-level-descent\n", code, tail_kt,
                  c.changes, c.descent_level_descent);
      ASSERT_EQ(f.crossed.size(), 2u) << code;
      EXPECT_NEAR(f.crossed[1].h_ft, 10000, 200.0) << code << " tail " << tail_kt;
      EXPECT_LE(c.descent_level_descent, 1) << code << " tail " << tail_kt;
      // level -> descent -> (level -> descent) -> level: at most four changes
      EXPECT_LE(c.changes, 4) << code << " tail " << tail_kt;
      EXPECT_EQ(f.vs_reversals, 0) << code << " tail " << tail_kt;
    }
  }
}

// The same for a turboprop: from 20,000 ft, at or below 16,000 ft, a window 9,000-11,000 ft at
// 200 kt, then 6,000 ft at 180 kt; and for the four-engine jet on the jet STAR.
TEST_F(CrossingScenario, StarForATurbopropAndAFourEngineJet) {
  for (const double tail_kt : {0.0, 50.0}) {
    if (const perf::AircraftType* t = type("AT72")) {
      Harness hn(*t, 20000, 220, 0.5, tail_kt);
      const Flight f = hn.fly(
          {fix(1, 40, AltitudeRestriction::at_or_below(ft_to_m(16000))),
           fix(2, 75, AltitudeRestriction::window(ft_to_m(9000), ft_to_m(11000)),
               SpeedRestriction::cas(kt_to_mps(200))),
           fix(3, 100, AltitudeRestriction::at(ft_to_m(6000)), SpeedRestriction::cas(kt_to_mps(180)))},
          4 * 3600);
      ASSERT_EQ(f.crossed.size(), 3u);
      EXPECT_LE(f.crossed[0].h_ft, 16000 + 200.0) << "AT72 tail " << tail_kt;
      EXPECT_GE(f.crossed[1].h_ft, 9000 - 200.0) << "AT72 tail " << tail_kt;
      EXPECT_LE(f.crossed[1].h_ft, 11000 + 200.0) << "AT72 tail " << tail_kt;
      EXPECT_LE(f.crossed[1].cas_kt, 200 + 10.0) << "AT72 tail " << tail_kt;
      EXPECT_NEAR(f.crossed[2].h_ft, 6000, 200.0) << "AT72 tail " << tail_kt;
      EXPECT_NEAR(f.crossed[2].cas_kt, 180, 10.0) << "AT72 tail " << tail_kt;
      EXPECT_EQ(f.vs_reversals, 0) << "AT72 tail " << tail_kt;
    }
    if (const perf::AircraftType* t = type("B744")) {
      Harness hn(*t, 35000, 300, 0.84, tail_kt);
      const Flight f = hn.fly(
          {fix(1, 120, AltitudeRestriction::at_or_below(ft_to_m(24000))),
           fix(2, 170, AltitudeRestriction::window(ft_to_m(13000), ft_to_m(15000)),
               SpeedRestriction::cas(kt_to_mps(280))),
           fix(3, 210, AltitudeRestriction::at(ft_to_m(10000)), SpeedRestriction::cas(kt_to_mps(250)))},
          4 * 3600);
      ASSERT_EQ(f.crossed.size(), 3u);
      EXPECT_LE(f.crossed[0].h_ft, 24000 + 200.0) << "B744 tail " << tail_kt;
      EXPECT_GE(f.crossed[1].h_ft, 13000 - 200.0) << "B744 tail " << tail_kt;
      EXPECT_LE(f.crossed[1].h_ft, 15000 + 200.0) << "B744 tail " << tail_kt;
      EXPECT_NEAR(f.crossed[2].h_ft, 10000, 200.0) << "B744 tail " << tail_kt;
      EXPECT_NEAR(f.crossed[2].cas_kt, 250, 10.0) << "B744 tail " << tail_kt;
      EXPECT_EQ(f.vs_reversals, 0) << "B744 tail " << tail_kt;
    }
  }
}

// A restriction the aircraft cannot meet (FL350 to 10,000 ft in 25 nm) is predicted missed,
// with an amount that matches what is then flown, and is flown as steeply as idle and the speed
// brakes allow (well below an idle descent without them, seed 10.1.3 trigger 2).
TEST_F(CrossingScenario, RestrictionThatCannotBeMetIsPredictedWithTheAmount) {
  const perf::AircraftType* t = type("A320");
  if (!t) return;
  Harness hn(*t, 35000, 300, 0.78, 0);
  const Flight f = hn.fly({fix(7, 25, AltitudeRestriction::at(ft_to_m(10000)))}, 3600);
  ASSERT_EQ(f.crossed.size(), 1u);
  EXPECT_EQ(f.first.miss_index, 0);
  EXPECT_EQ(f.first.miss_id, 7u);
  const double predicted_ft = m_to_ft(f.first.miss_m);
  const double actual_ft = f.crossed[0].h_ft - 10000;
  EXPECT_GT(predicted_ft, 5000.0);
  EXPECT_GT(actual_ft, 5000.0);
  // The prediction assumes the steepest descent at once; the pitch-over takes some of it.
  EXPECT_NEAR(actual_ft, predicted_ft, 0.25 * predicted_ft + 1000.0);
  EXPECT_LT(f.crossed[0].h_ft, 35000 - 5000.0) << "descended as steeply as it could";
}

// A restriction above is climbed to at once (seed 10.3), and an at-or-above floor ahead of a
// lower fix is kept until it is passed.
TEST_F(CrossingScenario, RestrictionAboveIsClimbedToAtOnceAndFloorsAreKept) {
  const perf::AircraftType* t = type("B738");
  if (!t) return;
  Harness hn(*t, 10000, 280, 0.78, 0);
  const Flight f = hn.fly({fix(1, 80, AltitudeRestriction::at_or_above(ft_to_m(16000))),
                           fix(2, 130, AltitudeRestriction::at(ft_to_m(12000)))},
                          3600);
  ASSERT_EQ(f.crossed.size(), 2u);
  EXPECT_EQ(f.first.phase, VerticalPhase::climb);
  EXPECT_GE(f.climb_start_s, 0.0);
  EXPECT_LT(f.climb_start_s, 20.0) << "climbs at once";
  EXPECT_GE(f.crossed[0].h_ft, 16000 - 200.0);
  EXPECT_NEAR(f.crossed[1].h_ft, 12000, 200.0);
}

}  // namespace
}  // namespace tgf::vertical

// Approach energy management (seed 10.1, 10.2). References: the digest's worked examples and
// Figure 10.5 reference cases (spec/ch10-12-vertical-fte-validation.md §10.2, computed by hand
// from the seed's equations in US units), converted here with core/units.h.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "adm/atmosphere.h"
#include "adm/guidance/vertical/approach_energy.h"
#include "fleet_support.h"

namespace tgf::vertical {
namespace {

using units::deg_to_rad;
using units::ft_to_m;
using units::kt_to_mps;
using units::m_to_nm;
using units::nm_to_m;

constexpr double kFt2 = units::kFt_m * units::kFt_m;

// §10.2.1 worked example: clean jet at 7,000 ft AGL, 250 KIAS (TAS 279 kt), 21 nm to go,
// 135 kt at the threshold: e0 = 3.34e5 ft^2/s^2, e_t = 2.6e4, eg_n = -2.41 ft/s^2; at idle with
// L/D = 16, eg = -g/16 = -2.0 ft/s^2 > eg_n: urgency. dC_D,sb = 0.02 at C_L = 0.5 is worth
// 1.29 ft/s^2 (10.6).
TEST(ApproachEnergy, DigestWorkedExampleEnergyGradients_Eq10_1_to_10_6) {
  const double e0 = specific_energy(kt_to_mps(279), ft_to_m(7000));
  const double et = specific_energy(kt_to_mps(135), 0.0);
  EXPECT_NEAR(e0 / kFt2, 3.34e5, 0.03e5);  // the digest rounds: 3.36e5 by hand
  EXPECT_NEAR(et / kFt2, 2.6e4, 0.05e4);
  const double egn = needed_energy_gradient(et, e0, nm_to_m(21));
  EXPECT_NEAR(egn / units::kFt_m, -2.41, 0.03);
  const double m = 60000, w = m * units::kG0_mps2;
  const double eg = energy_gradient(0.0, w / 16.0, m);
  EXPECT_NEAR(eg / units::kFt_m, -2.01, 0.01);
  EXPECT_LT(egn, eg) << "needs more than it can lose: urgency (Figure 10.2)";
  EXPECT_NEAR((gradient_without_speed_brakes(eg, 0.02, 0.5) - eg) / units::kFt_m, 1.29, 0.01);
  EXPECT_NEAR(glide_ratio(nm_to_m(30), ft_to_m(10000)), 3.0, 1e-9);  // (10.5) "3:1 is typical"
}

// §10.2.2.1 worked example: segments 10, 8, 6 nm, course changes 30 and 60 deg, 268 kt, 30 deg
// bank: r_t = 1.818 nm, correction -0.218 nm, 23.78 nm (capped to 20 for eg_n).
TEST(ApproachEnergy, RouteDistanceCutsTheFlyByCorners_Eq10_7) {
  const double r = turn_radius_m(kt_to_mps(268), deg_to_rad(30));
  EXPECT_NEAR(m_to_nm(r), 1.818, 0.01);
  const std::vector<double> seg{nm_to_m(10), nm_to_m(8), nm_to_m(6)};
  const std::vector<double> turn{deg_to_rad(30), deg_to_rad(60)};
  EXPECT_NEAR(m_to_nm(route_distance_m(seg, turn, r)), 23.78, 0.01);
  EXPECT_NEAR(m_to_nm(route_distance_m(seg, {}, r)), 24.0, 1e-9);
}

// Figure 10.5 reference cases: threshold at the origin, final course 360 (outbound 180), OM
// 5 nm out, so Q = (0, -8) nm and d_P-rwy = 8 nm. Positions (east, north) nm, heading deg.
struct VecCase {
  double e_nm, n_nm, hdg_deg, d1_nm, d2_nm, x_nm;
  bool wedge;
};
TEST(ApproachEnergy, VectoredDistanceReferenceCases_Fig10_5) {
  const LocalizerGeometry loc{0, 0, deg_to_rad(180), nm_to_m(5)};
  const VecCase cases[] = {
      {5, 0, 180, 16.66, 10.00, 20.0, false},   // downwind east: 34.66 raw
      {-5, 0, 180, 16.66, 10.00, 20.0, false},  // downwind west
      {4, -12, 270, 1.69, 4.62, 14.31, false},  // base leg
      {10, -8, 270, 10.00, 0.00, 18.00, false}, // pointing at Q
      {5, 0, 0, -16.66, 10.00, 20.0, false},    // flying away: never meets the line
      {1, -15, 123, 0, 0, 15.03, true},         // inside the wedge: straight line
  };
  for (const VecCase& c : cases) {
    const VectoredDistance v =
        vectored_distance_to_runway(nm_to_m(c.e_nm), nm_to_m(c.n_nm), deg_to_rad(c.hdg_deg), loc);
    SCOPED_TRACE(testing::Message() << c.e_nm << "," << c.n_nm << " hdg " << c.hdg_deg);
    EXPECT_EQ(v.wedge, c.wedge);
    EXPECT_NEAR(m_to_nm(v.x_m), c.x_nm, 0.01);
    if (!c.wedge) {
      EXPECT_NEAR(m_to_nm(v.d1_m), c.d1_nm, 0.01);
      EXPECT_NEAR(m_to_nm(v.d2_m), c.d2_nm, 0.01);
    }
  }
  const VectoredDistance down =
      vectored_distance_to_runway(nm_to_m(5), 0, deg_to_rad(180), loc);
  EXPECT_NEAR(m_to_nm(down.raw_m), 34.66, 0.01) << "uncapped, for the glide ratio";
}

TEST(ApproachEnergy, FlapSetAndLimitSpeedsFollowTable10_1) {
  const perf::AircraftType* t = test::fleet_type("A320");
  ASSERT_TRUE(t) << "A320 not in the open fleet";
  const FlapSpeeds s = flap_speeds(*t, t->m_ref_kg);
  const double vref =
      1.3 * perf::stall_speed_cas_mps(*t, perf::Config::landing, t->m_ref_kg);
  EXPECT_NEAR(s.v_set[1], vref + kt_to_mps(80), 1e-9);
  EXPECT_NEAR(s.v_set[4], vref + kt_to_mps(20), 1e-9);
  for (int i = 1; i <= 4; ++i) EXPECT_NEAR(s.v_lim[i] - s.v_set[i], kt_to_mps(30), 1e-9);
  EXPECT_EQ(scheduled_flap(s.v_set[1] + 1.0, s), 0);
  EXPECT_EQ(scheduled_flap(s.v_set[2] - 0.1, s), 2);
  EXPECT_EQ(scheduled_flap(s.v_set[4] - 0.1, s), 4);
  EXPECT_EQ(config_of_flap(4), perf::Config::landing);
}

class EnergyManager : public ::testing::Test {
 protected:
  void SetUp() override {
    type_ = test::fleet_type("A320");
    ASSERT_TRUE(type_) << "A320 not in the open fleet";
  }
  // The worked example's situation: 7,000 ft above the runway, 21 nm, idle at L/D 16.
  EnergyInputs example(double cas_kt) const {
    EnergyInputs in;
    in.h_above_runway_m = ft_to_m(7000);
    in.cas_mps = kt_to_mps(cas_kt);
    in.tas_mps = atmosphere::cas_to_tas(in.cas_mps, in.h_above_runway_m);
    in.mass_kg = type_->m_ref_kg;
    in.drag_N = in.mass_kg * units::kG0_mps2 / 16.0;
    in.thrust_N = 0.0;
    in.cl = 0.5;
    in.x_raw_m = nm_to_m(21);
    in.target_tas_mps = kt_to_mps(135);
    return in;
  }
  const perf::AircraftType* type_ = nullptr;
};

TEST_F(EnergyManager, UrgencyRaisesFlapThenSpeedBrakesThenGear_Fig10_3) {
  ApproachEnergyManager m(*type_, type_->m_ref_kg);
  const FlapSpeeds& s = m.speeds();
  // Above the flaps1 limit speed: the speed brakes come first, then (5 s later) the gear.
  const double cas_kt = units::mps_to_kt(s.v_lim[1]) + 5.0;
  ASSERT_LT(kt_to_mps(cas_kt), s.v_le);
  EnergyInputs in = example(cas_kt);
  EXPECT_FALSE(m.step(in, 1.0).speed_brakes) << "en route: no urgency";
  m.set_state(ApproachState::prepare);
  EXPECT_TRUE(m.step(in, 1.0).speed_brakes);
  EXPECT_TRUE(m.last_decision().urgency);
  EXPECT_EQ(m.devices().flap, 0);
  EXPECT_FALSE(m.devices().gear_down);
  for (int i = 0; i < 4; ++i) EXPECT_FALSE(m.step(in, 1.0).gear_down) << "one step per 5 s";
  EXPECT_TRUE(m.step(in, 1.0).gear_down);
  // Below the flaps1 limit: the next urgency step is the flap.
  ApproachEnergyManager m2(*type_, type_->m_ref_kg);
  m2.set_state(ApproachState::prepare);
  EnergyInputs slow = example(units::mps_to_kt(s.v_lim[1]) - 5.0);
  ASSERT_GT(slow.cas_mps, s.v_set[1]) << "not yet scheduled";
  EXPECT_EQ(m2.step(slow, 1.0).flap, 1);
  EXPECT_FALSE(m2.devices().speed_brakes);
}

TEST_F(EnergyManager, SpeedBrakesRetractWhenNoLongerNeeded_Eq10_6) {
  ApproachEnergyManager m(*type_, type_->m_ref_kg);
  const double cas_kt = units::mps_to_kt(m.speeds().v_lim[1]) + 5.0;
  m.set_state(ApproachState::prepare);
  EnergyInputs in = example(cas_kt);
  ASSERT_TRUE(m.step(in, 1.0).speed_brakes);
  // Now shedding much more than needed, even without the brakes (10.6): they retract.
  in.drag_N = in.mass_kg * units::kG0_mps2 / 4.0;
  EXPECT_FALSE(m.step(in, 1.0).speed_brakes);
  EXPECT_TRUE(m.last_decision().retracted);
  // Shedding enough only with them: they stay.
  ApproachEnergyManager k(*type_, type_->m_ref_kg);
  k.set_state(ApproachState::prepare);
  EnergyInputs e = example(cas_kt);
  ASSERT_TRUE(k.step(e, 1.0).speed_brakes);
  const double egn = k.last_decision().eg_needed;
  // eg just below eg_n with the brakes, above it without them.
  const double eg = egn - 0.5 * units::kG0_mps2 * speed_brake_dcd(*type_) / e.cl;
  e.drag_N = -eg * e.mass_kg;
  EXPECT_TRUE(k.step(e, 1.0).speed_brakes);
  EXPECT_FALSE(k.last_decision().retracted);
}

TEST_F(EnergyManager, HighOnANormalGlideRatioIsExempt_Fig10_2) {
  ApproachEnergyManager m(*type_, type_->m_ref_kg);
  m.set_state(ApproachState::prepare);
  EnergyInputs in = example(300);
  in.h_above_runway_m = ft_to_m(10000);
  in.x_raw_m = nm_to_m(40);  // GR 4
  EXPECT_FALSE(m.step(in, 1.0).speed_brakes);
  EXPECT_TRUE(m.last_decision().exempt);
  in.x_raw_m = nm_to_m(20);  // GR 2: too high, urgency
  for (int i = 0; i < 6; ++i) m.step(in, 1.0);
  EXPECT_FALSE(m.last_decision().exempt);
  EXPECT_TRUE(m.devices().speed_brakes);
}

TEST_F(EnergyManager, SpeedBrakeTriggersAndLandingGear_Sec10_1_3) {
  ApproachEnergyManager m(*type_, type_->m_ref_kg);
  EnergyInputs in = example(250);
  in.x_raw_m = nm_to_m(200);  // no urgency
  in.expedite = true;
  EXPECT_TRUE(m.step(in, 1.0).speed_brakes) << "trigger 1 en route";
  in.expedite = false;
  in.restriction_missed = true;
  EXPECT_TRUE(m.step(in, 1.0).speed_brakes) << "trigger 2";
  in.restriction_missed = false;
  EXPECT_FALSE(m.step(in, 1.0).speed_brakes);
  m.set_state(ApproachState::landing);
  in.h_above_runway_m = ft_to_m(1500);
  in.x_raw_m = nm_to_m(4);
  in.thrust_N = in.drag_N;  // energy not the issue here
  in.cas_mps = kt_to_mps(140);
  in.tas_mps = kt_to_mps(140);
  in.target_tas_mps = kt_to_mps(140);
  in.above_glide_slope_m = ft_to_m(400);
  EXPECT_TRUE(m.step(in, 1.0).speed_brakes) << "trigger 3: well above the glide slope";
  in.above_glide_slope_m = ft_to_m(100);
  EXPECT_FALSE(m.step(in, 1.0).gear_down);
  in.outer_marker_passed = true;
  EXPECT_TRUE(m.step(in, 1.0).gear_down) << "gear after the outer marker";
  EXPECT_EQ(m.devices().flap, scheduled_flap(in.cas_mps, m.speeds()));
}

}  // namespace
}  // namespace tgf::vertical

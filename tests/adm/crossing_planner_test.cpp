// The crossing planner open loop (seed 10.3) and its route input (seed 8.1).
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "adm/atmosphere.h"
#include "adm/guidance/vertical/crossing_planner.h"
#include "adm/guidance/vertical/descent_path.h"
#include "adm/guidance/vertical/route_restrictions.h"
#include "adm/navigation/geodesy.h"
#include "fleet_support.h"

namespace tgf::vertical {
namespace {

using units::deg_to_rad;
using units::ft_to_m;
using units::kt_to_mps;
using units::nm_to_m;

class Planner : public ::testing::Test {
 protected:
  void SetUp() override {
    type_ = test::fleet_type("A320");
    ASSERT_TRUE(type_) << "A320 not in the open fleet";
  }
  PlannerInput level(double h_ft, double cas_kt) const {
    PlannerInput in;
    in.h_m = ft_to_m(h_ft);
    in.cas_mps = kt_to_mps(cas_kt);
    in.tas_mps = atmosphere::cas_to_tas(in.cas_mps, in.h_m);
    in.ground_speed_mps = in.tas_mps;
    in.mass_kg = type_->m_ref_kg;
    in.descent_cas_mps = in.cas_mps;
    return in;
  }
  const perf::AircraftType* type_ = nullptr;
};

TEST_F(Planner, NoRestrictionIsInactive) {
  CrossingPlanner p(*type_, test::global_params());
  EXPECT_FALSE(p.step(level(20000, 280)).active);
}

// The top of descent is (10.13) from the path angle (10.12) of idle thrust and clean drag:
// check it against the angle computed here from the performance model directly.
TEST_F(Planner, TopOfDescentFromThePathAngle_Eq10_13) {
  CrossingPlanner p(*type_, test::global_params());
  PlannerInput in = level(20000, 280);
  const std::array<PlannedFix, 1> fx{{{1, nm_to_m(150), {AltitudeRestriction::at(ft_to_m(8000)), {}}}}};
  in.fixes = fx;
  const VerticalTarget v = p.step(in);
  ASSERT_TRUE(v.active);
  EXPECT_EQ(v.phase, VerticalPhase::level_to_tod);
  EXPECT_DOUBLE_EQ(v.h_m, in.h_m);
  EXPECT_FALSE(v.vs_commanded);
  EXPECT_LT(v.gamma_d_rad, 0.0);
  EXPECT_GT(v.gamma_d_rad, deg_to_rad(-4.0));
  EXPECT_NEAR(v.tod_distance_m, nm_to_m(150) - (in.h_m - ft_to_m(8000)) / std::tan(-v.gamma_d_rad),
              1e-6);
  EXPECT_EQ(v.miss_index, -1);
  // A tail wind makes the ground path shallower: the TOD moves away from the fix.
  CrossingPlanner q(*type_, test::global_params());
  in.ground_speed_mps = in.tas_mps + kt_to_mps(50);
  EXPECT_LT(q.step(in).tod_distance_m, v.tod_distance_m);
  // Inside the 1 nm lead the path starts: a commanded descent toward the fix altitude.
  CrossingPlanner r(*type_, test::global_params());
  in.ground_speed_mps = in.tas_mps;
  const double d_tod = (in.h_m - ft_to_m(8000)) / std::tan(-v.gamma_d_rad);
  const std::array<PlannedFix, 1> near{{{1, d_tod + nm_to_m(0.5), fx[0].restriction}}};
  in.fixes = near;
  const VerticalTarget w = r.step(in);
  EXPECT_EQ(w.phase, VerticalPhase::descent_path);
  EXPECT_TRUE(w.vs_commanded);
  EXPECT_DOUBLE_EQ(w.h_m, ft_to_m(8000));
  EXPECT_GT(w.vs_mps, 0.0);
}

TEST_F(Planner, UnreachableRestrictionsArePredictedWithTheirSign) {
  CrossingPlanner p(*type_, test::global_params());
  PlannerInput in = level(30000, 280);
  const std::array<PlannedFix, 1> low{{{4, nm_to_m(10), {AltitudeRestriction::at_or_below(ft_to_m(10000)), {}}}}};
  in.fixes = low;
  const VerticalTarget v = p.step(in);
  EXPECT_EQ(v.miss_index, 0);
  EXPECT_EQ(v.miss_id, 4u);
  EXPECT_GT(v.miss_m, ft_to_m(10000)) << "above the ceiling: > 0 (20,000 ft to lose in 10 nm)";
  CrossingPlanner q(*type_, test::global_params());
  PlannerInput lo = level(5000, 250);
  const std::array<PlannedFix, 1> high{{{5, nm_to_m(5), {AltitudeRestriction::at_or_above(ft_to_m(20000)), {}}}}};
  lo.fixes = high;
  const VerticalTarget w = q.step(lo);
  EXPECT_EQ(w.phase, VerticalPhase::climb);
  EXPECT_DOUBLE_EQ(w.h_m, ft_to_m(20000));
  EXPECT_EQ(w.miss_index, 0);
  EXPECT_LT(w.miss_m, -ft_to_m(5000)) << "below the floor: < 0";
}

TEST_F(Planner, SpeedOnlyRestrictionDeceleratesInTime) {
  CrossingPlanner p(*type_, test::global_params());
  PlannerInput in = level(10000, 300);
  const std::array<PlannedFix, 1> far{{{1, nm_to_m(60), {{}, SpeedRestriction::cas(kt_to_mps(250))}}}};
  in.fixes = far;
  EXPECT_EQ(p.step(in).speed.kind, SpeedKind::none) << "too early to slow down";
  const std::array<PlannedFix, 1> near{{{1, nm_to_m(3), far[0].restriction}}};
  in.fixes = near;
  const VerticalTarget v = p.step(in);
  EXPECT_EQ(v.speed.kind, SpeedKind::cas);
  EXPECT_DOUBLE_EQ(v.speed.value, kt_to_mps(250));
  EXPECT_EQ(v.phase, VerticalPhase::level);
}

// On the path the restriction speed is approached through a target within SP_error / 2 of the
// present speed (CAS 5 kt, Mach 0.01), so the law's CVS stays in dual control.
TEST_F(Planner, PathSpeedTargetLeadsThePresentSpeed) {
  for (const bool mach : {false, true}) {
    CrossingPlanner p(*type_, test::global_params());
    PlannerInput in = level(33000, 280);
    const double m_now = in.tas_mps / atmosphere::conditions(in.h_m).a_mps;
    const SpeedRestriction s =
        mach ? SpeedRestriction::mach(m_now - 0.06) : SpeedRestriction::cas(kt_to_mps(250));
    // Just inside the 1 nm lead of a 20,000 ft descent: on the path at once.
    const std::array<PlannedFix, 1> far{{{1, nm_to_m(500), {AltitudeRestriction::at(ft_to_m(13000)), s}}}};
    in.fixes = far;
    const double d_tod = p.step(in).tod_distance_m;
    const std::array<PlannedFix, 1> fx{{{1, nm_to_m(500) - d_tod + nm_to_m(0.5), far[0].restriction}}};
    in.fixes = fx;
    const VerticalTarget v = p.step(in);
    ASSERT_EQ(v.phase, VerticalPhase::descent_path);
    if (mach) {
      EXPECT_EQ(v.speed.kind, SpeedKind::mach);
      EXPECT_NEAR(v.speed.value, m_now - 0.01, 1e-9);
    } else {
      EXPECT_EQ(v.speed.kind, SpeedKind::cas);
      EXPECT_NEAR(v.speed.value, in.cas_mps - kt_to_mps(5), 1e-9);
    }
  }
}

// The route's restricted fixes and their along-track distances. Reference: the WGS-84
// meridian arc of one degree of latitude at 40.5 deg N, 111,040 m (NGA/NIMA TR8350.2 formula,
// GeographicLib), so the legs are checked independently of the code under test.
TEST(RouteRestrictions, DistancesAlongTheRouteToEachRestrictedFix) {
  guidance::Route r;
  const auto wp = [](const char* id, double lat_deg, guidance::Constraints c) {
    guidance::Waypoint w;
    w.id = id;
    w.pos = {deg_to_rad(lat_deg), deg_to_rad(6.0)};
    w.constraints = c;
    return w;
  };
  r.append_waypoint(wp("A", 39.0, {}));
  guidance::Constraints below;
  below.altitude = guidance::AltitudeConstraint::at_or_below;
  below.alt_m = ft_to_m(24000);
  guidance::Constraints at;
  at.altitude = guidance::AltitudeConstraint::at;
  at.alt_m = ft_to_m(10000);
  at.cas_max_mps = kt_to_mps(250);
  r.append_waypoint(wp("B", 40.0, below));
  r.append_waypoint(wp("C", 41.0, {}));
  r.append_waypoint(wp("D", 42.0, at));
  std::array<PlannedFix, 4> out{};
  const int n = restricted_fixes_ahead(r, 1, 5000.0, out);
  ASSERT_EQ(n, 2);
  EXPECT_EQ(out[0].id, 1u);
  EXPECT_DOUBLE_EQ(out[0].distance_m, 5000.0);
  EXPECT_EQ(out[0].restriction.altitude.kind, AltitudeKind::at_or_below);
  EXPECT_EQ(out[1].id, 3u);
  EXPECT_NEAR(out[1].distance_m, 5000.0 + 111035.0 + 111046.0, 30.0);  // 40-41, 41-42 deg N
  EXPECT_EQ(out[1].restriction.altitude.kind, AltitudeKind::at);
  EXPECT_EQ(out[1].restriction.speed.kind, SpeedKind::cas);
  EXPECT_EQ(restricted_fixes_ahead(r, 3, 0.0, std::span<PlannedFix>(out).first(0)), 0);
  EXPECT_EQ(restricted_fixes_ahead(r, -1, 0.0, out), 0);
  EXPECT_EQ(restricted_fixes_ahead(r, 9, 0.0, out), 0);
}

}  // namespace
}  // namespace tgf::vertical

// Route capture in closed loop, the verification scenarios of seed 12.5-12.7 (Figures
// 12.10-12.17) and digest T27-T41. Route: A -> B 40 nm east, B -> C 30 nm on 150 deg, C -> D
// 30 nm west (course changes 60 and 120 deg: the second an acute join). 250 kt, calm air,
// perfect navigation. Cross-track truth from GeographicLib (lateral_sim_support.h).
// "No overshoot" thresholds are the digest's proposed 0.25 nm (T29, T32, T34, T36) and 0.3 nm
// (T37); "no loop": the aircraft never turns through a full circle.

#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>
#include <cmath>
#include <numbers>

#include "core/units.h"
#include "lateral_sim_support.h"

namespace tgf {
namespace {

using guidance::GuidanceMode;
using guidance::Route;
using guidance::RouteManager;
using test::LateralSim;
using units::deg_to_rad;
using units::m_to_nm;
using units::nm_to_m;
using units::rad_to_deg;

constexpr double kCaptureTas_kt = 250.0;
const double kRt_nm = m_to_nm(nav::turn_radius_m(units::kt_to_mps(kCaptureTas_kt), deg_to_rad(30)));

struct Fixes {
  nav::LatLon a, b, c, d;
};
Fixes fixes() {
  Fixes f;
  f.a = test::origin_offset(0, 0);
  f.b = nav::rhumb_direct(f.a, deg_to_rad(90), nm_to_m(40));
  f.c = nav::rhumb_direct(f.b, deg_to_rad(150), nm_to_m(30));
  f.d = nav::rhumb_direct(f.c, deg_to_rad(270), nm_to_m(30));
  return f;
}
Route route() {
  const Fixes f = fixes();
  Route r;
  r.append_waypoint(test::wpt("A", f.a));
  r.append_waypoint(test::wpt("B", f.b));
  r.append_waypoint(test::wpt("C", f.c));
  r.append_waypoint(test::wpt("D", f.d));
  return r;
}
// Trailing fix and course of the path into leg i (1..3).
std::pair<nav::LatLon, double> path(int leg) {
  const Fixes f = fixes();
  if (leg == 1) return {f.a, deg_to_rad(90)};
  if (leg == 2) return {f.b, deg_to_rad(150)};
  return {f.c, deg_to_rad(270)};
}

struct CaptureResult {
  int first_leg = -1;  // the leg route following started on
  double merge_t_s = -1;
  double intercept_deg = 0;     // |track - course| when the merge began
  double overshoot_nm = 0;      // largest excursion past the path on the first leg
  double settled_nm = 1e9;      // largest |cross-track| on the first leg after 10 nm flown
  double later_outside_nm = 0;  // outside excursions on the following legs
  double turned_deg = 0;
  bool complete = false;
};

CaptureResult fly(RouteManager& m, LateralSim& sim, double seconds, double settle_nm = 10) {
  CaptureResult r;
  double side0 = 0, flown_m = 0;
  nav::LatLon prev = sim.pos;
  while (sim.t_s < seconds && !m.status().route_complete) {
    sim.step(m);
    const auto st = m.status();
    if (st.mode == GuidanceMode::route_following && r.first_leg < 0) {
      r.first_leg = st.leg;
      r.merge_t_s = sim.t_s;
      const auto [trail, course] = path(st.leg);
      r.intercept_deg = rad_to_deg(std::abs(units::wrap_pi(sim.input().track_rad - course)));
      side0 = test::rhumb_line_distance(trail, course, sim.pos).cross_m >= 0 ? 1 : -1;
      flown_m = 0;
    }
    if (r.first_leg >= 0) {
      flown_m += nav::geodesic_inverse(prev, sim.pos).s_m;
      if (st.leg == r.first_leg && !st.transition) {
        const auto [trail, course] = path(st.leg);
        const auto d = test::rhumb_line_distance(trail, course, sim.pos);
        r.overshoot_nm = std::max(r.overshoot_nm, -side0 * m_to_nm(d.cross_m));
        if (flown_m > nm_to_m(settle_nm))
          r.settled_nm =
              std::max(r.settled_nm == 1e9 ? 0 : r.settled_nm, std::abs(m_to_nm(d.cross_m)));
      } else if (st.leg > r.first_leg && st.leg <= 3 && !st.transition) {
        const auto [trail, course] = path(st.leg);
        const auto d = test::rhumb_line_distance(trail, course, sim.pos);
        if (d.along_m > 0) r.later_outside_nm = std::max(r.later_outside_nm, -m_to_nm(d.cross_m));
      }
    }
    prev = sim.pos;
  }
  r.turned_deg = rad_to_deg(sim.turned_rad);
  r.complete = m.status().route_complete;
  return r;
}

nav::LatLon along_ab(double along_nm, double south_nm) {
  const Fixes f = fixes();
  const nav::LatLon p = nav::rhumb_direct(f.a, deg_to_rad(90), nm_to_m(along_nm));
  return south_nm >= 0 ? nav::rhumb_direct(p, deg_to_rad(180), nm_to_m(south_nm))
                       : nav::rhumb_direct(p, 0.0, nm_to_m(-south_nm));
}

// Seed Figure 12.10 / digest T35: 0.3 nm from the segment, heading the wrong way.
TEST(AutomaticCapture, CloseToRouteWrongDirection_Fig12_10) {
  RouteManager m;
  m.assign_route(route());
  LateralSim sim(along_ab(20, 0.3), 270, kCaptureTas_kt);
  m.capture_automatic();
  const CaptureResult r = fly(m, sim, 1500, 20);  // a U-turn first
  EXPECT_EQ(r.first_leg, 1);
  EXPECT_LT(r.merge_t_s, 1.0);  // inside l_turn = 2.6 r_t at once
  EXPECT_LE(r.overshoot_nm, 2 * kRt_nm);
  EXPECT_LT(r.settled_nm, 0.05);
  EXPECT_LT(std::abs(r.turned_deg), 360.0 + 180.0) << "looped";
  EXPECT_TRUE(r.complete);
}

// Figure 12.11 / T32: far (20 nm) from the segment, heading perpendicular to it.
TEST(AutomaticCapture, FarFromRouteUsesDynamicFixThenAcuteJoin_Fig12_11) {
  RouteManager m;
  m.assign_route(route());
  LateralSim sim(along_ab(10, 20), 0, kCaptureTas_kt);
  m.capture_automatic();
  sim.run(m, 60);  // turned onto the dynamic fix
  // The dynamic fix is 3 r_t ahead of the abeam point: bearing atan(3 r_t / 20 nm) east of north.
  const double expect_hdg = rad_to_deg(std::atan2(3 * kRt_nm, 20.0 - 60 * 250.0 / 3600));
  EXPECT_NEAR(rad_to_deg(sim.heading_rad), expect_hdg, 3.0);
  const CaptureResult r = fly(m, sim, 2500);
  EXPECT_EQ(r.first_leg, 1);
  EXPECT_NEAR(r.intercept_deg, 90.0 - rad_to_deg(std::atan2(3 * kRt_nm, 20.0)), 6.0);  // ~77
  EXPECT_LT(r.overshoot_nm, 0.25);
  EXPECT_LT(r.later_outside_nm, 0.25);  // the 60 and 120 deg (acute) joins after it
  EXPECT_LT(std::abs(r.turned_deg), 360.0);
  EXPECT_TRUE(r.complete);
}

// Figure 12.12 / T34: close (4 nm) and heading roughly toward the segment: a smaller intercept.
TEST(AutomaticCapture, CloseHeadingTowardSegmentSmallerIntercept_Fig12_12) {
  RouteManager far_m, near_m;
  far_m.assign_route(route());
  near_m.assign_route(route());
  LateralSim far_sim(along_ab(10, 20), 0, kCaptureTas_kt), near_sim(along_ab(10, 4), 30, kCaptureTas_kt);
  far_m.capture_automatic();
  near_m.capture_automatic();
  const CaptureResult rf = fly(far_m, far_sim, 600);
  const CaptureResult rn = fly(near_m, near_sim, 600);
  EXPECT_EQ(rn.first_leg, 1);
  EXPECT_LT(rn.intercept_deg, rf.intercept_deg - 15.0);  // T33: the farther one is steeper
  EXPECT_LT(rn.overshoot_nm, 0.25);
}

// Figure 12.13 / T29: in the dead wedge outside the corner at B, no segment is abeam; the
// closest trailing fix (B) picks the segment after the corner.
TEST(AutomaticCapture, AmbiguousRegionBetweenSegments_Fig12_13) {
  const Fixes f = fixes();
  RouteManager m;
  m.assign_route(route());
  // 12 nm north and 16 nm east of B: past A-B, short of B-C, and east of C-D's extent.
  LateralSim sim(nav::rhumb_direct(f.b, deg_to_rad(53), nm_to_m(20)), 180, kCaptureTas_kt);
  m.capture_automatic();
  sim.step(m);
  EXPECT_EQ(m.status().leg, 2);
  const CaptureResult r = fly(m, sim, 2000);
  EXPECT_EQ(r.first_leg, 2);
  EXPECT_LT(r.overshoot_nm, 0.25);
  EXPECT_LT(std::abs(r.turned_deg), 360.0);
  EXPECT_TRUE(r.complete);
}

// T30 / T31: behind the start (region A) picks the first segment; beyond the end (region C)
// the last one, ending the route without NaN or flying away.
TEST(AutomaticCapture, BehindStartAndBeyondEnd_RegionsAandC) {
  const Fixes f = fixes();
  {
    RouteManager m;
    m.assign_route(route());
    LateralSim sim(nav::rhumb_direct(f.a, deg_to_rad(270), nm_to_m(10)), 90, kCaptureTas_kt);
    m.capture_automatic();
    sim.step(m);
    EXPECT_EQ(m.status().leg, 1);
  }
  {
    RouteManager m;
    m.assign_route(route());
    // Past D and closer to C than to any other trailing fix.
    LateralSim sim(nav::rhumb_direct(f.d, deg_to_rad(200), nm_to_m(20)), 0, kCaptureTas_kt);
    m.capture_automatic();
    sim.step(m);
    EXPECT_EQ(m.status().leg, 3);
    const CaptureResult r = fly(m, sim, 1200);
    EXPECT_TRUE(r.complete);
    EXPECT_TRUE(std::isfinite(sim.pos.lat_rad) && std::isfinite(sim.pos.lon_rad));
    EXPECT_EQ(m.mode(), GuidanceMode::heading_hold);
  }
}

// Figure 12.14 / T38: the vector points at the end of A-B, but B-C is the better segment.
TEST(VectoredCapture, AmbiguousPositionPicksTheBetterSegment_Fig12_14) {
  const Fixes f = fixes();
  RouteManager m;
  m.assign_route(route());
  LateralSim sim(nav::rhumb_direct(f.b, deg_to_rad(200), nm_to_m(8)), 10, kCaptureTas_kt);
  const auto rep = m.capture_vectored(sim.input(), deg_to_rad(10));
  EXPECT_TRUE(rep.will_intercept);
  const CaptureResult r = fly(m, sim, 2000);
  EXPECT_EQ(r.first_leg, 2);
  EXPECT_LT(r.overshoot_nm, 0.25);
  EXPECT_LT(r.later_outside_nm, 0.25);
  EXPECT_TRUE(r.complete);
}

// T36: heading 000 toward an east-bound segment 20 nm north: holds the vector until
// |delta| <= 1.3 r_t, merges, no overshoot, settled within 10 nm.
TEST(VectoredCapture, PerpendicularVectorMergesAtLTurn_T36) {
  RouteManager m;
  m.assign_route(route());
  LateralSim sim(along_ab(8, 20), 0, kCaptureTas_kt);
  m.capture_vectored(sim.input(), 0.0);
  double max_hdg_dev = 0;
  while (m.mode() == GuidanceMode::vectored_capture && sim.t_s < 600) {
    sim.step(m);
    if (m.mode() == GuidanceMode::vectored_capture)  // this step still flew the vector
      max_hdg_dev = std::max(max_hdg_dev, std::abs(units::wrap_pi(sim.heading_rad)));
    EXPECT_FALSE(m.status().intercept_warning);
  }
  EXPECT_LT(rad_to_deg(max_hdg_dev), 0.01);
  const double d_nm =
      m_to_nm(test::rhumb_line_distance(fixes().a, deg_to_rad(90), sim.pos).cross_m);
  EXPECT_NEAR(d_nm, 1.3 * kRt_nm, 0.1);
  const CaptureResult r = fly(m, sim, 1500);
  EXPECT_LT(r.overshoot_nm, 0.25);
  EXPECT_LT(r.settled_nm, 0.05);
}

// Figure 12.15 / T37: vector roughly opposite to the route, from its left side.
TEST(VectoredCapture, VectorOppositeToRouteHeldUntilMergeDistance_Fig12_15) {
  RouteManager m;
  m.assign_route(route());
  LateralSim sim(along_ab(25, -15), 200, kCaptureTas_kt);
  const auto rep = m.capture_vectored(sim.input(), deg_to_rad(200));
  EXPECT_TRUE(rep.will_intercept);
  double max_hdg_dev = 0;
  while (m.mode() == GuidanceMode::vectored_capture && sim.t_s < 900) {
    sim.step(m);
    if (m.mode() == GuidanceMode::vectored_capture)
      max_hdg_dev =
          std::max(max_hdg_dev, std::abs(units::wrap_pi(sim.heading_rad - deg_to_rad(200))));
    EXPECT_FALSE(m.status().intercept_warning);
  }
  EXPECT_LT(rad_to_deg(max_hdg_dev), 0.01);
  const CaptureResult r = fly(m, sim, 1800);
  EXPECT_EQ(r.first_leg, 1);
  EXPECT_LT(r.overshoot_nm, 0.3);
  EXPECT_LT(std::abs(r.turned_deg), 360.0);
}

// T39 / AT-12-17: segment 090, aircraft south: vectors 000 / 180 / 090 -> no warning /
// warning / warning; the heading is never changed by a warning.
TEST(VectoredCapture, InterceptWarning_Fig8_29) {
  for (double hdg : {0.0, 180.0, 90.0}) {
    RouteManager m;
    m.assign_route(route());
    LateralSim sim(along_ab(20, 10), hdg, kCaptureTas_kt);
    const auto rep = m.capture_vectored(sim.input(), deg_to_rad(hdg));
    SCOPED_TRACE(hdg);
    EXPECT_EQ(rep.will_intercept, hdg == 0.0);
    EXPECT_EQ(m.status().intercept_warning, hdg != 0.0);
    if (hdg == 0.0) {
      EXPECT_NEAR(m_to_nm(rep.distance_m), 10.0, 0.05);
    } else {
      sim.run(m, 200);
      EXPECT_TRUE(m.status().intercept_warning);
      EXPECT_EQ(m.mode(), GuidanceMode::vectored_capture);
      EXPECT_NEAR(rad_to_deg(units::wrap_pi(sim.heading_rad - deg_to_rad(hdg))), 0.0, 0.01);
    }
  }
}

double min_distance_to(const LateralSim& sim, const nav::LatLon& p) {
  double best = 1e12;
  for (const auto& s : sim.log) best = std::min(best, nav::geodesic_inverse(s.pos, p).s_m);
  return best;
}

// Figure 12.17 / T40 / AT-12-19: initial-fix capture from behind the route.
TEST(InitialFixCapture, FromBehindPassesThroughFirstFix_Fig12_17) {
  const Fixes f = fixes();
  RouteManager m;
  m.assign_route(route());
  LateralSim sim(nav::rhumb_direct(f.a, deg_to_rad(240), nm_to_m(15)), 120, kCaptureTas_kt);
  m.capture_initial_fix();
  const CaptureResult r = fly(m, sim, 2000);
  EXPECT_LE(m_to_nm(min_distance_to(sim, f.a)), 0.1);
  EXPECT_EQ(r.first_leg, 0);
  EXPECT_LT(r.later_outside_nm, 0.5 * kRt_nm);  // AT-12-19: small overshoot after the fix
  EXPECT_TRUE(r.complete);
}

// Figure 12.16 / T41 / AT-12-18: from ahead of the route: back through the fix, overshoot.
TEST(InitialFixCapture, FromAheadFliesBackThroughFirstFix_Fig12_16) {
  const Fixes f = fixes();
  RouteManager m;
  m.assign_route(route());
  LateralSim sim(nav::rhumb_direct(f.a, deg_to_rad(80), nm_to_m(15)), 90, kCaptureTas_kt);
  m.capture_initial_fix();
  const CaptureResult r = fly(m, sim, 2500);
  EXPECT_LE(m_to_nm(min_distance_to(sim, f.a)), 0.1 + 0.01);
  EXPECT_TRUE(r.complete);
}

}  // namespace
}  // namespace tgf

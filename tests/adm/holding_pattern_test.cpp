// Holding patterns in closed loop (seed 8.3.3 / digest T42, ICAO Doc 8168 / AIM 5-3-8 entries): each entry
// sector gives its entry, the aircraft then flies a stable racetrack through the fix on the
// inbound course, and the lap time matches the racetrack geometry (two 180 deg turns at the
// nominal bank plus two 1 min legs). Kinematic bench of lateral_sim_support.h, calm air.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/error.h"
#include "core/units.h"
#include "lateral_sim_support.h"

namespace tgf {
namespace {

using guidance::GuidanceMode;
using guidance::HoldEntry;
using guidance::HoldSpec;
using guidance::RouteManager;
using units::deg_to_rad;
using units::m_to_nm;
using units::nm_to_m;
using units::rad_to_deg;

constexpr double kHoldTas_kt = 220.0;

struct HoldCase {
  double arrival_heading_deg;  // the aircraft flies this heading to the fix
  HoldEntry entry;
  int turn = 1;
};

class HoldEntries : public ::testing::TestWithParam<HoldCase> {};

TEST_P(HoldEntries, EntryThenStableRacetrackThroughTheFix) {
  const HoldCase k = GetParam();
  const nav::LatLon fix = test::origin_offset(0, 0);
  // Start 15 nm before the fix on the arrival heading.
  const nav::LatLon start =
      nav::rhumb_direct(fix, deg_to_rad(k.arrival_heading_deg + 180), nm_to_m(15));
  test::LateralSim sim(start, k.arrival_heading_deg, kHoldTas_kt);
  RouteManager m;
  HoldSpec s;
  s.fix = test::wpt("HOLDX", fix);
  s.inbound_course_rad = 0.0;  // inbound north: right turns lie east, left turns west
  s.turn = k.turn;
  m.hold_at(s);
  std::vector<double> passages_s;
  int laps = 0;
  double max_range_nm = 0, max_other_nm = 0, worst_passage_nm = 0;
  while (sim.t_s < 2400) {
    sim.step(m);
    if (m.holding().laps() != laps) {
      laps = m.holding().laps();
      passages_s.push_back(sim.t_s);
      if (laps >= 2)  // after the entry: the fix passage is on the inbound course
        worst_passage_nm =
            std::max(worst_passage_nm, std::abs(m_to_nm(nav::geodesic_inverse(sim.pos, fix).s_m)));
    }
    if (laps >= 1) {
      max_range_nm = std::max(max_range_nm, m_to_nm(nav::geodesic_inverse(fix, sim.pos).s_m));
      const Eigen::Vector2d ne = nav::rhumb_vector_ne_m(fix, sim.pos);
      if (laps >= 2) max_other_nm = std::max(max_other_nm, -k.turn * m_to_nm(ne.y()));
    }
  }
  EXPECT_EQ(m.mode(), GuidanceMode::hold);
  EXPECT_EQ(m.holding().entry(), k.entry);
  ASSERT_GE(passages_s.size(), 4u);
  const double gs = units::kt_to_mps(kHoldTas_kt);
  const double turn_s = std::numbers::pi / (units::kG0_mps2 * std::tan(deg_to_rad(30)) / gs);
  const double lap_s = 2 * turn_s + 2 * 60.0;
  for (std::size_t i = 2; i < passages_s.size(); ++i)
    EXPECT_NEAR(passages_s[i] - passages_s[i - 1], lap_s, 0.15 * lap_s);
  std::printf(
      "entry %d: %zu passages, lap %.0f s (geometry %.0f s), passage %.3f nm, other side %.3f nm, range "
      "%.2f nm\n",
      static_cast<int>(m.holding().entry()), passages_s.size(),
      passages_s.back() - passages_s[passages_s.size() - 2], lap_s, worst_passage_nm, max_other_nm,
      max_range_nm);
  EXPECT_LT(worst_passage_nm, 0.3);  // through the fix on the inbound course
  EXPECT_LT(max_other_nm, 0.5);       // the racetrack stays on the holding side
  EXPECT_LT(max_range_nm,
            m_to_nm(gs * 60) + 3.0 * m_to_nm(nav::turn_radius_m(gs, deg_to_rad(30))) + 1.0);
}

INSTANTIATE_TEST_SUITE_P(
    AimSectors, HoldEntries,
    ::testing::Values(HoldCase{0.0, HoldEntry::direct}, HoldCase{90.0, HoldEntry::direct},
                      HoldCase{160.0, HoldEntry::teardrop}, HoldCase{240.0, HoldEntry::parallel},
                      HoldCase{0.0, HoldEntry::direct, -1}, HoldCase{270.0, HoldEntry::direct, -1},
                      HoldCase{200.0, HoldEntry::teardrop, -1},
                      HoldCase{120.0, HoldEntry::parallel, -1}),
    [](const ::testing::TestParamInfo<HoldCase>& p) {
      return std::string(p.param.turn > 0 ? "Right" : "Left") + "Heading" +
             std::to_string(static_cast<int>(p.param.arrival_heading_deg));
    });

TEST(HoldingPattern, RejectsBadSpecs) {
  guidance::HoldingPattern h;
  HoldSpec s;
  s.fix = test::wpt("X", test::origin_offset(0, 0));
  s.turn = 0;
  EXPECT_THROW(h.start(s), Error);
  s.turn = -1;
  s.leg_time_s = -1;
  EXPECT_THROW(h.start(s), Error);
  s.leg_time_s = 601;
  EXPECT_THROW(h.start(s), Error);
  s.leg_time_s = 90;
  s.leg_distance_m = nm_to_m(51);
  EXPECT_THROW(h.start(s), Error);
  s.leg_distance_m = 0;
  s.speed_cas_mps = -1;
  EXPECT_THROW(h.start(s), Error);
  s.speed_cas_mps = 0;
  s.inbound_course_rad = INFINITY;
  EXPECT_THROW(h.start(s), Error);
  s.inbound_course_rad = 0;
  EXPECT_NO_THROW(h.start(s));
}

// ICAO Doc 8168 Vol I entry sectors relative to the inbound course, measured in the turn
// direction: direct -70..+110 deg, offset (teardrop) +110..180, parallel -70..-180, with 5 deg
// of flexibility at the boundaries (tgf gives it to the direct entry).
TEST(HoldingPattern, EntrySectorsOfDoc8168BothTurnDirections) {
  struct Case {
    double rel_deg;  // heading - inbound course, in the turn direction
    HoldEntry e;
  };
  const Case cases[] = {{0, HoldEntry::direct},      {60, HoldEntry::direct},
                        {109, HoldEntry::direct},    {114, HoldEntry::direct},
                        {-69, HoldEntry::direct},    {-74, HoldEntry::direct},
                        {117, HoldEntry::teardrop},  {150, HoldEntry::teardrop},
                        {179, HoldEntry::teardrop},  {-77, HoldEntry::parallel},
                        {-120, HoldEntry::parallel}, {-179, HoldEntry::parallel}};
  for (int turn : {1, -1})
    for (double inbound : {0.0, 95.0, 270.0})
      for (const Case& c : cases) {
        const double psi = deg_to_rad(inbound + turn * c.rel_deg);
        EXPECT_EQ(guidance::select_entry(psi, deg_to_rad(inbound), turn), c.e)
            << "turn " << turn << " inbound " << inbound << " rel " << c.rel_deg;
      }
}

// Doc 8168 Vol I holding speeds (normal conditions) and the leg time rule.
TEST(HoldingPattern, IcaoSpeedsAndLegTimes) {
  using guidance::icao_holding_speed;
  const double ft = 0.3048;
  EXPECT_NEAR(units::mps_to_kt(icao_holding_speed(10000 * ft).cas_mps), 230, 1e-9);
  EXPECT_NEAR(units::mps_to_kt(icao_holding_speed(14000 * ft).cas_mps), 230, 1e-9);
  EXPECT_NEAR(units::mps_to_kt(icao_holding_speed(14100 * ft).cas_mps), 240, 1e-9);
  EXPECT_NEAR(units::mps_to_kt(icao_holding_speed(20000 * ft).cas_mps), 240, 1e-9);
  EXPECT_NEAR(units::mps_to_kt(icao_holding_speed(20100 * ft).cas_mps), 265, 1e-9);
  EXPECT_EQ(icao_holding_speed(34000 * ft).mach, 0.0);
  EXPECT_NEAR(icao_holding_speed(35000 * ft).mach, 0.83, 1e-12);
  EXPECT_EQ(guidance::default_leg_time_s(14000 * ft), 60.0);
  EXPECT_EQ(guidance::default_leg_time_s(14100 * ft), 90.0);
}

// Closed loop in wind. 230 KIAS at 10,000 ft ISA is 267 kt TAS (the bench holds TAS).
// Protected area: a box derived from the ICAO Doc 8168 Vol II holding template parameters
// (Part II Section 4 Ch 1): TAS at ISA+15 for 230 kt IAS at 10,000 ft, v = 275 kt; 25 deg bank
// (below 3 deg/s): rate R = 1.85 deg/s, radius r = 2.36 nm; outbound time t = 1 min; ICAO wind
// w = 12 h + 87 km/h = 207 km/h = 112 kt at h = 10. The template is the nominal racetrack
// (v t = 4.58 nm outbound, 2 r wide) with the wind drift added over each phase; the box below
// adds to it the drift over a turn and an outbound leg, w (180 / R + t) = 2.6 nm, on every side,
// and a 5 s fix tolerance (0.38 nm) ahead of the fix: behind the fix <= v t + r + 2.6 = 9.5 nm,
// ahead <= r + 0.38 + 2.6 = 5.3 nm, holding side <= 2 r + 2.6 = 7.3 nm, other side <= 2.6 nm.
// (A conservative envelope of the template, not its outline: its purpose is to catch a
// racetrack that grows, drifts or runs away in wind.) Tighter tgf checks: the other side
// within 0.5 nm after the entry, passages within 0.3 nm of the fix, and each racetrack
// inbound leg (roll-out to fix) within 10 s of 1 min (issue 11).
struct WindCase {
  double from_deg;
  int turn;
  double arrival_deg;
};
class HoldInWind : public ::testing::TestWithParam<WindCase> {};

TEST_P(HoldInWind, InboundLegOneMinuteInsideProtectedArea) {
  const WindCase k = GetParam();
  const nav::LatLon fix = test::origin_offset(0, 0);
  const double inbound_deg = 0;  // north: a right-hand pattern lies east of the inbound track
  const nav::LatLon start = nav::rhumb_direct(fix, deg_to_rad(k.arrival_deg + 180), nm_to_m(15));
  test::LateralSim sim(start, k.arrival_deg, 267.0, k.from_deg, 50.0);
  RouteManager m;
  HoldSpec s;
  s.fix = test::wpt("HOLDW", fix);
  s.inbound_course_rad = deg_to_rad(inbound_deg);
  s.turn = k.turn;
  m.hold_at(s);
  double behind = 0, ahead = 0, hold_side = 0, other_side = 0, worst_pass = 0;
  std::vector<double> inbound_s;
  int laps = 0;
  while (sim.t_s < 3600) {
    sim.step(m);
    const auto st = m.holding().state();
    if (st.laps != laps) {
      laps = st.laps;
      if (laps >= 2) {
        inbound_s.push_back(st.last_inbound_s);
        worst_pass = std::max(worst_pass, m_to_nm(nav::geodesic_inverse(sim.pos, fix).s_m));
      }
    }
    if (laps >= 1) {
      const auto d = test::rhumb_line_distance(fix, deg_to_rad(inbound_deg), sim.pos);
      behind = std::max(behind, -m_to_nm(d.along_m));
      ahead = std::max(ahead, m_to_nm(d.along_m));
      const double side = k.turn * m_to_nm(d.cross_m);  // + holding side
      hold_side = std::max(hold_side, side);
      if (laps >= 2) other_side = std::max(other_side, -side);
    }
  }
  std::printf("wind from %03.0f turn %+d arrival %03.0f: entry %s, inbound legs", k.from_deg,
              k.turn, k.arrival_deg, guidance::to_string(m.holding().entry()));
  for (double v : inbound_s) std::printf(" %.1f", v);
  std::printf(" s; box behind %.2f ahead %.2f side %.2f other %.2f nm, passage %.3f nm\n", behind,
              ahead, hold_side, other_side, worst_pass);
  ASSERT_GE(inbound_s.size(), 5u);
  // The first racetrack lap after a parallel or teardrop entry is timed from the estimate alone;
  // every inbound leg of the racetrack, from the second passage on, is within 10 s of 60 s.
  for (std::size_t i = 1; i < inbound_s.size(); ++i) EXPECT_NEAR(inbound_s[i], 60.0, 10.0) << i;
  EXPECT_LT(behind, 9.5);
  EXPECT_LT(ahead, 5.3);
  EXPECT_LT(hold_side, 7.3);
  EXPECT_LT(other_side, 0.5);
  EXPECT_LT(worst_pass, 0.3);
}

INSTANTIATE_TEST_SUITE_P(
    FourWinds, HoldInWind,
    ::testing::Values(WindCase{0, 1, 0}, WindCase{90, 1, 0}, WindCase{180, 1, 0},
                      WindCase{270, 1, 0}, WindCase{0, -1, 150}, WindCase{90, -1, 150},
                      WindCase{180, 1, 240}, WindCase{270, 1, 160}),
    [](const ::testing::TestParamInfo<WindCase>& p) {
      return "From" + std::to_string(static_cast<int>(p.param.from_deg)) +
             (p.param.turn > 0 ? "Right" : "Left") + "Arrival" +
             std::to_string(static_cast<int>(p.param.arrival_deg));
    });

// A DME-style hold: the outbound leg ends 5 nm behind the fix (GeographicLib distance along the
// inbound course); above 14,000 ft the timed leg is 1.5 min.
TEST(HoldingPattern, LegDistanceAndHighAltitudeLegTime) {
  const nav::LatLon fix = test::origin_offset(0, 0);
  {
    test::LateralSim sim(nav::rhumb_direct(fix, deg_to_rad(180), nm_to_m(10)), 0, 250.0);
    RouteManager m;
    HoldSpec s;
    s.fix = test::wpt("DME5", fix);
    s.inbound_course_rad = 0;
    s.leg_distance_m = nm_to_m(5);
    m.hold_at(s);
    double behind = 0;
    while (sim.t_s < 1500) {
      sim.step(m);
      if (m.holding().phase() == guidance::HoldPhase::outbound)
        behind = std::max(behind, -m_to_nm(test::rhumb_line_distance(fix, 0, sim.pos).along_m));
    }
    EXPECT_GE(m.holding().laps(), 3);
    EXPECT_NEAR(behind, 5.0, 0.1);
  }
  {
    test::LateralSim sim(nav::rhumb_direct(fix, deg_to_rad(180), nm_to_m(10)), 0, 265.0);
    sim.alt_m = units::ft_to_m(16000);
    RouteManager m;
    HoldSpec s;
    s.fix = test::wpt("HIGH", fix);
    s.inbound_course_rad = 0;
    m.hold_at(s);
    while (sim.t_s < 2000) sim.step(m);
    const auto st = m.holding().state();
    EXPECT_EQ(st.leg_time_s, 90.0);
    EXPECT_NEAR(st.last_inbound_s, 90.0, 10.0);
    EXPECT_NEAR(units::mps_to_kt(st.speed_limit.cas_mps), 240.0, 1e-9);
  }
}

// Expect further clearance: exit_hold() leaves at the next fix passage on the inbound course.
TEST(HoldingPattern, ExitAtTheFixOnTheInboundCourse) {
  const nav::LatLon fix = test::origin_offset(0, 0);
  test::LateralSim sim(nav::rhumb_direct(fix, deg_to_rad(180), nm_to_m(10)), 0, 230.0);
  RouteManager m;
  HoldSpec s;
  s.fix = test::wpt("EFC", fix);
  s.inbound_course_rad = 0;
  m.hold_at(s);
  EXPECT_FALSE(RouteManager().exit_hold());
  while (m.holding().laps() < 2) sim.step(m);
  ASSERT_TRUE(m.exit_hold());
  EXPECT_TRUE(m.holding().state().exit_pending);
  while (m.mode() == GuidanceMode::hold && sim.t_s < 3000) sim.step(m);
  EXPECT_EQ(m.mode(), GuidanceMode::heading_hold);
  EXPECT_LT(m_to_nm(nav::geodesic_inverse(sim.pos, fix).s_m), 0.3);
  sim.run(m, 120);
  EXPECT_LT(std::abs(m_to_nm(test::rhumb_line_distance(fix, 0, sim.pos).cross_m)), 0.3);
  EXPECT_GT(test::rhumb_line_distance(fix, 0, sim.pos).along_m, nm_to_m(6));
}

// An HM leg in a route: A -> HMFIX (HM, inbound 090, left turns) -> B. The aircraft holds at
// HMFIX until exit_hold(), then flies on to B.
TEST(HoldingPattern, HmLegHoldsUntilManualTerminationThenContinues) {
  const nav::LatLon a = test::origin_offset(0, -20), h = test::origin_offset(0, 0),
                    b = test::origin_offset(20, 10);
  guidance::Route r;
  r.append_waypoint(test::wpt("A", a));
  guidance::Leg hm;
  hm.type = guidance::LegType::HM;
  hm.fix = test::wpt("HMFIX", h);
  hm.course_rad = deg_to_rad(90);
  hm.turn = -1;
  r.append(hm);
  r.append_waypoint(test::wpt("B", b));
  test::LateralSim sim(nav::rhumb_direct(a, deg_to_rad(90), nm_to_m(1)), 90, 230.0);
  RouteManager m;
  m.assign_route(r);
  m.direct_to("HMFIX");
  while (m.holding().laps() < 3 && sim.t_s < 3000) {
    sim.step(m);
    if (m.mode() == GuidanceMode::hold && m.holding().laps() >= 2) {
      // left turns, inbound east: the pattern lies north
      EXPECT_GT(m_to_nm(nav::rhumb_vector_ne_m(h, sim.pos).x()), -0.5) << sim.t_s;
    }
  }
  EXPECT_EQ(m.mode(), GuidanceMode::hold);
  EXPECT_EQ(m.holding().spec().turn, -1);
  ASSERT_TRUE(m.exit_hold());
  while (m.mode() == GuidanceMode::hold && sim.t_s < 4000) sim.step(m);
  EXPECT_EQ(m.mode(), GuidanceMode::route_following);
  EXPECT_EQ(m.status().leg, 2);
  while (!m.status().route_complete && sim.t_s < 6000) sim.step(m);
  EXPECT_LT(m_to_nm(nav::geodesic_inverse(sim.pos, b).s_m), 0.5);
}

}  // namespace
}  // namespace tgf

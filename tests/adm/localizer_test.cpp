// The real aircraft (open-fleet B738, adm/aircraft control laws and dynamics) flying an ILS
// localizer through RouteGuidance::ils_approach: seed 10.2.2.2's 30 deg intercept, localizer
// tracking, the seed 9.3 beam-bend model reaching the TRUE track, and the runway course held past
// the threshold. Truth is measured with GeographicLib's RhumbLine (lateral_sim_support.h), never
// with the guidance code. The overshoot margin (0.05 nm) and tracking tolerance (0.01 nm without
// errors: 0.02 nm over the last 6 nm, 0.001 nm at the threshold) are [PROPOSED]: the seed gives
// none for the localizer, so the overshoot gets the 0.1 nm route-following figure.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "adm/guidance/lateral/nav_waypoint.h"
#include "adm/guidance/localizer.h"
#include "adm/guidance/route_guidance.h"
#include "adm/navigation/nav_database.h"
#include "core/units.h"
#include "fleet_support.h"
#include "lateral_sim_support.h"

namespace tgf {
namespace {

using guidance::GuidanceMode;
using guidance::Localizer;
using guidance::NavConfig;
using guidance::RouteGuidance;
using units::deg_to_rad;
using units::m_to_nm;
using units::nm_to_m;
using units::rad_to_deg;

constexpr double kCourseDeg = 40.0;  // a KJFK 04L-like final approach course (true)

struct Rig {
  const perf::AircraftType* type = test::fleet_type("B738");
  std::unique_ptr<AircraftModel> model;
  dynamics::Environment env;
  Localizer loc;
  explicit Rig(const std::string& key = "TEST/04L") {
    loc = guidance::make_localizer(key, test::origin_offset(0, 0), deg_to_rad(kCourseDeg), 3000);
    if (type) model = std::make_unique<AircraftModel>(*type, test::global_params(), 0.5);
  }
  /// On the extended centreline d_out_nm before the threshold, offset_nm to the left.
  Aircraft aircraft(double d_out_nm, double offset_nm, double hdg_deg) const {
    const nav::LatLon on =
        nav::rhumb_direct(loc.threshold, deg_to_rad(kCourseDeg + 180), nm_to_m(d_out_nm));
    const nav::LatLon p = nav::rhumb_direct(on, deg_to_rad(kCourseDeg - 90), nm_to_m(offset_nm));
    dynamics::AircraftState x =
        test::level_state(units::ft_to_m(3000), units::kt_to_mps(180), type->m_ref_kg);
    x.position.lat_rad = p.lat_rad;
    x.position.lon_rad = p.lon_rad;
    x.psi_rad = deg_to_rad(hdg_deg);
    return Aircraft(*model, x, env);
  }
  test::LineDistance centreline(const Aircraft& ac) const {
    return test::rhumb_line_distance(loc.threshold, loc.course_rad,
                                     {ac.state().position.lat_rad, ac.state().position.lon_rad});
  }
};

TEST(Localizer, GeometryAndCoverage) {
  Rig rig;
  // The antenna is the runway length beyond the threshold, on the course.
  const auto a = test::rhumb_line_distance(rig.loc.threshold, rig.loc.course_rad, rig.loc.antenna);
  EXPECT_NEAR(a.along_m, 3000, 0.01);
  EXPECT_NEAR(a.cross_m, 0, 0.01);
  const auto from_antenna = [&](double off_deg, double r_nm) {
    return nav::rhumb_direct(rig.loc.antenna, deg_to_rad(kCourseDeg + 180 + off_deg),
                             nm_to_m(r_nm));
  };
  EXPECT_TRUE(rig.loc.in_coverage(from_antenna(34, 9.9)));
  EXPECT_FALSE(rig.loc.in_coverage(from_antenna(36, 9.9)));
  EXPECT_FALSE(rig.loc.in_coverage(from_antenna(-34, 10.1)));
  EXPECT_TRUE(rig.loc.in_coverage(from_antenna(-9.9, 17.9)));
  EXPECT_FALSE(rig.loc.in_coverage(from_antenna(9, 18.1)));
  EXPECT_FALSE(rig.loc.in_coverage(from_antenna(180, 1.0)));  // beyond the antenna
}

TEST(Localizer, RouteEndingAtARunwayThresholdEndsOnTheLocalizer) {
  nav::NavDatabase db;
  db.load_yaml(R"(
airports:
  - id: TEST
    name: Test field
    lat: 40.64
    lon: -73.78
    elev_ft: 13
    runways:
      - {id: "04L", lat: 40.62, lon: -73.79, elev_ft: 12, true_course_deg: 40.0, length_ft: 9800}
)",
               "inline");
  const auto loc = guidance::find_localizer(db, "TEST/04L");
  ASSERT_TRUE(loc.has_value());
  EXPECT_NEAR(rad_to_deg(loc->course_rad), 40.0, 1e-9);
  EXPECT_FALSE(guidance::find_localizer(db, "TEST/22R").has_value());
  EXPECT_FALSE(guidance::find_localizer(db, "TEST").has_value());
  guidance::Route r;
  r.append_waypoint(
      test::wpt("IAF", nav::rhumb_direct(loc->threshold, deg_to_rad(200), nm_to_m(20))));
  r.append_waypoint(*guidance::find_waypoint(db, "TEST/04L"));
  const guidance::Route f = guidance::end_on_localizer(r, *loc);
  ASSERT_EQ(f.size(), 2u);
  EXPECT_EQ(f[1].type, guidance::LegType::CF);
  EXPECT_NEAR(f[1].course_rad, loc->course_rad, 1e-12);
  EXPECT_EQ(f[1].fix.id, "TEST/04L");
}

// Seed 10.2.2.2: the vectored aircraft joins on a 30 deg intercept.
TEST(Localizer, ThirtyDegreeInterceptCapturesWithoutOvershootAndTracks) {
  Rig rig;
  if (!rig.type) GTEST_FAIL() << "open fleet B738 missing from " << TGF_SOURCE_DIR;
  Aircraft ac = rig.aircraft(14, 2.5, kCourseDeg + 30);
  RouteGuidance g(NavConfig{}, "ILS1", 0.5);
  g.update(ac, rig.env);
  const auto rep = g.ils_approach(rig.loc, deg_to_rad(kCourseDeg + 30));
  EXPECT_TRUE(rep.will_intercept);
  double overshoot_nm = 0, track_nm = 0, on_loc_s = 0, at_threshold_nm = 1;
  bool crossed = false, past = false;
  for (int i = 0; i < 1200; ++i) {
    g.update(ac, rig.env);
    ac.step(rig.env);
    const auto d = rig.centreline(ac);
    if (g.on_localizer()) on_loc_s += 0.5;
    if (d.cross_m >= 0) crossed = true;  // + right of the course: the far side
    if (crossed && d.along_m < -nm_to_m(0.5))
      overshoot_nm = std::max(overshoot_nm, m_to_nm(d.cross_m));
    if (d.along_m > -nm_to_m(6) && d.along_m < 0)
      track_nm = std::max(track_nm, std::abs(m_to_nm(d.cross_m)));
    if (d.along_m <= 0) at_threshold_nm = std::abs(m_to_nm(d.cross_m));
    if (d.along_m > nm_to_m(3)) {
      past = true;
      break;
    }
  }
  std::printf(
      "30 deg intercept: overshoot %.4f nm, worst tracking 6..0 nm %.4f nm, at the threshold "
      "%.5f nm, %.0f s on the localizer\n",
      overshoot_nm, track_nm, at_threshold_nm, on_loc_s);
  EXPECT_TRUE(crossed);
  EXPECT_LT(overshoot_nm, 0.1);
  EXPECT_LT(track_nm, 0.02);
  EXPECT_LT(at_threshold_nm, 0.001);
  EXPECT_GT(on_loc_s, 100);
  ASSERT_TRUE(past);
  // Past the threshold: heading hold on the runway course, the route complete.
  EXPECT_EQ(g.manager().mode(), GuidanceMode::heading_hold);
  EXPECT_TRUE(g.manager().status().route_complete);
  EXPECT_NEAR(rad_to_deg(units::wrap_pi(ac.state().psi_rad - rig.loc.course_rad)), 0.0, 0.5);
  EXPECT_EQ(g.faults(), 0);
}

// Seed 11.3 / digest 11.C: on the localizer the FTE is the ILS bearing wander, the lateral offset
// d_s sin(db) with d_s the distance to the threshold, so it shrinks to zero there; it runs only
// while route following (none during the vectored capture).
TEST(Localizer, IlsFlightTechnicalErrorShrinksTowardTheThreshold) {
  Rig rig;
  if (!rig.type) GTEST_FAIL() << "open fleet B738 missing from " << TGF_SOURCE_DIR;
  NavConfig cfg;
  cfg.fte = nav::FteKind::piloted;
  Aircraft ac = rig.aircraft(14, 2.5, kCourseDeg + 30);
  RouteGuidance g(cfg, "FTE1", 0.5);
  g.update(ac, rig.env);
  g.ils_approach(rig.loc, deg_to_rad(kCourseDeg + 30));
  double worst_ratio = 0, worst_near_m = 0, capture_fte_m = 0;
  int on_ticks = 0;
  for (int i = 0; i < 1200; ++i) {
    g.update(ac, rig.env);
    const auto d = rig.centreline(ac);
    if (d.along_m > 0) break;
    const double fte = g.last_input().fte_m;
    if (g.manager().mode() == GuidanceMode::vectored_capture)
      capture_fte_m = std::max(capture_fte_m, std::abs(fte));
    if (g.on_localizer() && g.manager().mode() == GuidanceMode::route_following) {
      ++on_ticks;
      const double d_s = -d.along_m;
      if (d_s > nm_to_m(0.5)) worst_ratio = std::max(worst_ratio, std::abs(fte) / d_s);
      if (d_s < nm_to_m(1)) worst_near_m = std::max(worst_near_m, std::abs(fte));
    }
    ac.step(rig.env);
  }
  const double sigma = nav::FteParams{}.ils.sigma_p;  // 0.3 deg
  std::printf("ILS FTE: worst |fte|/d_s %.5f rad (sigma %.5f), worst within 1 nm %.1f m\n",
              worst_ratio, sigma, worst_near_m);
  EXPECT_GT(on_ticks, 100);
  EXPECT_EQ(capture_fte_m, 0.0);
  EXPECT_GT(worst_ratio, 0.0);                  // the ILS wander is applied
  EXPECT_LT(worst_ratio, std::sin(5 * sigma));  // an angle of the ILS size, not en route's
  EXPECT_LT(worst_near_m, nm_to_m(1) * std::sin(5 * sigma));  // shrinks toward the threshold
}

// Seed 9.3 closed loop: the aircraft steers its ESTIMATE onto the centreline, so the TRUE
// track is off by minus the localizer error, r_CT = r_IT (B_G(s) + B_A) [9:1.24]. Over many
// approaches (a fresh runway profile and receiver bias each; 60 approaches, sampled 9 to 1 nm out,
// after the capture transient) the angular error guidance sees has the model's sigma
// sqrt(sigma_G^2 + sigma_A^2) = 0.1044 deg, and the TRUE angular deviation seen from the
// antenna follows it (correlation > 0.7, 0.80-0.86 measured) with a sigma above the model's:
// the lateral loop adds its own response to the bends. 60 approaches of 8 nm with 3 nm bends
// are few independent samples: over 12 other scenario seeds (and runway names) the seen sigma
// was 1.004 +- 0.047 of the model's (0.926-1.078) and the true one 1.126 +- 0.056 (1.040-1.222),
// so the bounds are about 3 standard deviations of that spread: seen within 15 %, true from
// 0.9 to 1.3 of the model's. The bends
// use a 3 nm correlation distance here (a test choice: 3 nm at 180 kt is 60 s, slower than the
// loop, so the aircraft can follow them; with the 0.5 nm default the loop filters most of them
// out). With the error off the true track converges to ~0.
struct ApproachStats {
  double sigma_true_deg = 0, sigma_seen_deg = 0, correlation = 0;
  double worst_nm = 0, at_threshold_nm = 0;
};

ApproachStats fly_approaches(bool ils_error, int approaches) {
  double tt = 0, ss = 0, ts = 0;
  long n = 0;
  ApproachStats st;
  for (int k = 0; k < approaches; ++k) {
    Rig rig("TEST/" + std::to_string(k));
    NavConfig cfg;
    cfg.ils_error = ils_error;
    cfg.scenario_seed = 77;
    cfg.ils.correlation_m = nm_to_m(3.0);
    Aircraft ac = rig.aircraft(17, 2.0, kCourseDeg + 30);
    RouteGuidance g(cfg, "STAT" + std::to_string(k), 0.5);
    g.update(ac, rig.env);
    g.ils_approach(rig.loc, deg_to_rad(kCourseDeg + 30));
    for (int i = 0; i < 1200; ++i) {
      g.update(ac, rig.env);
      const auto d = rig.centreline(ac);  // the truth guidance just estimated from
      if (d.along_m > 0) break;
      st.at_threshold_nm = std::abs(m_to_nm(d.cross_m));
      if (g.on_localizer() && g.manager().mode() == GuidanceMode::route_following &&
          d.along_m > -nm_to_m(9) && d.along_m < -nm_to_m(1)) {
        const double r_antenna_m = rig.loc.length_m - d.along_m;
        const auto e =
            test::rhumb_line_distance(rig.loc.threshold, rig.loc.course_rad, g.last_input().pos);
        const double t = d.cross_m / r_antenna_m;                     // true deviation
        const double s_seen = (e.cross_m - d.cross_m) / r_antenna_m;  // error guidance sees
        tt += t * t;
        ss += s_seen * s_seen;
        ts += -t * s_seen;
        ++n;
        st.worst_nm = std::max(st.worst_nm, std::abs(m_to_nm(d.cross_m)));
      }
      ac.step(rig.env);
    }
  }
  if (n == 0) return st;
  const double nd = static_cast<double>(n);
  st.sigma_true_deg = rad_to_deg(std::sqrt(tt / nd));
  st.sigma_seen_deg = rad_to_deg(std::sqrt(ss / nd));
  st.correlation = ss > 0 ? ts / std::sqrt(tt * ss) : 0;
  return st;
}

TEST(Localizer, TrueTrackCarriesTheBeamBendStatistics_ErrorOnAndOff) {
  Rig rig;
  if (!rig.type) GTEST_FAIL() << "open fleet B738 missing from " << TGF_SOURCE_DIR;
  const ApproachStats off = fly_approaches(false, 2);
  const ApproachStats on = fly_approaches(true, 60);
  const double model = rad_to_deg(
      std::hypot(nav::IlsErrorParams{}.ground_sigma_rad, nav::IlsErrorParams{}.air_sigma_rad));
  std::printf(
      "ILS error off: true sigma %.5f deg, at the threshold %.5f nm; on: seen sigma %.4f deg, true "
      "sigma %.4f deg (model %.4f), correlation %.3f, worst %.4f nm\n",
      off.sigma_true_deg, off.at_threshold_nm, on.sigma_seen_deg, on.sigma_true_deg, model,
      on.correlation, on.worst_nm);
  EXPECT_GT(off.sigma_true_deg, 0.0);  // the window was flown
  EXPECT_EQ(off.sigma_seen_deg, 0.0);  // the estimate is the truth
  EXPECT_LT(off.sigma_true_deg, 0.02);
  EXPECT_LT(off.at_threshold_nm, 0.001);
  EXPECT_NEAR(on.sigma_seen_deg / model, 1.0, 0.15);
  EXPECT_GT(on.sigma_true_deg / model, 0.9);
  EXPECT_LT(on.sigma_true_deg / model, 1.3);
  EXPECT_GT(on.correlation, 0.7);
}

}  // namespace
}  // namespace tgf

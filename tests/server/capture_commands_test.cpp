// Route capture through the verbs, as seed 12.5 / 12.6 show it, on the real aircraft (an A320 of
// the shipped fleet at 10 Hz): INTERCEPT keeps the vector until the route ("it cannot change
// the heading", 12.6), and after the capture the cross-track error settles without a long
// offset, in calm air and in a 50 kt crosswind, like an aircraft started on the leg. The
// cross-track error is measured independently of guidance: the leg runs along the meridian
// 73W, so it is the east offset from it (rhumb-line vector, GeographicLib).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "adm/navigation/geodesy.h"
#include "core/units.h"
#include "tests/server/command_context_support.h"

namespace tgf::server {
namespace {

using units::deg_to_rad;
using units::m_to_nm;
using units::nm_to_m;
using units::rad_to_deg;

struct Capture {
  test::ContextParts p;
  double t_s = 0;
  // W1 40.0N, W2 40.5N, W3 41.0N on 73W: a northbound route. The aircraft starts at 40.1N,
  // `west_nm` west of it, on `hdg_deg` at 10,000 ft and 250 kt.
  Capture(double west_nm, double hdg_deg, double wind_from_deg = 0, double wind_kt = 0) {
    for (const char* w : {"DEFWPT W1 40.0 -73.0", "DEFWPT W2 40.5 -73.0", "DEFWPT W3 41.0 -73.0"})
      EXPECT_TRUE(p.run(w).ok);
    if (wind_kt > 0) {
      char wind[96];
      std::snprintf(wind, sizeof wind, "WIND 40.5 -73 * %.0f %.0f", wind_from_deg, wind_kt);
      EXPECT_TRUE(p.run(wind).ok);
    }
    const nav::LatLon on{deg_to_rad(40.1), deg_to_rad(-73.0)};
    const nav::LatLon s = nav::rhumb_direct(on, deg_to_rad(270), nm_to_m(west_nm));
    char cre[160];
    std::snprintf(cre, sizeof cre, "CRE CON1 A320 %.8f %.8f %.3f 10000 250",
                  rad_to_deg(s.lat_rad), rad_to_deg(s.lon_rad), hdg_deg);
    EXPECT_TRUE(p.run(cre).ok);
  }
  Flight& flight() { return *p.traffic.find("CON1"); }
  void step() {
    Flight& f = flight();
    f.guidance.update(f.aircraft, p.airspace.env);
    f.aircraft.step(p.airspace.env);
    t_s += 0.1;
  }
  /// East of the meridian 73W [nm]: the cross-track error of the route (+ right of it).
  double xtk_nm() {
    const auto& x = flight().aircraft.state().position;
    const nav::LatLon at{x.lat_rad, deg_to_rad(-73.0)};
    return m_to_nm(nav::rhumb_vector_ne_m(at, {x.lat_rad, x.lon_rad}).y());
  }
  double heading_deg() { return rad_to_deg(flight().aircraft.state().psi_rad); }
  std::string mode() { return p.run("POS CON1").data.at("nav_mode").get<std::string>(); }
};

// Seed 12.6: the A320 10 nm west of the northbound leg on 045, three ADDWPTs then INTERCEPT:
// it keeps 045 (never turns towards W1) until it merges, then follows the route north.
TEST(CaptureVerbs, InterceptKeepsTheVectorUntilTheRoute) {
  for (const bool vectored : {false, true}) {
    Capture c(10.0, 45.0);
    if (vectored) {
      ASSERT_TRUE(c.p.run("HDG CON1 045").ok);
    }
    for (const char* w : {"ADDWPT CON1 W1", "ADDWPT CON1 W2", "ADDWPT CON1 W3"})
      ASSERT_TRUE(c.p.run(w).ok);
    const Reply r = c.p.run("INTERCEPT CON1");
    ASSERT_TRUE(r.ok) << r.message;
    EXPECT_TRUE(r.data.at("will_intercept").get<bool>()) << r.message;
    EXPECT_NE(r.message.find("heading 045"), std::string::npos) << r.message;
    double worst_dev = 0;
    while (c.t_s < 400 && c.xtk_nm() < -3.0) {  // well before the merge turn
      c.step();
      worst_dev = std::max(worst_dev, std::abs(c.heading_deg() - 45.0));
    }
    std::printf("vectored %d: heading within %.2f deg of 045 until %.1f nm from the route (t %.0f s)\n",
                vectored, worst_dev, -c.xtk_nm(), c.t_s);
    EXPECT_LT(worst_dev, 1.0);
    EXPECT_GE(c.xtk_nm(), -3.0);
    while (c.t_s < 600) c.step();
    EXPECT_EQ(c.mode(), "route_following");
    EXPECT_LT(std::abs(c.xtk_nm()), 0.05);
    const double trk = rad_to_deg(c.flight().guidance.last_input().track_rad);
    EXPECT_LT(std::min(trk, 360 - trk), 2.0);
  }
}

// After the capture the cross-track error settles: 60 s after the merge it stays within 0.1 nm
// (the issue measured 0.3-0.65 nm for 2-3 min in a 50 kt crosswind), as an aircraft started on
// the leg stays within 0.02 nm once it has crabbed.
struct WindCase {
  double from_deg, kt;
};
class CaptureInWind : public ::testing::TestWithParam<WindCase> {};

TEST_P(CaptureInWind, CrossTrackSettlesAfterTheCapture) {
  const WindCase k = GetParam();
  Capture c(10.0, 45.0, k.from_deg, k.kt);
  ASSERT_TRUE(c.p.run("HDG CON1 045").ok);
  ASSERT_TRUE(c.p.run("ROUTE CON1 W1 W2 W3").ok);
  ASSERT_TRUE(c.p.run("INTERCEPT CON1").ok);
  // The merge ends when the aircraft first crosses within 0.5 nm of the leg.
  while (c.t_s < 600 && c.xtk_nm() < -0.5) c.step();
  const double merged_s = c.t_s;
  double overshoot = 0, late = 0;
  while (c.t_s < merged_s + 240) {
    c.step();
    overshoot = std::max(overshoot, c.xtk_nm());
    if (c.t_s > merged_s + 60) late = std::max(late, std::abs(c.xtk_nm()));
  }
  std::printf("wind from %03.0f %2.0f kt: merge at %.0f s, overshoot %.3f nm, from +60 s within "
              "%.3f nm\n",
              k.from_deg, k.kt, merged_s, overshoot, late);
  EXPECT_EQ(c.mode(), "route_following");
  EXPECT_LT(overshoot, 0.5);
  EXPECT_LT(late, 0.1);

  // The reference: started on the leg, heading north, same wind.
  Capture on(0.0, 0.0, k.from_deg, k.kt);
  ASSERT_TRUE(on.p.run("ROUTE CON1 W1 W2 W3").ok);
  double worst = 0;
  while (on.t_s < 300) {
    on.step();
    if (on.t_s > 90) worst = std::max(worst, std::abs(on.xtk_nm()));
  }
  std::printf("  started on the leg: within %.3f nm from 90 s\n", worst);
  EXPECT_LT(worst, 0.05);
}

INSTANTIATE_TEST_SUITE_P(CalmAndCrosswind, CaptureInWind,
                         ::testing::Values(WindCase{0, 0}, WindCase{270, 50}, WindCase{90, 50}),
                         [](const ::testing::TestParamInfo<WindCase>& p) {
                           return "From" + std::to_string(static_cast<int>(p.param.from_deg)) +
                                  "At" + std::to_string(static_cast<int>(p.param.kt));
                         });

}  // namespace
}  // namespace tgf::server

// Seed 10.7: the distance remaining to the threshold along a filed route, against
// GeographicLib's geodesics (lengths and azimuths) and the fly-by saving
// r_t (dpsi - 2 tan(dpsi / 2)) worked by hand for a 90 deg and a 30 deg turn.
#include <GeographicLib/Geodesic.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "adm/guidance/lateral/route.h"
#include "adm/guidance/vertical/approach_energy.h"
#include "adm/guidance/vertical/route_distance.h"
#include "core/units.h"

namespace tgf::vertical {
namespace {

using units::deg_to_rad;
using units::nm_to_m;

guidance::Waypoint wpt(const char* id, double lat_deg, double lon_deg, bool fly_over = false) {
  guidance::Waypoint w;
  w.id = id;
  w.pos = {deg_to_rad(lat_deg), deg_to_rad(lon_deg)};
  w.fly_over = fly_over;
  return w;
}

struct Geo {
  double s_m, azi1_deg, azi2_deg;
};
Geo geo(double lat1, double lon1, double lat2, double lon2) {
  Geo g{};
  GeographicLib::Geodesic::WGS84().Inverse(lat1, lon1, lat2, lon2, g.s_m, g.azi1_deg, g.azi2_deg);
  return g;
}

// A dogleg: A (52 N, 4 E) east to B (52 N, 4.5 E), then north to C (52.5 N, 4.5 E), then the
// localizer CF on course 000 to the threshold T (52.8 N, 4.5 E). The aircraft is on leg A->B,
// 10 nm before B. The turn at B is the geodesic's arrival azimuth (about 090.2) to 000: about
// 90 deg; at C none (the CF's course is the TF's). r_t at 200 kt and 25 deg bank.
TEST(RouteDistance, SumsTheLegsAndTheFlyBySavingOfEachTurn) {
  guidance::Route r;
  r.append_waypoint(wpt("A", 52.0, 4.0));
  r.append_waypoint(wpt("B", 52.0, 4.5));
  r.append_waypoint(wpt("C", 52.5, 4.5));
  guidance::Leg loc;
  loc.type = guidance::LegType::CF;
  loc.fix = wpt("T", 52.8, 4.5);
  loc.course_rad = 0.0;
  r.append(loc);
  const double rt = turn_radius_m(units::kt_to_mps(200.0), deg_to_rad(25.0));
  const double to_go = nm_to_m(10.0);
  const double x = route_distance_to_threshold_m(r, 1, to_go, {deg_to_rad(52.0), deg_to_rad(4.2)}, rt);

  const Geo ab = geo(52.0, 4.0, 52.0, 4.5), bc = geo(52.0, 4.5, 52.5, 4.5),
            ct = geo(52.5, 4.5, 52.8, 4.5);
  const double dpsi_b = deg_to_rad(std::abs(std::remainder(bc.azi1_deg - ab.azi2_deg, 360.0)));
  EXPECT_NEAR(units::rad_to_deg(dpsi_b), 90.2, 0.1);  // the dogleg's turn by hand
  const double dpsi_c = deg_to_rad(std::abs(std::remainder(0.0 - bc.azi2_deg, 360.0)));
  const double expect = to_go + bc.s_m + ct.s_m +
                        rt * (dpsi_b - 2.0 * std::tan(0.5 * dpsi_b)) +
                        rt * (dpsi_c - 2.0 * std::tan(0.5 * dpsi_c));
  EXPECT_NEAR(x, expect, 1.0);
  // The 90 deg saving is r_t (pi/2 - 2) = -0.429 r_t: the route is shorter than its legs.
  EXPECT_LT(x, to_go + bc.s_m + ct.s_m - 0.42 * rt);
  // Fly-over at B: the turn is flown past the fix, no saving.
  guidance::Route fo;
  fo.append_waypoint(wpt("A", 52.0, 4.0));
  fo.append_waypoint(wpt("B", 52.0, 4.5, true));
  fo.append_waypoint(wpt("C", 52.5, 4.5));
  fo.append(loc);
  const double x_fo =
      route_distance_to_threshold_m(fo, 1, to_go, {deg_to_rad(52.0), deg_to_rad(4.2)}, rt);
  EXPECT_NEAR(x_fo, to_go + bc.s_m + ct.s_m + rt * (dpsi_c - 2.0 * std::tan(0.5 * dpsi_c)), 1.0);
}

// On the last route leg before the localizer, and on the first leg flown from the aircraft.
TEST(RouteDistance, FromTheAircraftOnTheFirstLegAndNaNOffTheRoute) {
  guidance::Route r;
  r.append_waypoint(wpt("B", 52.0, 4.5));
  guidance::Leg loc;
  loc.type = guidance::LegType::CF;
  loc.fix = wpt("T", 52.3, 4.8);
  loc.course_rad = deg_to_rad(30.0);
  r.append(loc);
  const double rt = nm_to_m(1.5);
  // The aircraft at 52 N 4 E flies direct to B (leg 0): arrives on the geodesic's azimuth.
  const Geo pb = geo(52.0, 4.0, 52.0, 4.5), bt = geo(52.0, 4.5, 52.3, 4.8);
  const double dpsi = deg_to_rad(std::abs(std::remainder(30.0 - pb.azi2_deg, 360.0)));
  EXPECT_NEAR(units::rad_to_deg(dpsi), 60.2, 0.1);
  const double x =
      route_distance_to_threshold_m(r, 0, pb.s_m, {deg_to_rad(52.0), deg_to_rad(4.0)}, rt);
  EXPECT_NEAR(x, pb.s_m + bt.s_m + rt * (dpsi - 2.0 * std::tan(0.5 * dpsi)), 1.0);
  // On the localizer leg: the distance to go alone.
  const nav::LatLon on_final{deg_to_rad(52.291), deg_to_rad(4.8)};  // about 1,000 m before T
  EXPECT_NEAR(route_distance_to_threshold_m(r, 1, 1234.0, on_final, rt), 1234.0, 1e-9);
  EXPECT_TRUE(std::isnan(route_distance_to_threshold_m(r, 2, 0.0, {}, rt)));
  EXPECT_TRUE(std::isnan(route_distance_to_threshold_m(r, -1, 0.0, {}, rt)));
}

// Review finding: a 160 deg turn is flown over the fix by the route manager (cutoff 150 deg),
// so it saves nothing; with the old clamp at 0.999 pi its "saving" was -34 r_t and the sum went
// negative. And however short the legs, the sum is never below the geodesic to the threshold.
TEST(RouteDistance, TurnsPastTheFlyOverCutoffSaveNothingAndTheSumKeepsAboveTheGeodesic) {
  guidance::Route r;
  r.append_waypoint(wpt("A", 52.0, 4.0));
  r.append_waypoint(wpt("B", 52.0, 4.5));
  r.append_waypoint(wpt("C", 51.99, 4.2));  // back about 177 deg at B
  guidance::Leg loc;
  loc.type = guidance::LegType::CF;
  loc.fix = wpt("T", 51.98, 3.9);
  loc.course_rad = geo(51.99, 4.2, 51.98, 3.9).azi1_deg * std::numbers::pi / 180.0;
  r.append(loc);
  const double rt = turn_radius_m(units::kt_to_mps(250.0), deg_to_rad(25.0));
  const double to_go = nm_to_m(5.0);
  const Geo ab = geo(52.0, 4.0, 52.0, 4.5), bc = geo(52.0, 4.5, 51.99, 4.2),
            ct = geo(51.99, 4.2, 51.98, 3.9);
  ASSERT_GT(std::abs(std::remainder(bc.azi1_deg - ab.azi2_deg, 360.0)), 170.0);
  const nav::LatLon from{deg_to_rad(52.0), deg_to_rad(4.5 - 5.0 * 1852.0 / 68500.0)};
  const double x = route_distance_to_threshold_m(r, 1, to_go, from, rt);
  EXPECT_GT(x, 0.0);
  EXPECT_NEAR(x, to_go + bc.s_m + ct.s_m, 2.0);  // the turn at C is nearly straight
  // Legs far shorter than the turn radius: the fly-by terms would exceed the legs.
  guidance::Route tight;
  tight.append_waypoint(wpt("A", 52.0, 4.0));
  tight.append_waypoint(wpt("B", 52.0, 4.01));
  tight.append_waypoint(wpt("C", 52.005, 4.011));
  tight.append_waypoint(wpt("D", 52.005, 4.0));
  tight.append(loc);
  const nav::LatLon near_b{deg_to_rad(52.0), deg_to_rad(4.009)};
  const Geo direct = geo(52.0, 4.009, 51.98, 3.9);
  EXPECT_GE(route_distance_to_threshold_m(tight, 1, 70.0, near_b, rt), direct.s_m - 1e-6);
  // The shared term: 90 deg saves r_t (pi/2 - 2); past the cutoff nothing.
  EXPECT_NEAR(fly_by_saving_m(0.5 * std::numbers::pi, 1000.0), 1000.0 * (0.5 * std::numbers::pi - 2.0), 1e-9);
  EXPECT_EQ(fly_by_saving_m(deg_to_rad(160.0), 1000.0), 0.0);
}

}  // namespace
}  // namespace tgf::vertical

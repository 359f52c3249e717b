// Distance remaining to the threshold along a filed route.  Seed 10.7.
#include "adm/guidance/vertical/route_distance.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "adm/guidance/vertical/approach_energy.h"
#include "adm/guidance/vertical/route_restrictions.h"
#include "adm/navigation/geodesy.h"

namespace tgf::vertical {
namespace {

constexpr double kPi = std::numbers::pi;

// The course leg i leaves its start on (start = the previous terminator, or `from`).
double initial_course(const guidance::Route& r, std::size_t i, const nav::LatLon& start) {
  const guidance::Leg& l = r[i];
  if (l.type == guidance::LegType::CF) return l.course_rad;
  if (l.type == guidance::LegType::RF && l.radius_m > 0.0)
    return nav::geodesic_inverse(l.center, start).azi_rad + l.turn * 0.5 * kPi;
  return nav::geodesic_inverse(start, l.fix.pos).azi_rad;
}

// The course leg i arrives at its terminator on.
double final_course(const guidance::Route& r, std::size_t i, const nav::LatLon& start) {
  const guidance::Leg& l = r[i];
  if (l.type == guidance::LegType::CF) return l.course_rad;
  if (l.type == guidance::LegType::RF && l.radius_m > 0.0)
    return nav::geodesic_inverse(l.center, l.fix.pos).azi_rad + l.turn * 0.5 * kPi;
  return nav::geodesic_inverse(l.fix.pos, start).azi_rad + kPi;  // the reverse line's azimuth
}

}  // namespace

double route_distance_to_threshold_m(const guidance::Route& route, int active_leg,
                                     double to_go_m, const nav::LatLon& from,
                                     double turn_radius_m, double flyover_cutoff_rad) {
  if (active_leg < 0 || static_cast<std::size_t>(active_leg) >= route.size())
    return std::numeric_limits<double>::quiet_NaN();
  const std::size_t a = static_cast<std::size_t>(active_leg);
  double d = to_go_m;
  // The active leg's course into its terminator: from its start fix, or from the aircraft on
  // a first leg (a DF/IF flown from where it is).
  nav::LatLon start = a > 0 ? route[a - 1].fix.pos : from;
  double course_in = final_course(route, a, start);
  for (std::size_t i = a + 1; i < route.size(); ++i) {
    d += leg_length_m(route, i);
    const nav::LatLon& fix = route[i - 1].fix.pos;
    const double out = initial_course(route, i, fix);
    if (!route[i - 1].fix.fly_over)
      d += fly_by_saving_m(std::remainder(out - course_in, 2.0 * kPi), turn_radius_m,
                           flyover_cutoff_rad);
    course_in = final_course(route, i, fix);
  }
  // No path to the threshold is shorter than the geodesic to it (fly-by savings of short legs
  // could otherwise add up past it).
  return std::max(d, nav::geodesic_inverse(from, route[route.size() - 1].fix.pos).s_m);
}

}  // namespace tgf::vertical

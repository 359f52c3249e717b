// Restricted fixes of a route ahead of the aircraft.  Seed 8.1, 10.3.
#include "adm/guidance/vertical/route_restrictions.h"

#include <cmath>
#include <numbers>

#include "adm/navigation/geodesy.h"

namespace tgf::vertical {

Restriction from_constraints(const guidance::Constraints& c) {
  Restriction r;
  switch (c.altitude) {
    case guidance::AltitudeConstraint::none:
      break;
    case guidance::AltitudeConstraint::at:
      r.altitude = AltitudeRestriction::at(c.alt_m);
      break;
    case guidance::AltitudeConstraint::at_or_above:
      r.altitude = AltitudeRestriction::at_or_above(c.alt_m);
      break;
    case guidance::AltitudeConstraint::at_or_below:
      r.altitude = AltitudeRestriction::at_or_below(c.alt_m);
      break;
    case guidance::AltitudeConstraint::window:
      r.altitude = AltitudeRestriction::window(c.alt_m, c.alt_upper_m);
      break;
  }
  if (c.cas_max_mps) r.speed = SpeedRestriction::cas(*c.cas_max_mps);
  if (c.mach_max) r.speed = SpeedRestriction::mach(*c.mach_max);
  return r;
}

double leg_length_m(const guidance::Route& route, std::size_t i) {
  const guidance::Leg& leg = route[i];
  const nav::LatLon& from = route[i - 1].fix.pos;
  if (leg.type == guidance::LegType::RF && leg.radius_m > 0.0) {
    const double a1 = nav::geodesic_inverse(leg.center, from).azi_rad;
    const double a2 = nav::geodesic_inverse(leg.center, leg.fix.pos).azi_rad;
    double sweep = (a2 - a1) * leg.turn;
    while (sweep < 0.0) sweep += 2.0 * std::numbers::pi;
    return leg.radius_m * sweep;
  }
  return nav::geodesic_inverse(from, leg.fix.pos).s_m;
}

namespace {
bool restricted(const guidance::Constraints& c) {
  return c.altitude != guidance::AltitudeConstraint::none || c.cas_max_mps.has_value() ||
         c.mach_max.has_value();
}
}  // namespace

int restricted_fixes_ahead(const guidance::Route& route, int active_leg, double to_go_m,
                           std::span<PlannedFix> out) {
  if (active_leg < 0 || static_cast<std::size_t>(active_leg) >= route.size()) return 0;
  int n = 0;
  double d = to_go_m;
  for (std::size_t i = static_cast<std::size_t>(active_leg); i < route.size(); ++i) {
    if (i > static_cast<std::size_t>(active_leg)) d += leg_length_m(route, i);
    const guidance::Constraints& c = route[i].fix.constraints;
    if (!restricted(c)) continue;
    if (static_cast<std::size_t>(n) >= out.size()) break;
    out[static_cast<std::size_t>(n++)] = {static_cast<std::uint32_t>(i), d, from_constraints(c)};
  }
  return n;
}

}  // namespace tgf::vertical

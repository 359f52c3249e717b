#include "server/commands/route_commands.h"

#include <cstdio>

#include "adm/guidance/lateral/nav_waypoint.h"
#include "adm/guidance/lateral/route_text.h"
#include "adm/guidance/localizer.h"
#include "core/error.h"
#include "core/units.h"

namespace tgf::server::commands {

using namespace units;

Reply define_waypoint(const DefineWaypoint& c, SimulationContext& ctx) {
  if (c.name.find('/') != std::string::npos)
    return Reply::error(ErrorCode::rejected,
                        "DEFWPT " + c.name + ": AIRPORT/RWY names are runway thresholds of the nav data");
  ctx.airspace.navdb.define_fix(c.name, {c.lat_rad, c.lon_rad});  // a tgf::Error is REJECTED
  char b[96];
  std::snprintf(b, sizeof b, "waypoint %s %.6f %.6f", c.name.c_str(), rad_to_deg(c.lat_rad),
                rad_to_deg(c.lon_rad));
  return Reply::success(b);
}

// The route verbs (seed 8.3): ADDWPT, ROUTE, DIRECT/DCT, CAPTURE, INTERCEPT, ILS/APP.

Reply add_waypoint(const AddWaypoint& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  auto& m = f->guidance.manager();
  const auto mode = [&m] { return std::string(guidance::to_string(m.mode())); };
  auto w = guidance::find_waypoint(ctx.airspace.navdb, c.waypoint);
  if (!w) return Reply::error(ErrorCode::unknown_waypoint, "no waypoint " + c.waypoint);
  // A waypoint keeps a CAS limit only (guidance::Constraints): refuse a Mach one rather than
  // answer OK and drop it.
  if (c.speed && c.speed->is_mach())
    return Reply::error(ErrorCode::rejected, "ADDWPT " + c.callsign + " " + w->id + ": " +
                                                 fmt_speed(*c.speed) +
                                                 ": a waypoint speed constraint is CAS in kt");
  if (c.alt_m) {
    w->constraints.altitude = guidance::AltitudeConstraint::at;
    w->constraints.alt_m = *c.alt_m;
  }
  if (c.speed && !c.speed->is_mach()) w->constraints.cas_max_mps = c.speed->value;
  const bool first = m.route().size() == 0;
  m.append_waypoint(*w);
  // As in BlueSky, the first waypoint of an empty route is flown to at once; later ones extend
  // the route (join it with CAPTURE, INTERCEPT or DIRECT when vectored).
  if (first && m.mode() == guidance::GuidanceMode::heading_hold) m.direct_to(w->id);
  return Reply::success(c.callsign + " route " + std::to_string(m.route().size()) +
                        " waypoint(s), last " + w->id + "; " + mode());
}

Reply assign_route(const AssignRoute& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  auto& m = f->guidance.manager();
  const nav::NavDatabase& navdb = ctx.airspace.navdb;
  const auto mode = [&m] { return std::string(guidance::to_string(m.mode())); };
  std::string text;
  for (const auto& w : c.waypoints) {
    if (!navdb.point(w)) return Reply::error(ErrorCode::unknown_waypoint, "no waypoint " + w);
    text += (text.empty() ? "" : " ") + w;
  }
  guidance::Route r = guidance::parse_route(text, navdb);
  // A route ending at a runway threshold ends on its localizer (seed 11.3's FAF -> localizer).
  auto loc = r.empty() ? std::nullopt : guidance::find_localizer(navdb, r.legs().back().fix.id);
  if (loc) r = guidance::end_on_localizer(r, *loc);
  const std::size_t legs = r.size();
  if (legs == 1 && loc) {  // the threshold alone: the localizer from the present vector
    f->guidance.ils_approach(*loc, f->aircraft.targets().lateral.psi_d_rad);
    return Reply::success(c.callsign + " route " + text + "; " + mode());
  }
  m.assign_route(std::move(r));
  f->guidance.set_localizer(std::move(loc));
  if (legs >= 2)
    m.capture_automatic();
  else
    m.direct_to(c.waypoints.front());
  return Reply::success(c.callsign + " route " + text + "; " + mode());
}

Reply direct_to(const DirectTo& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  auto& m = f->guidance.manager();
  if (m.direct_to(c.waypoint)) return Reply::success(c.callsign + " direct " + c.waypoint);
  const auto w = guidance::find_waypoint(ctx.airspace.navdb, c.waypoint);
  if (!w) return Reply::error(ErrorCode::unknown_waypoint, "no waypoint " + c.waypoint);
  m.direct_to_off_route(*w);
  return Reply::success(c.callsign + " direct " + c.waypoint +
                        " (not on the route: hold there; the route is kept)");
}

Reply capture_route(const CaptureRoute& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  auto& m = f->guidance.manager();
  const auto mode = [&m] { return std::string(guidance::to_string(m.mode())); };
  if (m.route().size() < 2)
    return Reply::error(ErrorCode::rejected, c.callsign + " has no route segment to capture");
  m.capture_automatic();
  return Reply::success(c.callsign + " capturing the route; " + mode());
}

Reply intercept_route(const InterceptRoute& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  auto& m = f->guidance.manager();
  if (m.route().size() < 2)
    return Reply::error(ErrorCode::rejected, c.callsign + " has no route segment to intercept");
  const double psi = f->aircraft.targets().lateral.psi_d_rad;
  const auto rep = m.capture_vectored(f->guidance.last_input(), psi);
  char b[160];
  if (rep.will_intercept)
    std::snprintf(b, sizeof b, "%s intercepting on heading %03.0f: leg %d in %.1f nm",
                  c.callsign.c_str(), rad_to_deg(psi), rep.leg, m_to_nm(rep.distance_m));
  else
    std::snprintf(b, sizeof b, "%s warning: heading %03.0f will not intercept the route",
                  c.callsign.c_str(), rad_to_deg(psi));
  return Reply::success(b, {{"will_intercept", rep.will_intercept}, {"leg", rep.leg}});
}

Reply fly_ils(const FlyIls& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  const nav::NavDatabase& navdb = ctx.airspace.navdb;
  const auto loc = guidance::find_localizer(navdb, c.runway);
  if (!loc)
    return Reply::error(ErrorCode::unknown_waypoint,
                        "no runway " + c.runway + " (expected AIRPORT/RWY of the nav data)");
  if (!loc->ils)
    return Reply::error(ErrorCode::rejected, "runway " + loc->key + " has no ILS (nav data)");
  try {  // the aircraft first: a refused clearance changes nothing
    f->aircraft.command_ils(*loc, loc->gs_angle_rad, loc->tch_m);
  } catch (const Error& e) {
    return Reply::error(ErrorCode::rejected, e.what());
  }
  const double psi = f->aircraft.targets().lateral.psi_d_rad;
  const auto rep = f->guidance.ils_approach(*loc, psi);
  char b[200];
  if (rep.will_intercept)
    std::snprintf(b, sizeof b,
                  "%s cleared ILS %s course %03.0f: heading %03.0f intercepts in %.1f nm",
                  c.callsign.c_str(), loc->key.c_str(), rad_to_deg(loc->course_rad),
                  rad_to_deg(psi), m_to_nm(rep.distance_m));
  else
    std::snprintf(b, sizeof b,
                  "%s cleared ILS %s course %03.0f: warning: heading %03.0f will not intercept "
                  "the localizer",
                  c.callsign.c_str(), loc->key.c_str(), rad_to_deg(loc->course_rad),
                  rad_to_deg(psi));
  return Reply::success(
      b, {{"will_intercept", rep.will_intercept},
          {"course_deg", rad_to_deg(loc->course_rad)},
          {"glide_slope_deg", rad_to_deg(loc->gs_angle_rad)},
          {"tch_ft", m_to_ft(loc->tch_m)}});
}

Reply go_around(const GoAround& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  try {
    f->aircraft.command_go_around(c.alt_m);
  } catch (const Error& e) {
    return Reply::error(ErrorCode::rejected, e.what());
  }
  // The missed approach flies the runway course: the localizer route ends here.
  const double course = f->aircraft.ils_runway().course_rad;
  f->guidance.manager().hold_heading(course);
  f->guidance.set_localizer(std::nullopt);
  char b[160];
  std::snprintf(b, sizeof b, "%s going around: climbing on course %03.0f to %.0f ft",
                c.callsign.c_str(), rad_to_deg(course), m_to_ft(f->aircraft.targets().h_m));
  return Reply::success(b, {{"alt_ft", m_to_ft(f->aircraft.targets().h_m)}});
}

}  // namespace tgf::server::commands

#include "server/commands/route_commands.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "adm/guidance/lateral/nav_waypoint.h"
#include "adm/guidance/lateral/route_text.h"
#include "adm/guidance/localizer.h"
#include "adm/navigation/magnetic.h"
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
  auto w = guidance::lookup_waypoint(c.waypoint, ctx.airspace.navdb);  // or a fix-radial-dist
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
  // As in BlueSky, the first waypoint of an empty route is flown to at once, unless the
  // aircraft is on an ATC vector (HDG), which it keeps until CAPTURE, INTERCEPT or DIRECT
  // (seed 12.6); later ones extend the route.
  m.add_waypoint(*w);
  return Reply::success(c.callsign + " route " + std::to_string(m.route().size()) +
                        " waypoint(s), last " + w->id + "; " + mode());
}

namespace {
std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}
}  // namespace

Reply assign_route(const AssignRoute& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  auto& m = f->guidance.manager();
  const nav::NavDatabase& navdb = ctx.airspace.navdb;
  const auto mode = [&m] { return std::string(guidance::to_string(m.mode())); };
  std::string text;
  for (const auto& w : c.waypoints) text += (text.empty() ? "" : " ") + upper(w);
  // Every token whole to the route grammar (route_text.h: legs, options, restrictions).
  guidance::Route r;
  try {
    r = guidance::parse_route(text, navdb,
                              ctx.airspace.headings_magnetic ? guidance::CourseReference::magnetic
                                                             : guidance::CourseReference::true_north);
  } catch (const Error& e) {
    const std::string why = e.what();
    return Reply::error(why.find("is not in the nav database") != std::string::npos
                            ? ErrorCode::unknown_waypoint
                            : ErrorCode::bad_arg,
                        why);
  }
  // A route ending at a runway threshold ends on its localizer (seed 11.3's FAF -> localizer).
  auto loc = r.empty() ? std::nullopt : guidance::find_localizer(navdb, r.legs().back().fix.id);
  if (loc) r = guidance::end_on_localizer(r, *loc);
  const std::size_t legs = r.size();
  if (legs == 1 && loc) {  // the threshold alone: the localizer from the present vector
    f->guidance.ils_approach(*loc, f->aircraft.targets().lateral.psi_d_rad);
    return Reply::success(c.callsign + " route " + text + "; " + mode());
  }
  const bool initial_fix = r.initial_fix_capture();
  const std::string first = r.legs().front().fix.id;
  m.assign_route(std::move(r));
  f->guidance.set_localizer(std::move(loc));
  if (initial_fix)
    m.capture_initial_fix();  // ":IF" on the first fix (seed 12.7)
  else if (legs >= 2)
    m.capture_automatic();
  else
    m.direct_to(first);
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
  // The vector held now (seed 12.6: the vectored capture "cannot change the heading"): the
  // heading-hold target, or the present heading when the aircraft was following the route.
  const guidance::GuidanceInput now = f->guidance.present_input(f->aircraft, ctx.airspace.env);
  const auto rep = m.capture_vectored(now);
  const double psi_true = m.status().mode == guidance::GuidanceMode::vectored_capture
                              ? f->guidance.manager().vector_rad()
                              : now.heading_rad;
  const double psi =  // as the pilot reads it (magnetic where the headings are)
      nav::true_to_magnetic_rad(psi_true, ctx.airspace.variation_rad(now.pos));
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
      b, {{"will_intercept", rep.will_intercept}, {"course_deg", rad_to_deg(loc->course_rad)}});
}

Reply hold_at(const HoldAtFix& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  const auto w = guidance::lookup_waypoint(c.fix, ctx.airspace.navdb);  // or fix-radial-distance
  if (!w) return Reply::error(ErrorCode::unknown_waypoint, "no waypoint " + c.fix);
  guidance::HoldSpec s;
  s.fix = *w;
  // A published holding course is magnetic (seed 8.3.4) where the nav data give a variation.
  const double var = ctx.airspace.variation_rad(w->pos);
  s.inbound_course_rad =
      c.inbound_rad ? nav::magnetic_to_true_rad(*c.inbound_rad, var) : std::nan("");
  s.turn = c.turn && *c.turn == TurnDirection::left ? -1 : +1;
  if (c.leg) {
    // Minutes ("1.5", in (0, 10]) or a distance ("5NM", in (0, 50] nm): a DME-style hold.
    std::string leg = upper(*c.leg);
    const bool nm = leg.size() > 2 && leg.ends_with("NM");
    if (nm) leg.resize(leg.size() - 2);
    char* end = nullptr;
    const double v = std::strtod(leg.c_str(), &end);
    bool number = !leg.empty() && end == leg.c_str() + leg.size() && std::isfinite(v);
    for (char ch : leg) number = number && (std::isdigit(static_cast<unsigned char>(ch)) || ch == '.');
    if (!number || !(v > 0) || v > (nm ? 50.0 : 10.0))
      return Reply::error(ErrorCode::bad_arg,
                          "HOLD leg '" + *c.leg +
                              "': minutes in (0, 10] (1.5) or a distance in (0, 50] nm (5NM)");
    if (nm)
      s.leg_distance_m = nm_to_m(v);
    else
      s.leg_time_s = 60.0 * v;
  }
  f->guidance.manager().hold_at(s);  // a tgf::Error (nothing changed) is REJECTED
  char b[200];
  const std::string course =
      c.inbound_rad ? [&] {
        char n[16];
        std::snprintf(n, sizeof n, "%03.0f", rad_to_deg(*c.inbound_rad));
        return std::string(n);
      }()
                    : std::string("as flown");
  std::string leg = "ICAO leg time";
  if (s.leg_distance_m > 0) {
    char n[24];
    std::snprintf(n, sizeof n, "%.1f nm legs", m_to_nm(s.leg_distance_m));
    leg = n;
  } else if (s.leg_time_s > 0) {
    char n[24];
    std::snprintf(n, sizeof n, "%.1f min legs", s.leg_time_s / 60.0);
    leg = n;
  }
  std::snprintf(b, sizeof b, "%s holding at %s inbound %s%s %s turns %s", c.callsign.c_str(),
                w->id.c_str(), course.c_str(), c.inbound_rad && var != 0.0 ? " magnetic" : "",
                s.turn < 0 ? "left" : "right", leg.c_str());
  return Reply::success(b, {{"fix", w->id},
                            {"turn", s.turn < 0 ? "L" : "R"},
                            {"leg_time_s", s.leg_time_s},
                            {"leg_distance_nm", m_to_nm(s.leg_distance_m)}});
}

}  // namespace tgf::server::commands

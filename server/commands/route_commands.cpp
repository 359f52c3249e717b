#include "server/commands/route_commands.h"

#include <algorithm>
#include <cstdio>

#include "adm/atmosphere.h"
#include "adm/control/flap_schedule.h"
#include "adm/guidance/lateral/nav_waypoint.h"
#include "adm/guidance/lateral/route_text.h"
#include "adm/guidance/localizer.h"
#include "adm/guidance/vertical/route_restrictions.h"
#include "adm/performance/performance.h"
#include "core/error.h"
#include "core/units.h"

namespace tgf::server::commands {

using namespace units;

namespace {
// A typed crossing restriction as the route's constraints, checked against the type: the
// altitudes below its ceiling, the speed inside its envelope at the restriction's altitude.
// Throws tgf::Error (the handler answers REJECTED, nothing changed).
guidance::Constraints restriction_of(const std::optional<AltitudeRestrictionArg>& alt,
                                     const std::optional<SpeedTarget>& spd, const Flight& f,
                                     SimulationContext& ctx, const std::string& fix) {
  guidance::Constraints c;
  double h_check = f.aircraft.state().position.h_m;
  if (alt) {
    using K = AltitudeRestrictionArg::Kind;
    c.flight_level = alt->flight_level;
    switch (alt->kind) {
      case K::at:
        c.altitude = guidance::AltitudeConstraint::at;
        c.alt_m = alt->lo_m;
        break;
      case K::at_or_above:
        c.altitude = guidance::AltitudeConstraint::at_or_above;
        c.alt_m = alt->lo_m;
        break;
      case K::at_or_below:
        c.altitude = guidance::AltitudeConstraint::at_or_below;
        c.alt_m = alt->hi_m;
        break;
      case K::window:
        c.altitude = guidance::AltitudeConstraint::window;
        c.alt_m = alt->lo_m;
        c.alt_upper_m = alt->hi_m;
        break;
    }
    h_check = alt->kind == K::at_or_below ? std::min(h_check, alt->hi_m) : alt->lo_m;
    const auto& t = f.aircraft.model().type();
    const double ceiling =
        perf::max_altitude_m(t, f.aircraft.state().mass_kg, ctx.airspace.env.dT_K);
    // Unflyable only when the lowest altitude it allows is above the ceiling.
    if (alt->kind != K::at_or_below && alt->lo_m > ceiling)
      throw Error(fix + ": " + fmt_alt(alt->lo_m) + " is above the " + t.code + " ceiling of " +
                  fmt_alt(ceiling));
  }
  if (spd) {
    if (spd->kind == SpeedTarget::Kind::mach)
      c.mach_max = spd->value;
    else if (spd->kind == SpeedTarget::Kind::cas)
      c.cas_max_mps = spd->value;
    else
      throw Error(fix + ": " + fmt_speed(*spd) + ": a crossing speed is kt CAS or a Mach");
    // Up to V_MO/M_MO there; down to the landing configuration's minimum (a restriction at a
    // final approach fix is flown with flaps, as a commanded speed is).
    const auto& ac = f.aircraft;
    const auto& t = ac.model().type();
    const double h = std::max(h_check, 0.0);
    const auto cond = atmosphere::conditions(h, ctx.airspace.env.dT_K);
    const double cas =
        spd->kind == SpeedTarget::Kind::mach ? atmosphere::mach_to_cas(spd->value, cond) : spd->value;
    const double vmin = control::min_selectable_speed_cas_mps(
        t, ctx.traffic.global(), ac.state().mass_kg, h, ctx.airspace.env.dT_K);
    const double vmax = perf::max_speed_cas_mps(t, h, ctx.airspace.env.dT_K);
    if (cas < vmin || cas > vmax * (1.0 + 1e-9))
      throw Error(fix + ": " + fmt_speed(*spd) + " is outside the " + t.code + " envelope at " +
                  fmt_alt(h) + " (" + fmt_kt(vmin) + " with flaps .. " + fmt_kt(vmax) + " CAS)");
  }
  vertical::validate(vertical::from_constraints(c));
  return c;
}

// The fix of a ROUTE token: the longest "/"-joined prefix of what precedes the options that
// names a waypoint (route_text.h); empty when none does.
std::string token_fix(const std::string& tok, const nav::NavDatabase& db) {
  const std::string head = tok.substr(0, tok.find(':'));
  std::size_t end = head.size();
  while (end > 0) {
    const std::string id = head.substr(0, end);
    if (guidance::lookup_waypoint(id, db)) return id;
    const std::size_t slash = head.rfind('/', end - 1);
    if (slash == std::string::npos) break;
    end = slash;
  }
  return {};
}
}  // namespace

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
  auto w = guidance::lookup_waypoint(c.waypoint, ctx.airspace.navdb);
  if (!w) return Reply::error(ErrorCode::unknown_waypoint, "no waypoint " + c.waypoint);
  w->constraints = restriction_of(c.alt, c.speed, *f, ctx, "ADDWPT " + c.callsign + " " + w->id);
  const bool first = m.route().size() == 0;
  m.append_waypoint(*w);
  f->vertical.resume();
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
    const std::string id = token_fix(w, navdb);
    if (id.empty())
      return Reply::error(ErrorCode::unknown_waypoint, "no waypoint " + w.substr(0, w.find_first_of("/:")));
    text += (text.empty() ? "" : " ") + w;
  }
  guidance::Route r = guidance::parse_route(text, navdb);  // a bad restriction: REJECTED
  for (std::size_t i = 0; i < r.size(); ++i) {  // restrictions the type cannot fly: REJECTED
    const auto& k = r[i].fix.constraints;
    using AK = AltitudeRestrictionArg::Kind;
    std::optional<AltitudeRestrictionArg> alt;
    switch (k.altitude) {
      case guidance::AltitudeConstraint::none:
        break;
      case guidance::AltitudeConstraint::at:
        alt = AltitudeRestrictionArg{AK::at, k.alt_m, k.alt_m, k.flight_level};
        break;
      case guidance::AltitudeConstraint::at_or_above:
        alt = AltitudeRestrictionArg{AK::at_or_above, k.alt_m, 0.0, k.flight_level};
        break;
      case guidance::AltitudeConstraint::at_or_below:
        alt = AltitudeRestrictionArg{AK::at_or_below, 0.0, k.alt_m, k.flight_level};
        break;
      case guidance::AltitudeConstraint::window:
        alt = AltitudeRestrictionArg{AK::window, k.alt_m, k.alt_upper_m, k.flight_level};
        break;
    }
    std::optional<SpeedTarget> spd;
    if (k.cas_max_mps) spd = SpeedTarget::cas_mps(*k.cas_max_mps);
    if (k.mach_max) spd = SpeedTarget::mach(*k.mach_max);
    if (alt || spd) restriction_of(alt, spd, *f, ctx, "ROUTE " + c.callsign + " " + r[i].fix.id);
  }
  // A route ending at a runway threshold ends on its localizer (seed 11.3's FAF -> localizer).
  auto loc = r.empty() ? std::nullopt : guidance::find_localizer(navdb, r.legs().back().fix.id);
  if (loc) r = guidance::end_on_localizer(r, *loc);
  const std::size_t legs = r.size();
  if (legs == 1 && loc) {  // the threshold alone: the localizer from the present vector
    f->guidance.ils_approach(*loc, f->aircraft.targets().lateral.psi_d_rad);
    return Reply::success(c.callsign + " route " + text + "; " + mode());
  }
  m.assign_route(std::move(r));
  f->vertical.resume();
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
  if (m.direct_to(c.waypoint)) {
    f->vertical.resume();
    return Reply::success(c.callsign + " direct " + c.waypoint);
  }
  const auto w = guidance::find_waypoint(ctx.airspace.navdb, c.waypoint);
  if (!w) return Reply::error(ErrorCode::unknown_waypoint, "no waypoint " + c.waypoint);
  m.direct_to_off_route(*w);
  return Reply::success(c.callsign + " direct " + c.waypoint +
                        " (not on the route: hold there; the route is kept)");
}

Reply cross_fix(const CrossFix& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  auto& m = f->guidance.manager();
  const auto& route = m.route();
  const guidance::GuidanceStatus st = m.status();
  const int from = st.leg >= 0 && !st.route_complete ? st.leg : 0;
  int leg = -1;
  bool behind = false;
  for (std::size_t i = 0; i < route.size(); ++i) {
    if (route[i].fix.id != c.fix) continue;
    if (static_cast<int>(i) >= from && !st.route_complete) {
      leg = static_cast<int>(i);
      break;
    }
    behind = true;
  }
  if (leg < 0) {
    if (behind)
      return Reply::error(ErrorCode::rejected,
                          "CROSS " + c.callsign + ": " + c.fix + " is behind it on the route");
    if (!guidance::lookup_waypoint(c.fix, ctx.airspace.navdb))
      return Reply::error(ErrorCode::unknown_waypoint, "no waypoint " + c.fix);
    return Reply::error(ErrorCode::rejected,
                        "CROSS " + c.callsign + ": " + c.fix + " is not on its route");
  }
  const guidance::Constraints k =
      restriction_of(c.alt, c.speed, *f, ctx, "CROSS " + c.callsign + " " + c.fix);
  m.set_constraints(leg, k);
  f->vertical.resume();
  std::string what = " cross " + c.fix;
  const vertical::Restriction r = vertical::from_constraints(k);
  char b[96];
  switch (r.altitude.kind) {
    case vertical::AltitudeKind::at_or_above:
      std::snprintf(b, sizeof b, " at or above %.0f ft", m_to_ft(r.altitude.lo_m));
      break;
    case vertical::AltitudeKind::at_or_below:
      std::snprintf(b, sizeof b, " at or below %.0f ft", m_to_ft(r.altitude.hi_m));
      break;
    case vertical::AltitudeKind::window:
      std::snprintf(b, sizeof b, " between %.0f and %.0f ft", m_to_ft(r.altitude.lo_m),
                    m_to_ft(r.altitude.hi_m));
      break;
    default:
      std::snprintf(b, sizeof b, " at %.0f ft", m_to_ft(r.altitude.lo_m));
      break;
  }
  what += b;
  if (c.speed) what += " " + fmt_speed(*c.speed);
  return Reply::success(c.callsign + what, {{"fix", c.fix}, {"leg", leg}});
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

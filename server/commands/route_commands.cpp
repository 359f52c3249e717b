#include "server/commands/route_commands.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "adm/atmosphere.h"
#include "adm/control/flap_schedule.h"
#include "adm/guidance/lateral/nav_waypoint.h"
#include "adm/guidance/lateral/route_text.h"
#include "adm/guidance/localizer.h"
#include "adm/guidance/vertical/route_restrictions.h"
#include "adm/performance/performance.h"
#include "adm/navigation/magnetic.h"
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
  auto w = guidance::lookup_waypoint(c.waypoint, ctx.airspace.navdb);  // or a fix-radial-dist
  if (!w) return Reply::error(ErrorCode::unknown_waypoint, "no waypoint " + c.waypoint);
  w->constraints = restriction_of(c.alt, c.speed, *f, ctx, "ADDWPT " + c.callsign + " " + w->id);
  // As in BlueSky, the first waypoint of an empty route is flown to at once, unless the
  // aircraft is on an ATC vector (HDG), which it keeps until CAPTURE, INTERCEPT or DIRECT
  // (seed 12.6); later ones extend the route.
  m.add_waypoint(*w);
  f->vertical.resume();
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
  const bool initial_fix = r.initial_fix_capture();
  const std::string first = r.legs().front().fix.id;
  m.assign_route(std::move(r));
  f->vertical.resume();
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
  if (!loc->ils)
    return Reply::error(ErrorCode::rejected, "runway " + loc->key + " has no ILS (nav data)");
  // On a route (following or capturing it, the localizer not yet its active leg) the route is
  // kept and ends on the localizer: the aircraft flies its legs and restrictions to the final,
  // and its approach energy counts the distance along them (seed 10.7). [PROPOSED: a STAR or
  // transition is flown to the final as filed; ATC vectors (HDG) end the route first.]
  auto& m = f->guidance.manager();
  const guidance::GuidanceStatus st = m.status();
  const int last = static_cast<int>(m.route().size()) - 1;
  const bool on_route = (m.mode() == guidance::GuidanceMode::route_following ||
                         m.mode() == guidance::GuidanceMode::automatic_capture) &&
                        !st.route_complete && st.leg >= 0 &&
                        !(st.leg == last && m.route()[static_cast<std::size_t>(last)].fix.id ==
                                                loc->key);
  const bool ends_on_loc = !m.route().empty() &&
                           m.route().legs().back().fix.id == loc->key &&
                           m.route().legs().back().type == guidance::LegType::CF;
  try {  // the aircraft first: a refused clearance changes nothing
    if (on_route && !ends_on_loc) {
      guidance::Route check = m.route();  // the localizer leg must append (throws if not)
      check.append(loc->leg());
    }
    f->aircraft.command_ils(*loc, loc->gs_angle_rad, loc->tch_m);
  } catch (const Error& e) {
    return Reply::error(ErrorCode::rejected, e.what());
  }
  if (on_route) {
    if (!ends_on_loc) m.append_leg(loc->leg());
    f->guidance.set_localizer(*loc);
    const double x = f->guidance.route_distance_to_localizer_m();
    char b[200];
    std::snprintf(b, sizeof b, "%s cleared ILS %s course %03.0f: via the route, %s",
                  c.callsign.c_str(), loc->key.c_str(), rad_to_deg(loc->course_rad),
                  std::isfinite(x) ? (std::to_string(static_cast<int>(std::lround(m_to_nm(x)))) +
                                      " nm along it to the threshold")
                                         .c_str()
                                   : "the localizer leg next");
    return Reply::success(
        b, {{"will_intercept", true},
            {"via_route", true},
            {"course_deg", rad_to_deg(loc->course_rad)},
            {"glide_slope_deg", rad_to_deg(loc->gs_angle_rad)},
            {"tch_ft", m_to_ft(loc->tch_m)}});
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

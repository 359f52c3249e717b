#include "server/commands/fms_commands.h"

#include <cmath>
#include <numbers>

#include "adm/guidance/lateral/route_text.h"
#include "adm/guidance/localizer.h"
#include "adm/navigation/geodesy.h"
#include "core/error.h"
#include "core/units.h"

namespace tgf::server::commands {

using namespace units;

namespace {

// [PROPOSED] The final approach fix of a DEST approach: 10 nm before the threshold on the
// extended centre line, the edge of the localizer's +-35 deg coverage (localizer.h), where a
// 3 deg glide slope is 3,180 ft above the threshold (ICAO Doc 8168 places the FAF of a precision
// approach typically 4-10 nm out).
constexpr double kFinalFixDistance_m = nm_to_m(10.0);
// [PROPOSED] A DEST arrival is cleared for its ILS 30 nm along the route from the threshold
// (the issue 11 case: "30 nm from the threshold, cleared ILS"): beyond the 20 nm cap of eq.
// 10.4 and the glide slope's coverage, so prepare for approach (seed 10.2) plans the whole
// energy loss; the route's restrictions stay flown to the final.
constexpr double kClearanceRange_m = nm_to_m(30.0);
// [PROPOSED] Below 1 kt the wind does not choose the runway (calm, ICAO Annex 14 reports "calm").
constexpr double kCalm_mps = kt_to_mps(1.0);

double angle_between(double a, double b) {
  return std::abs(std::remainder(a - b, 2.0 * std::numbers::pi));
}

// The ILS runway of `apt` to land on (see fms_commands.h), or nullptr when none has an ILS.
const nav::Runway* choose_runway(const nav::Airport& apt, const nav::LatLon& from,
                                 const Airspace& airspace) {
  const dynamics::WindSample w = airspace.wind.at(apt.elev_m);
  const double course_in = nav::geodesic_inverse(from, apt.ref).azi_rad;
  const nav::Runway* best = nullptr;
  double best_head = 0.0, best_turn = 0.0;
  for (const nav::Runway& r : apt.runways) {
    if (!r.ils) continue;
    // The air moves toward (north, east): a headwind blows against the landing course.
    const double head = -(w.north_mps * std::cos(r.true_course_rad) +
                          w.east_mps * std::sin(r.true_course_rad));
    const double turn = angle_between(course_in, r.true_course_rad);
    const bool better = !best || head > best_head + kCalm_mps ||
                        (std::abs(head - best_head) <= kCalm_mps && turn < best_turn);
    if (better) {
      best = &r;
      best_head = head;
      best_turn = turn;
    }
  }
  return best;
}

nav::LatLon position_of(const Flight& f) {
  const auto& p = f.aircraft.state().position;
  return {p.lat_rad, p.lon_rad};
}

bool lnav_on(const Flight& f) {
  return f.guidance.manager().mode() != guidance::GuidanceMode::heading_hold;
}

// DEST to a runway: the route gets the final approach fix (at the glide-slope altitude) and the
// threshold on the localizer; a flight that followed its route goes on to the fix it flew to.
Reply approach(Flight& f, const guidance::Localizer& loc, const std::string& dest,
               SimulationContext& ctx) {
  auto& m = f.guidance.manager();
  const nav::NavDatabase& navdb = ctx.airspace.navdb;
  auto threshold = guidance::lookup_waypoint(loc.key, navdb);
  if (!threshold) return Reply::error(ErrorCode::unknown_waypoint, "no runway " + loc.key);
  guidance::Waypoint faf;
  faf.id = loc.key.substr(0, loc.key.find('/')) + loc.key.substr(loc.key.find('/') + 1) + "_FAF";
  faf.pos = nav::geodesic_direct(loc.threshold, loc.course_rad + std::numbers::pi,
                                 kFinalFixDistance_m);
  // At the glide slope less the threshold crossing height, to the 100 ft below: reached level
  // or from below, as the ILS capture needs (aircraft.h).
  const double gs_ft = m_to_ft(loc.elev_m + kFinalFixDistance_m * std::tan(loc.gs_angle_rad));
  faf.constraints.altitude = guidance::AltitudeConstraint::at;
  faf.constraints.alt_m = ft_to_m(std::floor(gs_ft / 100.0) * 100.0);

  const guidance::GuidanceStatus st = m.status();
  const bool following = lnav_on(f) && !m.route().empty() && !st.route_complete && st.leg >= 0;
  const std::string resume_at = following ? std::string(st.fix_id) : faf.id;
  guidance::Route r = m.route();
  if (st.route_complete) r.clear();
  r.append_waypoint(faf);
  r.append_waypoint(*threshold);
  r = guidance::end_on_localizer(r, loc);
  m.assign_route(std::move(r));
  if (!m.direct_to(resume_at)) m.direct_to(faf.id);
  f.vertical.resume();
  f.guidance.set_localizer(loc);
  f.approach_on_final = true;
  f.destination = dest;
  char b[200];
  std::snprintf(b, sizeof b,
                "%s destination %s: ILS %s course %03.0f via %s at %.0f ft; LNAV VNAV on",
                f.callsign.c_str(), dest.c_str(), loc.key.c_str(), rad_to_deg(loc.course_rad),
                faf.id.c_str(), m_to_ft(faf.constraints.alt_m));
  return Reply::success(b, {{"runway", loc.key}, {"final_fix", faf.id}});
}

}  // namespace

Reply set_destination(const SetDestination& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  const nav::NavDatabase& navdb = ctx.airspace.navdb;
  const std::string& d = c.destination;
  if (d.find('/') != std::string::npos) {  // DEST acid KJFK/04L: that runway
    const auto loc = guidance::find_localizer(navdb, d);
    if (!loc) return Reply::error(ErrorCode::unknown_waypoint, "no runway " + d);
    if (!loc->ils)
      return Reply::error(ErrorCode::rejected, "runway " + loc->key + " has no ILS (nav data)");
    return approach(*f, *loc, d, ctx);
  }
  auto& m = f->guidance.manager();
  if (const nav::Airport* apt = navdb.airport(d)) {
    const nav::LatLon from = m.route().empty() || m.status().route_complete
                                 ? position_of(*f)
                                 : m.route().legs().back().fix.pos;
    if (const nav::Runway* rwy = choose_runway(*apt, from, ctx.airspace)) {
      const auto loc = guidance::find_localizer(navdb, apt->id + "/" + rwy->id);
      if (loc) return approach(*f, *loc, d, ctx);
    }
  }
  // A waypoint, or an airport without an ILS runway (its reference point): the route's last.
  const auto w = guidance::lookup_waypoint(d, navdb);
  if (!w) return Reply::error(ErrorCode::unknown_waypoint, "no airport or waypoint " + d);
  const bool only = m.route().empty() || m.status().route_complete;
  if (only) {
    guidance::Route r;
    r.append_waypoint(*w);
    m.assign_route(std::move(r));
    m.direct_to(w->id);  // BlueSky: the only waypoint is flown to, LNAV and VNAV on
    f->vertical.resume();
  } else {
    m.append_waypoint(*w);
  }
  f->destination = d;
  return Reply::success(c.callsign + " destination " + d + (only ? "; LNAV VNAV on" : ""));
}

Reply set_origin(const SetOrigin& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  if (!ctx.airspace.navdb.airport(c.origin) &&
      !guidance::lookup_waypoint(c.origin, ctx.airspace.navdb))
    return Reply::error(ErrorCode::unknown_waypoint, "no airport or waypoint " + c.origin);
  f->origin = c.origin;
  return Reply::success(c.callsign + " origin " + c.origin);
}

Reply set_lnav(const SetLnav& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  auto& m = f->guidance.manager();
  if (!c.state)
    return Reply::success(c.callsign + " LNAV " + (lnav_on(*f) ? "ON" : "OFF"),
                          {{"lnav", lnav_on(*f)}});
  if (*c.state == Switch::off) {
    // As HDG: the heading hold ends an ILS clearance (the localizer and DEST's final approach).
    const FlightPhase p = f->aircraft.phase();
    const bool cleared_ils =
        f->aircraft.ils_armed() || p == FlightPhase::approach || p == FlightPhase::flare;
    if (lnav_on(*f) || cleared_ils) {
      const double psi = f->aircraft.state().psi_rad;
      try {
        f->aircraft.command_heading(psi, control::TurnDirection::shortest);
      } catch (const Error& e) {
        return Reply::error(ErrorCode::rejected, e.what());
      }
      m.hold_heading(psi);
    }
    if (cleared_ils) {
      f->guidance.set_localizer(std::nullopt);
      f->approach_on_final = false;
    }
    std::string reply = c.callsign + " LNAV OFF: heading " +
                        std::to_string(static_cast<int>(
                            std::lround(rad_to_deg(f->aircraft.state().psi_rad)))) +
                        " true";
    if (cleared_ils)
      reply += ", ILS approach cancelled, maintaining " +
               std::to_string(static_cast<int>(std::lround(m_to_ft(f->aircraft.targets().h_m)))) +
               " ft";
    return Reply::success(reply);
  }
  const guidance::GuidanceStatus st = m.status();
  if (m.route().empty() || st.route_complete)
    return Reply::error(ErrorCode::rejected,
                        "LNAV " + c.callsign + ": no waypoints or destination");
  if (lnav_on(*f)) return Reply::success(c.callsign + " LNAV ON");
  if (m.route().size() >= 2)
    m.capture_automatic();  // seed 8.3.2.1 (BlueSky: direct to the active waypoint)
  else
    m.direct_to(m.route()[0].fix.id);
  f->vertical.resume();
  return Reply::success(c.callsign + " LNAV ON: " + guidance::to_string(m.mode()));
}

Reply set_vnav(const SetVnav& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  const bool on = lnav_on(*f) && !f->vertical.altitudes_suspended();
  if (!c.state) return Reply::success(c.callsign + " VNAV " + (on ? "ON" : "OFF"), {{"vnav", on}});
  if (*c.state == Switch::off) {
    f->vertical.suspend_altitudes();
    f->vertical.suspend_speeds();
    return Reply::success(c.callsign + " VNAV OFF");
  }
  if (!lnav_on(*f))
    return Reply::error(ErrorCode::rejected, "VNAV " + c.callsign + ": VNAV ON requires LNAV ON");
  if (f->guidance.manager().route().empty())
    return Reply::error(ErrorCode::rejected,
                        "VNAV " + c.callsign + ": no waypoints or destination");
  f->vertical.resume();
  return Reply::success(c.callsign + " VNAV ON");
}

void engage_destination_approaches(SimulationContext& ctx) {
  for (std::size_t i = 0; i < ctx.traffic.size(); ++i) {
    Flight& f = ctx.traffic[i];
    if (!f.approach_on_final || f.aircraft.phase() != FlightPhase::airborne) continue;
    const auto& loc = f.guidance.localizer();
    const auto& m = f.guidance.manager();
    if (!loc) {
      f.approach_on_final = false;  // a later route or ILS command took over
      continue;
    }
    const guidance::GuidanceStatus st = m.status();
    const bool on_final = m.mode() == guidance::GuidanceMode::route_following &&
                          st.leg == static_cast<int>(m.route().size()) - 1;
    // Cleared as ILS on a route is (route_commands.cpp fly_ils): the route flown to the final,
    // the energy counted along it (seed 10.7), once it is within kClearanceRange_m.
    const double x = f.guidance.route_distance_to_localizer_m();
    if (!on_final && !(std::isfinite(x) && x <= kClearanceRange_m)) continue;
    f.approach_on_final = false;
    try {
      f.aircraft.command_ils(*loc, loc->gs_angle_rad, loc->tch_m);
    } catch (const Error&) {
      // Not in the speed-altitude plane (already on an approach): it flies what it flies.
    }
  }
}

}  // namespace tgf::server::commands

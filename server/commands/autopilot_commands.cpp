#include "server/commands/autopilot_commands.h"

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "adm/atmosphere.h"
#include "adm/control/flap_schedule.h"
#include "adm/navigation/magnetic.h"
#include "adm/performance/performance.h"
#include "core/error.h"
#include "core/units.h"

namespace tgf::server::commands {
namespace {
using namespace units;

// SPI is held for 18 s, as an ICAO Mode A/C transponder does (Annex 10 Vol. IV 3.1.1.6).
constexpr double kIdentPulse_s = 18.0;

control::TurnDirection turn_of(TurnDirection d) {
  switch (d) {
    case TurnDirection::left:
      return control::TurnDirection::left;
    case TurnDirection::right:
      return control::TurnDirection::right;
    case TurnDirection::shortest:
      break;
  }
  return control::TurnDirection::shortest;
}
}  // namespace

Reply heading(const SetHeading& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  // ATC headings are magnetic where the nav data give a variation (Airspace::headings_magnetic).
  const auto& pos = f->aircraft.state().position;
  const double var = ctx.airspace.variation_rad({pos.lat_rad, pos.lon_rad});
  const double psi = nav::magnetic_to_true_rad(c.hdg_rad, var);
  const FlightPhase before = f->aircraft.phase();
  const bool cleared_ils =
      f->aircraft.ils_armed() || before == FlightPhase::approach || before == FlightPhase::flare;
  try {
    f->aircraft.command_heading(psi, turn_of(c.turn));
  } catch (const Error& e) {
    return Reply::error(ErrorCode::rejected, e.what());
  }
  f->guidance.manager().hold_heading(psi, turn_of(c.turn));  // leaves the route
  if (cleared_ils) f->guidance.set_localizer(std::nullopt);  // the vector ends the approach
  // Before 400 ft the aircraft holds the runway course (aircraft.h): fly the heading after that.
  const FlightPhase p = f->aircraft.phase();
  const bool departing = p == FlightPhase::parked || p == FlightPhase::takeoff_roll ||
                         p == FlightPhase::rotation || p == FlightPhase::initial_climb;
  if (departing) f->heading_after_takeoff = f->aircraft.targets().lateral;
  char b[160];
  std::snprintf(b, sizeof b, "%s heading %03.0f%s%s", c.callsign.c_str(), rad_to_deg(c.hdg_rad),
                c.turn == TurnDirection::left    ? " left"
                : c.turn == TurnDirection::right ? " right"
                                                 : "",
                var != 0.0 ? " magnetic" : "");
  if (var != 0.0)
    std::snprintf(b + std::strlen(b), sizeof b - std::strlen(b), " (%03.0f true)",
                  rad_to_deg(psi));
  if (departing)
    std::snprintf(b + std::strlen(b), sizeof b - std::strlen(b), " after take-off (from 400 ft)");
  if (cleared_ils)
    std::snprintf(b + std::strlen(b), sizeof b - std::strlen(b),
                  ", ILS approach cancelled, maintaining %.0f ft",
                  m_to_ft(f->aircraft.targets().h_m));
  return Reply::success(b);
}

Reply altitude(const SetAltitude& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  const auto& t = f->aircraft.model().type();
  const double ceiling =
      perf::max_altitude_m(t, f->aircraft.state().mass_kg, ctx.airspace.env.dT_K);
  if (c.alt_m > ceiling)
    return Reply::error(ErrorCode::rejected, fmt_alt(c.alt_m) + " is above the " + t.code +
                                                 " ceiling of " + fmt_alt(ceiling));
  const FlightPhase was = f->aircraft.phase();
  f->aircraft.command_altitude(c.alt_m, c.rate_mps);
  const bool had = f->vertical.target().active && !f->vertical.altitudes_suspended();
  f->vertical.suspend_altitudes();  // ATC's altitude cancels the route's (vertical_guidance.h)
  if (was == FlightPhase::approach || was == FlightPhase::flare)  // seed 5.2.3: landing aborted
    return Reply::success(c.callsign + " going around: altitude " + fmt_alt(c.alt_m));
  return Reply::success(c.callsign + " altitude " + fmt_alt(c.alt_m) +
                        (had ? " (route altitude restrictions cancelled)" : ""));
}

Reply speed(const SetSpeed& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  auto& ac = f->aircraft;
  const auto& t = ac.model().type();
  const double h = std::max(ac.state().position.h_m, ac.targets().h_m);
  const double hl = std::min(ac.state().position.h_m, ac.targets().h_m);
  for (double at : {hl, h}) {
    if (auto why = speed_outside_envelope(t, ctx.traffic.global(), c.speed, at,
                                          ac.state().mass_kg, ctx.airspace.env.dT_K))
      return Reply::error(ErrorCode::rejected, *why);
  }
  switch (c.speed.kind) {
    case SpeedTarget::Kind::mach:
      ac.command_speed_mach(c.speed.value);
      break;
    case SpeedTarget::Kind::cas_mach:
      ac.command_speed_cas_mach(c.speed.value, c.speed.pair_mach);
      break;
    case SpeedTarget::Kind::schedule:
      ac.command_speed_schedule();
      break;
    case SpeedTarget::Kind::cas:
      ac.command_speed_cas(c.speed.value);
      break;
  }
  // ATC's speed cancels the route's speed restrictions; SCHED (resume normal speed) keeps them.
  if (c.speed.kind != SpeedTarget::Kind::schedule) f->vertical.suspend_speeds();
  return Reply::success(c.callsign + " speed " + fmt_speed(c.speed));
}

std::optional<SetSpeed> slowest_flyable_speed(const SetSpeed& c, const SimulationContext& ctx) {
  const Flight* f = ctx.traffic.find(c.callsign);
  if (!f || c.speed.kind == SpeedTarget::Kind::schedule) return std::nullopt;
  const auto& ac = f->aircraft;
  const auto& t = ac.model().type();
  const double dT = ctx.airspace.env.dT_K;
  double vmin = 0.0;
  bool below = false;
  for (double at : {ac.state().position.h_m, ac.targets().h_m}) {
    const double v = control::min_selectable_speed_cas_mps(t, ctx.traffic.global(),
                                                           ac.state().mass_kg, at, dT);
    const auto cond = atmosphere::conditions(at, dT);
    const double cas = c.speed.is_mach() ? atmosphere::mach_to_cas(c.speed.value, cond)
                       : c.speed.kind == SpeedTarget::Kind::cas_mach
                           ? std::min(c.speed.value, atmosphere::mach_to_cas(c.speed.pair_mach, cond))
                           : c.speed.value;
    below = below || cas < v;
    vmin = std::max(vmin, v);
  }
  if (!below) return std::nullopt;
  return SetSpeed{c.callsign, SpeedTarget::cas_mps(vmin * (1.0 + 1e-9))};
}

Reply vertical_speed(const SetVerticalSpeed& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  auto& ac = f->aircraft;
  // The ADM flies a commanded vertical speed toward the selected altitude (seed CVS manoeuvre)
  // and keeps only its magnitude. So VS 0 levels off here, and a VS pointing away from the
  // selected altitude first selects the limit that way (the ceiling, or 0 ft): the aircraft
  // holds the VS until told otherwise.
  const double h = ac.state().position.h_m;
  if (c.vs_mps == 0.0) {
    ac.command_altitude(h);
    f->vertical.suspend_altitudes();  // ATC's vertical speed cancels the route's altitudes
    return Reply::success(c.callsign + " vertical speed 0 ft/min: level at " + fmt_alt(h));
  }
  const double to_go_m = ac.targets().h_m - h;
  if (to_go_m * c.vs_mps <= 0.0) {
    const double limit_m = c.vs_mps > 0.0 ? perf::max_altitude_m(ac.model().type(),
                                                                 ac.state().mass_kg,
                                                                 ctx.airspace.env.dT_K)
                                          : 0.0;
    if ((limit_m - h) * c.vs_mps <= 0.0)
      return Reply::error(ErrorCode::rejected,
                          c.callsign + " is at its " +
                              (c.vs_mps > 0.0 ? "ceiling" : "lowest altitude"));
    ac.command_altitude(limit_m, c.vs_mps);
  }
  ac.command_vertical_speed(c.vs_mps);
  f->vertical.suspend_altitudes();
  char b[64];
  std::snprintf(b, sizeof b, "%s vertical speed %.0f ft/min", c.callsign.c_str(),
                mps_to_fpm(c.vs_mps));
  return Reply::success(b);
}

Reply squawk(const SetSquawk& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  f->transponder.mode3a = c.code;
  char b[48];
  std::snprintf(b, sizeof b, "%s squawk %04o", c.callsign.c_str(), c.code);
  return Reply::success(b);
}

Reply ident(const Ident& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  f->ident_until_s = ctx.run.sim_time_s + kIdentPulse_s;
  return Reply::success(c.callsign + " ident");
}

}  // namespace tgf::server::commands

#include "server/commands/conditional_commands.h"

#include <algorithm>
#include <string>

#include "adm/dynamics/derived_state.h"
#include "server/bluesky_dialect.h"
#include "server/command_parser.h"
#include "server/command_spec.h"

namespace tgf::server::commands {

namespace {

double actual(const PendingCondition& c, const Flight& f, const SimulationContext& ctx) {
  const auto& x = f.aircraft.state();
  switch (c.kind) {
    case PendingCondition::Kind::altitude:
      return x.position.h_m;
    case PendingCondition::Kind::cas:
    case PendingCondition::Kind::mach: {
      const auto d = dynamics::derive(f.aircraft.model().type(), ctx.airspace.env,
                                      f.aircraft.last_controls(), x);
      return c.kind == PendingCondition::Kind::cas ? d.cas_mps : d.mach;
    }
    case PendingCondition::Kind::distance:
      return nav::geodesic_inverse({x.position.lat_rad, x.position.lon_rad}, c.point).s_m;
    case PendingCondition::Kind::waypoint: {  // the active leg's index: past the target's leg
      const guidance::GuidanceStatus st = f.guidance.manager().status();
      if (st.route_complete) return static_cast<double>(f.guidance.manager().route().size());
      return static_cast<double>(std::max(st.leg, 0));
    }
  }
  return 0.0;
}

// A waypoint condition follows its waypoint when a new route (ROUTE, an ILS from vectors, ...)
// moves the leg indices: found again on the route ahead (or just passed), else false (dropped:
// BlueSky's route.py drops the commands of the waypoints a new route deletes).
bool follow_waypoint(PendingCondition& c, const Flight& f) {
  const auto& m = f.guidance.manager();
  const auto& route = m.route();
  const auto leg = static_cast<std::size_t>(c.target);  // target = leg + 0.5
  if (leg < route.size() && route[leg].fix.id == c.waypoint) return true;
  const guidance::GuidanceStatus st = m.status();
  const int from = std::max(st.leg - 1, 0);
  for (std::size_t i = static_cast<std::size_t>(from); i < route.size(); ++i)
    if (route[i].fix.id == c.waypoint) {
      c.target = static_cast<double>(i) + 0.5;
      c.last_difference = 1.0;  // still ahead of it (or passing it now)
      return true;
    }
  return false;
}

// Parses the conditional's command as a .scn line would be (the BlueSky dialect, then the
// parser); the condition added to the flight, or the error reply (nothing changed).
Reply add(const std::string& callsign, PendingCondition cond, const std::vector<std::string>& words,
          SimulationContext& ctx, const char* verb) {
  Reply error;
  Flight* f = find_flight(ctx, callsign, error);
  if (!f) return error;
  std::string text;
  for (const auto& w : words) text += (text.empty() ? "" : " ") + w;
  if (text.empty()) return Reply::error(ErrorCode::bad_arg, std::string(verb) + ": no command");
  int counter = 0;
  const DialectResult d = translate_bluesky(text, counter);
  if (d.skip != SkipKind::none || d.quit || d.lines.size() != 1)
    return Reply::error(ErrorCode::bad_arg,
                        std::string(verb) + ": '" + text + "' is not one command tgf runs");
  ParseResult parsed = parse_command(d.lines.front());
  if (const auto* e = std::get_if<ParseError>(&parsed))
    return Reply::error(e->code, std::string(verb) + ": " + e->message);
  Command& cmd = std::get<Command>(parsed);
  if (is_session_command(cmd))
    return Reply::error(ErrorCode::not_allowed,
                        std::string(verb) + ": session commands cannot be conditional");
  cond.command = std::move(cmd);
  cond.text = d.lines.front();
  cond.last_difference = cond.target - actual(cond, *f, ctx);
  f->conditions.push_back(std::move(cond));
  return Reply::success(callsign + " " + verb + ": " + f->conditions.back().text + " when reached");
}

}  // namespace

Reply at_altitude(const AtAltitude& c, SimulationContext& ctx) {
  PendingCondition p;
  p.kind = PendingCondition::Kind::altitude;
  p.target = c.alt_m;
  return add(c.callsign, std::move(p), c.command, ctx, "ATALT");
}

Reply at_speed(const AtSpeed& c, SimulationContext& ctx) {
  PendingCondition p;
  if (c.speed.kind == SpeedTarget::Kind::mach) {
    p.kind = PendingCondition::Kind::mach;
  } else if (c.speed.kind == SpeedTarget::Kind::cas) {
    p.kind = PendingCondition::Kind::cas;
  } else {
    return Reply::error(ErrorCode::bad_arg, "ATSPD: a speed in kt CAS or a Mach number");
  }
  p.target = c.speed.value;
  return add(c.callsign, std::move(p), c.command, ctx, "ATSPD");
}

Reply at_distance(const AtDistance& c, SimulationContext& ctx) {
  PendingCondition p;
  p.kind = PendingCondition::Kind::distance;
  p.target = c.dist_m;
  p.point = {c.lat_rad, c.lon_rad};
  return add(c.callsign, std::move(p), c.command, ctx, "ATDIST");
}

Reply at_waypoint(const AtWaypoint& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  const auto& m = f->guidance.manager();
  const auto& route = m.route();
  const guidance::GuidanceStatus st = m.status();
  const int from = st.leg >= 0 ? st.leg : 0;
  int leg = -1;
  for (std::size_t i = static_cast<std::size_t>(from); !st.route_complete && i < route.size(); ++i)
    if (route[i].fix.id == c.waypoint) {
      leg = static_cast<int>(i);
      break;
    }
  if (leg < 0)  // route.py at: "not found in route"
    return Reply::error(ErrorCode::rejected,
                        "ATWPT " + c.callsign + ": " + c.waypoint + " is not on its route ahead");
  PendingCondition p;
  p.kind = PendingCondition::Kind::waypoint;
  p.target = leg + 0.5;
  p.waypoint = c.waypoint;
  return add(c.callsign, std::move(p), c.command, ctx, "ATWPT");
}

void collect_due_conditions(SimulationContext& ctx, std::vector<DueCommand>& due) {
  for (std::size_t i = 0; i < ctx.traffic.size(); ++i) {
    Flight& f = ctx.traffic[i];
    auto& list = f.conditions;
    for (std::size_t k = 0; k < list.size();) {
      PendingCondition& c = list[k];
      if (c.kind == PendingCondition::Kind::waypoint && !follow_waypoint(c, f)) {
        list.erase(list.begin() + static_cast<std::ptrdiff_t>(k));  // its route was replaced
        continue;
      }
      const double diff = c.target - actual(c, f, ctx);
      if (diff * c.last_difference > 0.0) {  // the same side as before: not yet
        c.last_difference = diff;
        ++k;
        continue;
      }
      due.push_back({f.callsign, std::move(c.text), std::move(c.command)});
      list.erase(list.begin() + static_cast<std::ptrdiff_t>(k));
    }
  }
}

}  // namespace tgf::server::commands

#include "server/commands/traffic_commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "adm/atmosphere.h"
#include "adm/dynamics/derived_state.h"
#include "adm/performance/performance.h"
#include "core/error.h"
#include "core/units.h"
#include "adm/control/flap_schedule.h"
#include "adm/control/terminal_constants.h"
#include "adm/guidance/localizer.h"
#include "adm/navigation/nav_database.h"
#include "server/commands/vertical_report.h"
#include "adm/navigation/magnetic.h"

namespace tgf::server::commands {
namespace {
using namespace units;

/// What every new flight gets: the scenario's 250 kt rule, the transponder's flight id and a
/// Mode S address; then it joins the traffic. Returns its entity number.
std::uint16_t add_flight(std::unique_ptr<Flight> flight, SimulationContext& ctx) {
  vertical::SpeedLimitRule rule;
  rule.enabled = ctx.airspace.speed_limit_250kt;
  flight->aircraft.set_speed_limit_rule(rule);
  flight->transponder.set_flight_id(flight->callsign);
  // A Mode S address per flight: deterministic from the seed, the DIS site and the entity index
  // (tgf has no registry of real 24-bit addresses; [PROPOSED] one visible rule). The site's low
  // 8 bits above the entity index (below 2^20 for a million entities) times an odd factor: site 1
  // gives the single-process addresses, and partitions differ by their site.
  const std::uint64_t key = ((ctx.dis_settings.site - 1u) & 0xFFu) * (std::uint64_t{1} << 20) +
                            ctx.traffic.entity_index(*flight);
  flight->transponder.mode_s_address =
      static_cast<std::uint32_t>((ctx.seed * 2654435761u + key * 40503u) & 0xFFFFFFu);
  return ctx.traffic.add(std::move(flight)).entity_number;
}

/// The DIS settings of a new flight: the simulation's, with the application of its entity ID.
dis::DisSettings dis_settings_for(const EntityIds::Id& id, const SimulationContext& ctx) {
  dis::DisSettings s = ctx.dis_settings;
  s.application = id.application;
  return s;
}

/// The refusal when every entity ID is taken.
Reply traffic_full(const Traffic& traffic) {
  const EntityIds& ids = traffic.entity_ids();
  return Reply::error(ErrorCode::rejected,
                      "every DIS entity ID is taken (" + std::to_string(ids.capacity()) +
                          " entities: applications " + std::to_string(ids.first_application()) +
                          "-" + std::to_string(ids.last_application()) + ")");
}

std::shared_ptr<const guidance::NavConfig> nav_for(const std::string& callsign,
                                                   SimulationContext& ctx) {
  const NavChoice& choice = ctx.airspace.nav_for(callsign);
  return ctx.traffic.nav_config(ctx.seed, choice.source, choice.fte, choice.ils_error);
}

/// The type of a new flight, or nullptr with `error` set: the callsign must be free and the
/// type known (both CRE forms).
const perf::AircraftType* new_flight_type(const std::string& callsign, const std::string& type,
                                          const Traffic& traffic, Reply& error) {
  if (traffic.find(callsign)) {
    error = Reply::error(ErrorCode::duplicate, callsign + " is already flying");
    return nullptr;
  }
  const perf::AircraftType* t = traffic.types().find(type);
  if (!t) error = Reply::error(ErrorCode::unknown_type, "no aircraft type '" + type + "'");
  return t;
}

}  // namespace

Reply create(const CreateAircraft& c, SimulationContext& ctx) {
  Traffic& traffic = ctx.traffic;
  const auto& env = ctx.airspace.env;
  Reply error;
  const perf::AircraftType* type = new_flight_type(c.callsign, c.type, traffic, error);
  if (!type) return error;
  const double mass = type->m_ref_kg;
  const double ceiling = perf::max_altitude_m(*type, mass, env.dT_K);
  if (c.alt_m > ceiling)
    return Reply::error(ErrorCode::rejected, fmt_alt(c.alt_m) + " is above the " + type->code +
                                                 " ceiling of " + fmt_alt(ceiling));
  if (auto why = speed_outside_envelope(*type, traffic.global(), c.speed, c.alt_m, mass, env.dT_K))
    return Reply::error(ErrorCode::rejected, *why);
  if (traffic.full()) return traffic_full(traffic);

  dynamics::AircraftState x;
  const auto cond = atmosphere::conditions(c.alt_m, env.dT_K);
  x.tas_mps = c.speed.is_mach() ? atmosphere::mach_to_tas(c.speed.value, cond)
                                : atmosphere::cas_to_tas(c.speed.value, cond);
  x.psi_rad = c.hdg_rad;
  x.position = {c.lat_rad, c.lon_rad, c.alt_m};
  x.mass_kg = mass;
  std::uint16_t entity = 0;
  try {
    const AircraftModel& model = traffic.model_for(*type);
    const EntityIds::Id id = traffic.next_entity_id();
    auto flight = std::make_unique<Flight>(c.callsign, model, x, env, dis_settings_for(id, ctx),
                                           id.number, ctx.dis.entity_type(*type),
                                           nav_for(c.callsign, ctx));
    // CRE's speed is where the aircraft starts; it then flies its schedule unless the scenario
    // keeps BlueSky's meaning (the speed held as if SPD gave it). scenario.h CreSpeed.
    if (ctx.airspace.cre_speed == CreSpeed::initial)
      flight->aircraft.command_speed_schedule();
    else if (c.speed.is_mach())
      flight->aircraft.command_speed_mach(c.speed.value);
    entity = add_flight(std::move(flight), ctx);
  } catch (const Error& e) {
    return Reply::error(ErrorCode::rejected, e.what());
  }
  return Reply::success(
      c.callsign + " created: " + type->code + " at " + fmt_alt(c.alt_m) + " " + fmt_speed(c.speed),
      {{"callsign", c.callsign}, {"type", type->code}, {"entity", entity}});
}

std::optional<CreateAircraft> resolved_create(const Command& cmd, const SimulationContext& ctx,
                                              Reply& error) {
  if (const auto* c = std::get_if<CreateAircraft>(&cmd)) return *c;
  const auto* c = std::get_if<CreateAtPoint>(&cmd);
  if (!c) {
    error = Reply::error(ErrorCode::bad_arg, "not a CRE at a position");
    return std::nullopt;
  }
  CreateAircraft out{c->callsign, c->type, 0.0, 0.0, c->hdg_rad.value_or(0.0), c->alt_m,
                     c->speed};
  // BlueSky's PosArg looks for an aircraft first, then the nav data.
  if (const Flight* f = ctx.traffic.find(c->point)) {
    out.lat_rad = f->aircraft.state().position.lat_rad;
    out.lon_rad = f->aircraft.state().position.lon_rad;
    return out;
  }
  const std::optional<nav::NamedPoint> p = ctx.airspace.navdb.point(c->point);
  if (!p) {
    error = Reply::error(ErrorCode::unknown_waypoint,
                         "no fix, navaid, airport, runway or aircraft '" + c->point + "'");
    return std::nullopt;
  }
  out.lat_rad = p->pos.lat_rad;
  out.lon_rad = p->pos.lon_rad;
  if (!c->hdg_rad && p->kind == nav::PointKind::runway_threshold) {
    const auto slash = c->point.find('/');
    if (const nav::Airport* a = ctx.airspace.navdb.airport(c->point.substr(0, slash)))
      if (const nav::Runway* r = a->runway(c->point.substr(slash + 1)))
        out.hdg_rad = r->true_course_rad;
  }
  return out;
}

Reply create_at_point(const CreateAtPoint& c, SimulationContext& ctx) {
  Reply error;
  const std::optional<CreateAircraft> at = resolved_create(Command{c}, ctx, error);
  return at ? create(*at, ctx) : error;
}

std::optional<FlyableCreate> nearest_flyable(const CreateAircraft& c,
                                             const SimulationContext& ctx) {
  const perf::AircraftType* type = ctx.traffic.types().find(c.type);
  if (!type) return std::nullopt;
  const double dT = ctx.airspace.env.dT_K;
  const double mass = type->m_ref_kg;
  FlyableCreate out{c, ""};
  const double ceiling = perf::max_altitude_m(*type, mass, dT);
  if (c.alt_m > ceiling) {
    out.create.alt_m = ceiling;
    out.why = fmt_alt(c.alt_m) + " is above the " + type->code + " ceiling of " +
              fmt_alt(ceiling) + ": created at the ceiling";
  }
  const SpeedTarget& s = c.speed;
  if (s.kind != SpeedTarget::Kind::schedule) {
    const double h = out.create.alt_m;
    const auto cond = atmosphere::conditions(h, dT);
    const double cas = s.is_mach() ? atmosphere::mach_to_cas(s.value, cond)
                       : s.kind == SpeedTarget::Kind::cas_mach
                           ? std::min(s.value, atmosphere::mach_to_cas(s.pair_mach, cond))
                           : s.value;
    const double vmin = control::min_selectable_speed_cas_mps(*type, ctx.traffic.global(), mass,
                                                              h, dT);
    const double vmax = perf::max_speed_cas_mps(*type, h, dT);
    // Just inside V_min,LD: a Mach converted back to CAS must not fall below it by rounding.
    const double held = std::clamp(cas, vmin * (1.0 + 1e-9), vmax);
    if (held != cas) {
      // The nearest speed inside, in the unit given: a Mach stays a Mach.
      out.create.speed = s.is_mach() ? SpeedTarget::mach(atmosphere::cas_to_mach(held, cond))
                                     : SpeedTarget::cas_mps(held);
      out.why += std::string(out.why.empty() ? "" : "; ") + fmt_speed(s) + " is " +
                 (cas < vmin ? "below V_min,LD " + fmt_kt(vmin) : "above V_MO/M_MO " + fmt_kt(vmax)) +
                 " CAS of the " + type->code + " at " + fmt_alt(h) + ": created at " +
                 fmt_speed(out.create.speed);
    }
  }
  if (out.why.empty()) return std::nullopt;
  return out;
}

Reply create_on_runway(const CreateOnRunway& c, SimulationContext& ctx) {
  Traffic& traffic = ctx.traffic;
  const auto& env = ctx.airspace.env;
  Reply error;
  const perf::AircraftType* type = new_flight_type(c.callsign, c.type, traffic, error);
  if (!type) return error;
  const auto slash = c.runway.find('/');
  if (slash == std::string::npos)
    return Reply::error(ErrorCode::unknown_waypoint,
                        c.runway + " is not AIRPORT/RWY (e.g. KJFK/22R)");
  const std::string airport = c.runway.substr(0, slash), rwy = c.runway.substr(slash + 1);
  const nav::Airport* a = ctx.airspace.navdb.airport(airport);
  if (!a) return Reply::error(ErrorCode::unknown_waypoint, "no airport " + airport + " in the nav data");
  const nav::Runway* r = a->runway(rwy);
  if (!r) {
    std::string known;
    for (const auto& k : a->runways) known += " " + k.id;
    return Reply::error(ErrorCode::unknown_waypoint,
                        airport + " has no runway " + rwy + " (runways:" + known + ")");
  }
  if (traffic.full()) return traffic_full(traffic);
  const RunwayPosition at{r->threshold.lat_rad, r->threshold.lon_rad, r->elev_m,
                          r->true_course_rad};
  const double mass = type->m_ref_kg;
  std::uint16_t entity = 0;
  try {
    const AircraftModel& model = traffic.model_for(*type);
    const EntityIds::Id id = traffic.next_entity_id();
    entity = add_flight(std::make_unique<Flight>(c.callsign, model, at, a->id + "/" + r->id, mass,
                                                 env, dis_settings_for(id, ctx), id.number,
                                                 ctx.dis.entity_type(*type),
                                                 nav_for(c.callsign, ctx)),
                        ctx);
  } catch (const Error& e) {
    return Reply::error(ErrorCode::rejected, e.what());
  }
  char b[160];
  std::snprintf(b, sizeof b, "%s created: %s on runway %s/%s at %.0f ft, course %03.0f, parked",
                c.callsign.c_str(), type->code.c_str(), a->id.c_str(), r->id.c_str(),
                m_to_ft(r->elev_m), rad_to_deg(r->true_course_rad));
  return Reply::success(b, {{"callsign", c.callsign},
                            {"type", type->code},
                            {"entity", entity},
                            {"runway", a->id + "/" + r->id}});
}

Reply takeoff(const TakeOff& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  Aircraft& ac = f->aircraft;
  if (ac.phase() != FlightPhase::parked)
    return Reply::error(ErrorCode::rejected,
                        c.callsign + " is not parked on a runway (phase " +
                            to_string(ac.phase()) +
                            "): TAKEOFF clears an aircraft created with CRE callsign type "
                            "AIRPORT/RWY");
  if (c.alt_m) {
    const auto& t = ac.model().type();
    const double ceiling = perf::max_altitude_m(t, ac.state().mass_kg, ctx.airspace.env.dT_K);
    if (*c.alt_m > ceiling)
      return Reply::error(ErrorCode::rejected, fmt_alt(*c.alt_m) + " is above the " + t.code +
                                                   " ceiling of " + fmt_alt(ceiling));
  }
  ac.command_takeoff(c.alt_m);  // a tgf::Error (altitude not above 400 ft AGL) is REJECTED
  const std::string climb =
      c.alt_m ? "climb to " + fmt_alt(*c.alt_m)
              : "climb to the altitude cleared before (ALT), else " +
                    fmt_alt(ac.runway_elevation_m() + control::terminal::kDefaultClearedHeight_m);
  char b[240];
  std::snprintf(b, sizeof b, "%s cleared for take-off%s%s, %s, V_R %.0f kt", c.callsign.c_str(),
                f->runway.empty() ? "" : " runway ", f->runway.c_str(), climb.c_str(),
                mps_to_kt(ac.rotation_speed_cas_mps()));
  return Reply::success(b);
}

Reply remove(const DeleteAircraft& c, SimulationContext& ctx) {
  Reply error;
  Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  retire(ctx, *f);
  ctx.traffic.remove(c.callsign);
  return Reply::success(c.callsign + " deleted");
}

Reply position(const QueryPosition& c, SimulationContext& ctx) {
  Reply error;
  const Flight* f = find_flight(ctx, c.callsign, error);
  if (!f) return error;
  const auto& ac = f->aircraft;
  const auto& x = ac.state();
  const auto& r = ac.last_step();
  const auto d = dynamics::derive(ac.model().type(), ctx.airspace.env, ac.last_controls(), x);
  char b[400];
  std::snprintf(
      b, sizeof b,
      "%s %s lat %.6f lon %.6f alt %.0f ft cas %.1f kt tas %.1f kt M%.3f hdg %.1f trk %.1f "
      "gs %.1f kt vs %.0f fpm bank %.1f sel_alt %.0f ft squawk %04o region %s phase %s "
      "config %s gear %s",
      f->callsign.c_str(), ac.model().type().code.c_str(), rad_to_deg(x.position.lat_rad),
      rad_to_deg(x.position.lon_rad), m_to_ft(x.position.h_m), mps_to_kt(d.cas_mps),
      mps_to_kt(x.tas_mps), d.mach, rad_to_deg(x.psi_rad), rad_to_deg(d.track_rad),
      mps_to_kt(d.ground_speed_mps), mps_to_fpm(d.vertical_speed_mps), rad_to_deg(x.phi_rad),
      m_to_ft(ac.targets().h_m), f->transponder.mode3a, control::region_name(r.region),
      to_string(ac.phase()), perf::bada_code(r.config), r.gear_down ? "down" : "up");
  const auto g = f->guidance.manager().status();
  std::string text = b;
  text += std::string(" nav ") + guidance::to_string(g.mode);
  if (g.leg >= 0) {
    char n[96];
    std::snprintf(n, sizeof n, " to %.*s xtk %.2f nm dtg %.1f nm",
                  static_cast<int>(g.fix_id.size()), g.fix_id.data(), m_to_nm(g.cross_track_m),
                  m_to_nm(g.to_go_m));
    text += n;
  }
  if (g.intercept_warning) text += " (vector will not intercept)";
  // Which north the headings of commands are from here (HDG, HOLD, route courses).
  const double var = ctx.airspace.variation_rad({x.position.lat_rad, x.position.lon_rad});
  if (var != 0.0) {
    char n[96];
    std::snprintf(n, sizeof n, " headings magnetic var %.1f mag_hdg %.1f",
                  rad_to_deg(var), rad_to_deg(nav::true_to_magnetic_rad(x.psi_rad, var)));
    text += n;
  } else {
    text += " headings true";
  }
  nlohmann::json hold_json = nullptr;
  if (g.mode == guidance::GuidanceMode::hold) {  // seed 8.3.3: entry, leg, laps
    const auto& h = f->guidance.manager().holding();
    const guidance::HoldState hs = h.state();
    char n[240];
    const double spd = f->guidance.holding_speed_cas_mps();
    std::snprintf(n, sizeof n,
                  " hold %s entry %s leg %s laps %d inbound %03.0f %s last_inbound %.0f s%s",
                  h.spec().fix.id.c_str(), guidance::to_string(hs.entry),
                  guidance::to_string(hs.phase), hs.laps,
                  std::isfinite(hs.inbound_course_rad)
                      ? rad_to_deg(nav::true_to_magnetic_rad(hs.inbound_course_rad, var))
                      : 0.0,
                  hs.turn < 0 ? "L" : "R", hs.last_inbound_s,
                  spd > 0 ? (" holding_speed " + fmt_kt(spd)).c_str() : "");
    text += n;
    hold_json = {{"fix", h.spec().fix.id},
                 {"entry", guidance::to_string(hs.entry)},
                 {"leg", guidance::to_string(hs.phase)},
                 {"laps", hs.laps},
                 {"inbound_course_deg",  // in the reference of the headings (above)
                  std::isfinite(hs.inbound_course_rad)
                      ? nlohmann::json(
                            rad_to_deg(nav::true_to_magnetic_rad(hs.inbound_course_rad, var)))
                      : nlohmann::json(nullptr)},
                 {"turn", hs.turn < 0 ? "L" : "R"},
                 {"leg_time_s", hs.leg_time_s},
                 {"leg_distance_nm", m_to_nm(hs.leg_distance_m)},
                 {"last_inbound_s", hs.last_inbound_s},
                 {"last_outbound_s", hs.last_outbound_s},
                 {"holding_speed_kt", spd > 0 ? nlohmann::json(mps_to_kt(spd))
                                              : nlohmann::json(nullptr)}};
  }
  if (f->guidance.on_localizer()) text += " on localizer " + f->guidance.localizer()->key;
  text += vertical_status_text(*f);
  nlohmann::json j = {{"callsign", f->callsign},
                      {"type", ac.model().type().code},
                      {"lat_deg", rad_to_deg(x.position.lat_rad)},
                      {"lon_deg", rad_to_deg(x.position.lon_rad)},
                      {"alt_ft", m_to_ft(x.position.h_m)},
                      {"cas_kt", mps_to_kt(d.cas_mps)},
                      {"tas_kt", mps_to_kt(x.tas_mps)},
                      {"mach", d.mach},
                      {"heading_deg", rad_to_deg(x.psi_rad)},
                      {"track_deg", rad_to_deg(d.track_rad)},
                      {"gs_kt", mps_to_kt(d.ground_speed_mps)},
                      {"vs_fpm", mps_to_fpm(d.vertical_speed_mps)},
                      {"bank_deg", rad_to_deg(x.phi_rad)},
                      {"selected_alt_ft", m_to_ft(ac.targets().h_m)},
                      {"squawk", f->transponder.mode3a},
                      {"region", control::region_name(r.region)},
                      {"phase", to_string(ac.phase())},
                      {"config", perf::bada_code(r.config)},
                      {"gear", r.gear_down ? "down" : "up"},
                      {"on_ground", ac.on_ground()},
                      {"runway", f->runway},
                      {"nav_mode", guidance::to_string(g.mode)},
                      {"active_fix", std::string(g.fix_id)},
                      {"cross_track_nm", m_to_nm(g.cross_track_m)},
                      {"to_go_nm", m_to_nm(g.to_go_m)},
                      {"intercept_warning", g.intercept_warning},
                      {"on_localizer", f->guidance.on_localizer()},
                      {"hold", std::move(hold_json)},
                      {"heading_reference", var != 0.0 ? "magnetic" : "true"},
                      {"magnetic_variation_deg", rad_to_deg(var)},
                      {"magnetic_heading_deg",
                       rad_to_deg(nav::true_to_magnetic_rad(x.psi_rad, var))}};
  j.update(vertical_status_json(*f));
  return Reply::success(text, std::move(j));
}

Reply list(const ListAircraft&, SimulationContext& ctx) {
  std::string text = std::to_string(ctx.traffic.size()) + " aircraft";
  nlohmann::json arr = nlohmann::json::array();
  for (const auto& f : ctx.traffic.flights()) {
    text += " " + f->callsign;
    arr.push_back({{"callsign", f->callsign}, {"type", f->aircraft.model().type().code}});
  }
  return Reply::success(text, {{"aircraft", std::move(arr)}});
}

}  // namespace tgf::server::commands

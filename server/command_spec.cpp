#include "server/command_spec.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <optional>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "server/commands/area_commands.h"
#include "server/commands/autopilot_commands.h"
#include "server/commands/conditional_commands.h"
#include "server/commands/fms_commands.h"
#include "server/commands/reset_command.h"
#include "server/commands/route_commands.h"
#include "server/commands/session_commands.h"
#include "server/commands/sim_control_commands.h"
#include "server/commands/traffic_commands.h"

namespace tgf::server {

namespace {

// --- declaring an entry ----------------------------------------------------------------------

template <class T, class... Ts>
consteval std::size_t index_in(const std::variant<Ts...>*) {
  constexpr bool same[] = {std::is_same_v<T, Ts>...};
  for (std::size_t i = 0; i < sizeof...(Ts); ++i)
    if (same[i]) return i;
  throw "not a Command alternative";
}
template <class T>
constexpr std::size_t kAlternative = index_in<T>(static_cast<const Command*>(nullptr));

template <class M>
struct MemberOf;
template <class C, class M>
struct MemberOf<M C::*> {
  using Struct = C;
  using Type = M;
};

// What a member stores per argument: itself, or the value of an optional, or one element of
// a vector (a repeating argument).
template <class M>
struct Stored {
  using Type = M;
  static constexpr bool many = false;
};
template <class M>
struct Stored<std::optional<M>> {
  using Type = M;
  static constexpr bool many = false;
};
template <class M>
struct Stored<std::vector<M>> {
  using Type = M;
  static constexpr bool many = true;
};

/// True when the parser of `type` yields a V (argument.h).
template <class V>
consteval bool yields(ArgType type) {
  switch (type) {
    case ArgType::callsign:
    case ArgType::aircraft_type:
    case ArgType::waypoint:
    case ArgType::verb:
    case ArgType::token:
    case ArgType::route_token:
      return std::is_same_v<V, std::string>;
    case ArgType::latitude:
    case ArgType::longitude:
    case ArgType::heading:
    case ArgType::altitude:
    case ArgType::wind_altitude:  // or '*': AllAltitudes, stored as an empty optional
    case ArgType::vertical_speed:
    case ArgType::climb_rate:
    case ArgType::wind_direction:
    case ArgType::wind_speed:
    case ArgType::rate:
    case ArgType::distance:
      return std::is_same_v<V, double>;
    case ArgType::speed:
    case ArgType::speed_command:
      return std::is_same_v<V, SpeedTarget>;
    case ArgType::alt_restriction:
      return std::is_same_v<V, AltitudeRestrictionArg>;
    case ArgType::turn:
      return std::is_same_v<V, TurnDirection>;
    case ArgType::squawk:
      return std::is_same_v<V, std::uint16_t>;
    case ArgType::format:
      return std::is_same_v<V, ReplyFormat>;
    case ArgType::on_off:
      return std::is_same_v<V, Switch>;
  }
  return false;
}

template <class T>
void store(T& member, const ArgValue& v) {
  if (const auto* p = std::get_if<T>(&v)) member = *p;  // monostate: keep the default
}
template <class T>
void store(std::optional<T>& member, const ArgValue& v) {
  if (const auto* p = std::get_if<T>(&v))
    member = *p;
  else
    member.reset();  // omitted, or '*' for a wind altitude
}
template <class T>
void store(std::vector<T>& member, const ArgValue& v) {
  if (const auto* p = std::get_if<T>(&v)) member.push_back(*p);
}

template <auto Member>
void assign_member(Command& c, const ArgValue& v) {
  using S = typename MemberOf<decltype(Member)>::Struct;
  store(std::get<S>(c).*Member, v);
}

template <class T>
void load(const T& member, std::vector<ArgValue>& out) {
  out.emplace_back(std::in_place_type<T>, member);
}
template <class T>
void load(const std::optional<T>& member, std::vector<ArgValue>& out) {
  if (member)
    out.emplace_back(std::in_place_type<T>, *member);
  else
    out.emplace_back(std::monostate{});
}
template <class T>
void load(const std::vector<T>& member, std::vector<ArgValue>& out) {
  for (const T& x : member) out.emplace_back(std::in_place_type<T>, x);
}

template <auto Member>
void extract_member(const Command& c, std::vector<ArgValue>& out) {
  using S = typename MemberOf<decltype(Member)>::Struct;
  load(std::get<S>(c).*Member, out);
}

enum ArgFlag : unsigned { kRequired = 0, kOptional = 1, kRepeats = 2 };

/// One argument, filling `Member` of the verb's struct. The argument type must yield what the
/// member stores, and only a vector member repeats: checked when the table is compiled.
template <auto Member>
consteval ArgSpec arg(std::string_view name, ArgType type, unsigned flags = kRequired) {
  using M = typename MemberOf<decltype(Member)>::Type;
  if (!yields<typename Stored<M>::Type>(type)) throw "argument type does not fit its member";
  const bool repeats = (flags & kRepeats) != 0;
  if (repeats != Stored<M>::many) throw "only a vector member takes a repeating argument";
  return {.name = name,
          .type = type,
          .optional = (flags & kOptional) != 0,
          .repeats = repeats,
          .assign = &assign_member<Member>,
          .extract = &extract_member<Member>};
}

template <class F>
struct HandlerOf;
template <class C, class Context>
struct HandlerOf<Reply (*)(const C&, Context&)> {
  using Struct = C;
  using Ctx = Context;
};

/// The entry of the verb that `Handler` answers: its struct, and its scope from the context.
template <auto Handler>
consteval CommandSpec declare(CommandSpec spec) {
  using H = HandlerOf<decltype(Handler)>;
  using C = typename H::Struct;
  spec.alternative = kAlternative<C>;
  spec.make = [] { return Command{C{}}; };
  if constexpr (std::is_same_v<typename H::Ctx, SimulationContext>) {
    spec.scope = Scope::simulation;
    spec.simulation = [](const Command& c, SimulationContext& ctx) {
      try {
        return Handler(std::get<C>(c), ctx);
      } catch (const Error& e) {  // a model check that refused the command before any change
        return Reply::error(ErrorCode::rejected, e.what());
      }
    };
  } else {
    static_assert(std::is_same_v<typename H::Ctx, SessionContext>, "unknown handler context");
    spec.scope = Scope::session;
    spec.session = [](const Command& c, SessionContext& ctx) {
      return Handler(std::get<C>(c), ctx);
    };
  }
  for (std::size_t i = 0; i < spec.args.size(); ++i) {
    if (spec.args[i].repeats && i + 1 != spec.args.size()) throw "only the last argument repeats";
    if (!spec.args[i].optional && i > 0 && spec.args[i - 1].optional)
      throw "optional arguments must be trailing";
  }
  return spec;
}

using A = ArgType;

// --- the table -------------------------------------------------------------------------------

// clang-format off
constexpr std::array kTable = {
  // --- traffic -------------------------------------------------------------------------------
  declare<&commands::create>({
    .verb = "CRE", .aliases = {"CREATE"}, .group = "Traffic",
    .args = {arg<&CreateAircraft::callsign>("callsign", A::callsign),
             arg<&CreateAircraft::type>("type", A::aircraft_type),
             arg<&CreateAircraft::lat_rad>("lat", A::latitude),
             arg<&CreateAircraft::lon_rad>("lon", A::longitude),
             arg<&CreateAircraft::hdg_rad>("hdg", A::heading),
             arg<&CreateAircraft::alt_m>("alt", A::altitude),
             arg<&CreateAircraft::speed>("spd", A::speed)},
    .help = "Create an aircraft at a position, flying a heading (deg true) at an altitude (ft or "
            "FLnnn) and speed (kt CAS or Mach M0.78). The speed is where it starts: it then "
            "flies its type's schedule until a SPD (scenario key cre_speed: selected keeps it "
            "as the selected speed, as BlueSky and .scn files do). Refused if the callsign "
            "exists, the type is unknown or the altitude or speed is outside the type's "
            "envelope.",
    .example = "CRE KLM123 A320 52.3 4.76 90 FL240 280"}),
  // The second form of CRE (told apart by its argument count, find_command_form).
  declare<&commands::create_on_runway>({
    .verb = "CRE", .aliases = {"CREATE"}, .group = "Traffic",
    .args = {arg<&CreateOnRunway::callsign>("callsign", A::callsign),
             arg<&CreateOnRunway::type>("type", A::aircraft_type),
             arg<&CreateOnRunway::runway>("airport/rwy", A::waypoint)},
    .help = "Create an aircraft parked at the threshold of a runway of the nav data, on the "
            "runway course at the runway elevation, in the take-off configuration with the gear "
            "down, ready for TAKEOFF. Refused if the airport or runway is unknown.",
    .example = "CRE DAL12 B738 KJFK/22R"}),
  // The third form of CRE: at a named point (BlueSky's CRE at a fix, airport or runway).
  declare<&commands::create_at_point>({
    .verb = "CRE", .aliases = {"CREATE"}, .group = "Traffic",
    .args = {arg<&CreateAtPoint::callsign>("callsign", A::callsign),
             arg<&CreateAtPoint::type>("type", A::aircraft_type),
             arg<&CreateAtPoint::point>("point", A::waypoint),
             arg<&CreateAtPoint::alt_m>("alt", A::altitude),
             arg<&CreateAtPoint::speed>("spd", A::speed),
             arg<&CreateAtPoint::hdg_rad>("hdg", A::heading, kOptional)},
    .help = "Create an aircraft over a named point (a fix, navaid, airport reference point, "
            "AIRPORT/RWY threshold, or another aircraft's position), flying a heading (deg true; "
            "left out: the runway's course at a runway threshold, else 0, as BlueSky) at an "
            "altitude and speed; otherwise as the first form.",
    .example = "CRE KLM124 A320 KJFK/22R 2000 160"}),
  declare<&commands::takeoff>({
    .verb = "TAKEOFF", .aliases = {"CTO"}, .group = "Traffic",
    .args = {arg<&TakeOff::callsign>("callsign", A::callsign),
             arg<&TakeOff::alt_m>("alt", A::altitude, kOptional)},
    .help = "Take-off clearance of an aircraft parked on a runway: ground roll, rotation, "
            "initial climb on the runway course to 400 ft, then the climb to the cleared "
            "altitude (default 6000 ft above the runway) with the flaps retracting. A route or "
            "heading given before is flown from 400 ft. Refused for an aircraft not parked on a "
            "runway.",
    .example = "TAKEOFF DAL12 FL100"}),
  declare<&commands::remove>({
    .verb = "DEL", .aliases = {"DELETE"}, .group = "Traffic",
    .args = {arg<&DeleteAircraft::callsign>("callsign", A::callsign)},
    .help = "Delete an aircraft; receivers get a final Entity State PDU marked deactivated.",
    .example = "DEL KLM123"}),
  declare<&commands::position>({
    .verb = "POS", .group = "Traffic",
    .args = {arg<&QueryPosition::callsign>("callsign", A::callsign)},
    .help = "Report an aircraft's position, altitude, speeds, heading and active modes; on a "
            "route with crossing restrictions also the vertical guidance: its phase (climb, "
            "level to TOD, descent path, level), the restriction ahead and its distance, the "
            "top of descent, and a restriction it will miss and by how much.",
    .example = "POS KLM123"}),
  declare<&commands::list>({
    .verb = "LIST", .group = "Traffic",
    .help = "List the callsigns of every aircraft.",
    .example = "LIST"}),
  declare<&commands::set_area_box>({
    .verb = "AREA", .group = "Traffic",
    .args = {arg<&SetAreaBox::lat1_rad>("lat1", A::latitude),
             arg<&SetAreaBox::lon1_rad>("lon1", A::longitude),
             arg<&SetAreaBox::lat2_rad>("lat2", A::latitude),
             arg<&SetAreaBox::lon2_rad>("lon2", A::longitude),
             arg<&SetAreaBox::top_m>("top", A::altitude, kOptional),
             arg<&SetAreaBox::bottom_m>("bottom", A::altitude, kOptional)},
    .help = "Deletion area (BlueSky's AREA): a box between two corners, optionally between a "
            "bottom and a top altitude. An aircraft that was inside at one check (once a "
            "simulated second) and is outside at the next is deleted as DEL deletes it; one "
            "outside when the area is set is left alone. Replaces the previous area.",
    .example = "AREA 52 4 53 6 FL300"}),
  // The second and third forms of AREA (told apart by their argument counts).
  declare<&commands::set_area_circle>({
    .verb = "AREA", .group = "Traffic",
    .args = {arg<&SetAreaCircle::lat_rad>("lat", A::latitude),
             arg<&SetAreaCircle::lon_rad>("lon", A::longitude),
             arg<&SetAreaCircle::radius_m>("radius_nm", A::distance)},
    .help = "Deletion area as a circle (BlueSky's CIRCLE shape made the AREA); otherwise as the "
            "box.",
    .example = "AREA 52.3 4.76 50"}),
  declare<&commands::switch_area>({
    .verb = "AREA", .group = "Traffic",
    .args = {arg<&SwitchArea::state>("ON|OFF", A::on_off)},
    .help = "Deletion area off, or on again (the last one given).",
    .example = "AREA OFF"}),
  // --- autopilot -----------------------------------------------------------------------------
  declare<&commands::heading>({
    .verb = "HDG", .aliases = {"HEADING", "TURN"}, .group = "Autopilot",
    .args = {arg<&SetHeading::callsign>("callsign", A::callsign),
             arg<&SetHeading::hdg_rad>("hdg", A::heading),
             arg<&SetHeading::turn>("L|R", A::turn, kOptional)},
    .help = "Fly a heading (deg, 0-360; magnetic where the nav data give a variation, unless "
            "the scenario says headings: true; POS says which), turning the shorter way or the "
            "way given; leaves route guidance. On an ILS clearance (before or after the glide "
            "slope) it is a vector-off: the approach is cancelled, the aircraft levels at its "
            "altitude (at least 400 ft above the runway) and holds its speed. Refused on the "
            "landing roll.",
    .example = "HDG KLM123 270 L"}),
  declare<&commands::altitude>({
    .verb = "ALT", .aliases = {"ALTITUDE"}, .group = "Autopilot",
    .args = {arg<&SetAltitude::callsign>("callsign", A::callsign),
             arg<&SetAltitude::alt_m>("alt", A::altitude),
             arg<&SetAltitude::rate_mps>("vs_fpm", A::climb_rate, kOptional)},
    .help = "Climb or descend to an altitude (ft or FLnnn), optionally at a rate (ft/min; the "
            "sign follows the direction). Refused above the type's ceiling.",
    .example = "ALT KLM123 FL240 1500"}),
  declare<&commands::speed>({
    .verb = "SPD", .aliases = {"SPEED"}, .group = "Autopilot",
    .args = {arg<&SetSpeed::callsign>("callsign", A::callsign),
             arg<&SetSpeed::speed>("spd", A::speed_command)},
    .help = "Fly a speed: kt CAS (250), Mach (M0.78), a CAS/Mach pair (280/M.78: the CAS below "
            "the crossover altitude, the Mach above) or SCHED (the type's BADA climb, cruise and "
            "descent schedule, with the 250 kt below 10,000 ft rule). Refused outside the "
            "type's envelope.",
    .example = "SPD KLM123 M0.78"}),
  declare<&commands::vertical_speed>({
    .verb = "VS", .aliases = {"VSPD"}, .group = "Autopilot",
    .args = {arg<&SetVerticalSpeed::callsign>("callsign", A::callsign),
             arg<&SetVerticalSpeed::vs_mps>("vs_fpm", A::vertical_speed)},
    .help = "Fly a vertical speed (ft/min, negative down; 0 levels off).",
    .example = "VS KLM123 -1500"}),
  declare<&commands::squawk>({
    .verb = "SQUAWK", .aliases = {"SQ", "SSR"}, .group = "Autopilot",
    .args = {arg<&SetSquawk::callsign>("callsign", A::callsign),
             arg<&SetSquawk::code>("code", A::squawk)},
    .help = "Set the transponder's Mode 3/A code (four digits 0-7).",
    .example = "SQUAWK KLM123 7421"}),
  declare<&commands::ident>({
    .verb = "IDENT", .aliases = {"SQUAWKID"}, .group = "Autopilot",
    .args = {arg<&Ident::callsign>("callsign", A::callsign)},
    .help = "Press the transponder's IDENT button (special position identification).",
    .example = "IDENT KLM123"}),
  // --- route ---------------------------------------------------------------------------------
  declare<&commands::define_waypoint>({
    .verb = "DEFWPT", .group = "Route",
    .args = {arg<&DefineWaypoint::name>("name", A::waypoint),
             arg<&DefineWaypoint::lat_rad>("lat", A::latitude),
             arg<&DefineWaypoint::lon_rad>("lon", A::longitude)},
    .help = "Define (or move) a named waypoint. At most --max-user-waypoints (10000 by "
            "default) are defined; a new one past it is REJECTED, moving one is always allowed.",
    .example = "DEFWPT SPY 52.54 4.85"}),
  declare<&commands::add_waypoint>({
    .verb = "ADDWPT", .group = "Route",
    .args = {arg<&AddWaypoint::callsign>("callsign", A::callsign),
             arg<&AddWaypoint::waypoint>("wpt", A::waypoint),
             arg<&AddWaypoint::alt>("alt", A::alt_restriction, kOptional),
             arg<&AddWaypoint::speed>("spd", A::speed, kOptional)},
    .help = "Append a waypoint to the route, with an optional crossing restriction that is "
            "flown: altitude at (5000, FL100), at or above (A5000, 5000+), at or below (B5000, "
            "5000-) or a window (FL100/FL140), speed kt CAS (210) or Mach (M.78). Leave the "
            "altitude empty to give only a speed: ADDWPT KLM123 SPY,,250.",
    .example = "ADDWPT KLM123 SPY FL100 250"}),
  declare<&commands::assign_route>({
    .verb = "ROUTE", .aliases = {"RTE"}, .group = "Route",
    .args = {arg<&AssignRoute::callsign>("callsign", A::callsign),
             arg<&AssignRoute::waypoints>("wpt", A::route_token, kRepeats)},
    .help = "Replace the route with these waypoints, in order, and capture it (automatic "
            "capture; one waypoint: direct to it). A waypoint may be a fix-radial-distance "
            "(JFK090020) and take leg options after ':' (route_text.h): FO fly-over, IF "
            "initial-fix capture (first only), DF, CFddd course to fix, RFL@ctr / RFR@ctr radius "
            "to fix round a centre fix, HM[=crs;L|R;leg] hold to manual termination (';' "
            "between its fields: a comma separates arguments), and its crossing restriction "
            "after '/', flown as ADDWPT's: DPK:FO CCC:RFR@CTR VVV:HM=270;L;1.5 "
            "JFK090020/A5000/210 CCC/FL100/FL140/M.78.",
    .example = "ROUTE KLM123 SPY EEL TOPPA"}),
  declare<&commands::direct_to>({
    .verb = "DIRECT", .aliases = {"DCT", "DIRTO"}, .group = "Route",
    .args = {arg<&DirectTo::callsign>("callsign", A::callsign),
             arg<&DirectTo::waypoint>("wpt", A::waypoint)},
    .help = "Direct route capture: fly direct to a waypoint of the route, skipping those before "
            "it, then follow the route.",
    .example = "DIRECT KLM123 EEL"}),
  declare<&commands::cross_fix>({
    .verb = "CROSS", .group = "Route",
    .args = {arg<&CrossFix::callsign>("callsign", A::callsign),
             arg<&CrossFix::fix>("fix", A::waypoint),
             arg<&CrossFix::alt>("alt", A::alt_restriction),
             arg<&CrossFix::speed>("spd", A::speed, kOptional)},
    .help = "Cross a fix of the route ahead at an altitude (the forms of ADDWPT: 5000, A5000, "
            "B5000, FL100/FL140) and optionally a speed (kt CAS or Mach); replaces that fix's "
            "restriction. Flown from the top of descent on the seed's path (10.3).",
    .example = "CROSS KLM123 EEL A5000 250"}),
  declare<&commands::capture_route>({
    .verb = "CAPTURE", .group = "Route",
    .args = {arg<&CaptureRoute::callsign>("callsign", A::callsign)},
    .help = "Automatic route capture: guidance chooses the segment to join and steers onto it.",
    .example = "CAPTURE KLM123"}),
  declare<&commands::intercept_route>({
    .verb = "INTERCEPT", .group = "Route",
    .args = {arg<&InterceptRoute::callsign>("callsign", A::callsign)},
    .help = "Heading-intercept (vectored) route capture: keep the present heading until the "
            "route is intercepted, then follow it.",
    .example = "INTERCEPT KLM123"}),
  declare<&commands::fly_ils>({
    .verb = "ILS", .aliases = {"APP"}, .group = "Route",
    .args = {arg<&FlyIls::callsign>("callsign", A::callsign),
             arg<&FlyIls::runway>("airport/rwy", A::waypoint)},
    .help = "Cleared for the ILS approach and landing on a runway of the nav data: keep the "
            "present heading (the intercept vector, typically 30 deg), capture the localizer, "
            "then the glide slope, slow down with flaps and gear, flare, land and roll out; the "
            "aircraft is removed at the end of its landing roll, as DEL does. On a vector this "
            "replaces the route. An aircraft following a route keeps it: the localizer becomes "
            "its last leg (from the route's last fix to the threshold), the route's legs and "
            "crossing restrictions are flown to the final, and the distance to go of the "
            "energy management is measured along them (seed 10.7); HDG ends the route (and the "
            "clearance). Refused for a runway without an ILS (nav data ils: false). A ROUTE "
            "ending at an AIRPORT/RWY threshold flies its localizer at the end. Until the glide "
            "slope the "
            "aircraft prepares for the approach (seed 10.2): it slows on the approach speed "
            "schedule (a slower SPD stands) and, cleared above the glide slope's altitude 10 nm "
            "out, descends to the slope's altitude 3 nm outside the outer marker by then, with "
            "speed brakes, flaps and gear as its energy needs, to meet the slope from below. On "
            "the slope the speed brakes come out while it is more than 300 ft above it or its "
            "energy to the threshold needs them (seed 10.1.3), never below 1,000 ft.",
    .example = "ILS KLM123 KJFK/04L"}),
  declare<&commands::go_around>({
    .verb = "GOAROUND", .group = "Route",
    .args = {arg<&GoAround::callsign>("callsign", A::callsign),
             arg<&GoAround::alt_m>("alt", A::altitude, kOptional)},
    .help = "Missed approach of an aircraft cleared for the ILS: go-around thrust, gear and "
            "flaps up by the schedule, climb on the runway course to the missed-approach "
            "altitude (default 3,000 ft above the runway). An ALT command on the glide slope "
            "does the same to its altitude.",
    .example = "GOAROUND KLM123"}),
  declare<&commands::hold_at>({
    .verb = "HOLD", .group = "Route",
    .args = {arg<&HoldAtFix::callsign>("callsign", A::callsign),
             arg<&HoldAtFix::fix>("fix", A::waypoint),
             arg<&HoldAtFix::inbound_rad>("inbound_course", A::heading, kOptional),
             arg<&HoldAtFix::turn>("L|R", A::turn, kOptional),
             arg<&HoldAtFix::leg>("leg", A::token, kOptional)},
    .help = "Hold at a fix or a fix-radial-distance (JFK090020): fly to it, enter (direct, "
            "parallel or teardrop, from the heading on arrival) and fly the racetrack until DCT, "
            "ROUTE, HDG or a new HOLD. Inbound course in deg (default: the bearing to the fix "
            "now), L or R turns (default R), leg in minutes (1.5) or nm (5NM; default 1 min at "
            "or below 14,000 ft, 1.5 min above). The aircraft slows to the ICAO holding speed "
            "(230 kt to 14,000 ft, 240 kt to 20,000 ft, 265 kt above, M0.83 above FL340) unless "
            "a SPD follows the HOLD. Omit an optional argument with an empty one: HOLD KLM123 "
            "SPY,,L. HOLD without arguments is refused here (PAUSE freezes the simulation); in a "
            ".scn file a bare HOLD is BlueSky's pause.",
    .example = "HOLD KLM123 SPY 270 L 1.5"}),
  // --- flight management: BlueSky's FMS verbs (fms_commands.h, docs/bluesky.md) --------------
  declare<&commands::set_destination>({
    .verb = "DEST", .group = "Route",
    .args = {arg<&SetDestination::callsign>("callsign", A::callsign),
             arg<&SetDestination::destination>("airport|airport/rwy|wpt", A::waypoint)},
    .help = "Destination (BlueSky's DEST). An airport of the nav data: the route is extended by "
            "a final approach fix 10 nm out on the extended centre line of one of its ILS "
            "runways (the one with the most headwind; in calm air the one most in line with the "
            "arrival), crossed at the glide-slope altitude, and the threshold on the localizer; "
            "30 nm along the route from the threshold (or on the localizer leg, if later) the "
            "aircraft is cleared for the ILS as ILS clears a flight on a route, lands and leaves "
            "the traffic at the end of its roll. AIRPORT/RWY names the runway. A waypoint (or an "
            "airport without an ILS runway) is appended to the route. When it is the route's "
            "only waypoint it is flown to at once (LNAV and VNAV on); a flight on its route goes "
            "on to the fix it flew to.",
    .example = "DEST KLM123 TOPPA"}),
  declare<&commands::set_origin>({
    .verb = "ORIG", .group = "Route",
    .args = {arg<&SetOrigin::callsign>("callsign", A::callsign),
             arg<&SetOrigin::origin>("airport|wpt", A::waypoint)},
    .help = "Origin airport or waypoint (BlueSky's ORIG): recorded and reported by POS; the "
            "route and the flight are unchanged.",
    .example = "ORIG KLM123 SPY"}),
  declare<&commands::set_lnav>({
    .verb = "LNAV", .group = "Route",
    .args = {arg<&SetLnav::callsign>("callsign", A::callsign),
             arg<&SetLnav::state>("ON|OFF", A::on_off, kOptional)},
    .help = "Lateral navigation on the route (BlueSky's LNAV). ON: capture the route (CAPTURE; "
            "DIRECT to a one-waypoint route); refused without a route ahead. OFF: hold the "
            "present heading (the route is kept). Without a switch: report it.",
    .example = "LNAV KLM123 ON"}),
  declare<&commands::set_vnav>({
    .verb = "VNAV", .group = "Route",
    .args = {arg<&SetVnav::callsign>("callsign", A::callsign),
             arg<&SetVnav::state>("ON|OFF", A::on_off, kOptional)},
    .help = "Vertical navigation (BlueSky's VNAV). ON: fly the route's crossing altitudes and "
            "speeds again (refused unless LNAV is on with a route). OFF: as after ALT and SPD, "
            "they are not flown; the aircraft keeps its selected altitude and speed. Without a "
            "switch: report it.",
    .example = "VNAV KLM123 OFF"}),
  declare<&commands::at_altitude>({
    .verb = "ATALT", .group = "Route",
    .args = {arg<&AtAltitude::callsign>("callsign", A::callsign),
             arg<&AtAltitude::alt_m>("alt", A::altitude),
             arg<&AtAltitude::command>("command", A::token, kRepeats)},
    .help = "Conditional command (BlueSky's ATALT): run the command once when the aircraft's "
            "altitude reaches (crosses) alt. The command is checked now; BlueSky's "
            "aircraft-first order is read (KLM123 SPD 250). Dropped when the aircraft is.",
    .example = "ATALT KLM123 FL200 SPD KLM123 250"}),
  declare<&commands::at_speed>({
    .verb = "ATSPD", .group = "Route",
    .args = {arg<&AtSpeed::callsign>("callsign", A::callsign),
             arg<&AtSpeed::speed>("spd", A::speed),
             arg<&AtSpeed::command>("command", A::token, kRepeats)},
    .help = "Conditional command (BlueSky's ATSPD): run the command once when the aircraft's "
            "CAS (or Mach, for a Mach) reaches spd.",
    .example = "ATSPD KLM123 250 ALT KLM123 FL100"}),
  declare<&commands::at_distance>({
    .verb = "ATDIST", .group = "Route",
    .args = {arg<&AtDistance::callsign>("callsign", A::callsign),
             arg<&AtDistance::lat_rad>("lat", A::latitude),
             arg<&AtDistance::lon_rad>("lon", A::longitude),
             arg<&AtDistance::dist_m>("dist_nm", A::distance),
             arg<&AtDistance::command>("command", A::token, kRepeats)},
    .help = "Conditional command (BlueSky's ATDIST): run the command once when the aircraft's "
            "distance to the point crosses dist_nm (BlueSky takes a position name too; tgf a "
            "lat lon).",
    .example = "ATDIST KLM123 52.3 4.76 10 SPD KLM123 220"}),
  declare<&commands::at_waypoint>({
    .verb = "ATWPT", .group = "Route",
    .args = {arg<&AtWaypoint::callsign>("callsign", A::callsign),
             arg<&AtWaypoint::waypoint>("wpt", A::waypoint),
             arg<&AtWaypoint::command>("command", A::token, kRepeats)},
    .help = "Conditional command (BlueSky's AT acid wpt DO/STACK command): run the command once "
            "when the aircraft passes wpt, a waypoint of its route ahead (its active leg "
            "moves past it, also by a DIRECT beyond it); dropped when a new route no longer has "
            "wpt.",
    .example = "ATWPT KLM123 EEL ALT KLM123 FL100"}),
  // --- environment ---------------------------------------------------------------------------
  declare<&commands::wind>({
    .verb = "WIND", .group = "Environment",
    .args = {arg<&SetWind::lat_rad>("lat", A::latitude),
             arg<&SetWind::lon_rad>("lon", A::longitude),
             arg<&SetWind::alt_m>("alt|*", A::wind_altitude),
             arg<&SetWind::from_rad>("dir", A::wind_direction),
             arg<&SetWind::speed_mps>("spd_kt", A::wind_speed)},
    .help = "Define the wind at a point, at one altitude or at every altitude (*): the "
            "direction it blows from (deg true) and its speed (kt).",
    .example = "WIND 52.3 4.76 * 270 35"}),
  // --- simulation ----------------------------------------------------------------------------
  declare<&commands::pause>({
    .verb = "PAUSE", .aliases = {"FREEZE"}, .group = "Simulation",
    .help = "Freeze the simulation (a bare HOLD in a .scn file, BlueSky's pause, does this; on "
            "the control socket HOLD is the holding pattern).",
    .example = "PAUSE"}),
  declare<&commands::resume>({
    .verb = "OP", .aliases = {"RESUME", "RUN"}, .group = "Simulation",
    .help = "Run (or resume) the simulation.",
    .example = "OP"}),
  declare<&commands::rate>({
    .verb = "RATE", .aliases = {"DTMULT", "RTF"}, .group = "Simulation",
    .args = {arg<&SetRate::factor>("x", A::rate)},
    .help = "Run at x times real time (0.01 to 1000; 1 is real time).",
    .example = "RATE 2"}),
  declare<&commands::reset_simulation>({
    .verb = "RESET", .group = "Simulation",
    .help = "Delete every aircraft (each gets its final deactivated PDU), make the wind calm and "
            "switch the deletion area off (BlueSky's RESET; tgf's clock runs on). In a .scn file "
            "the script's later lines are dropped as well, and IC file is RESET then the file.",
    .example = "RESET"}),
  declare<&commands::status>({
    .verb = "STATUS", .group = "Simulation",
    .help = "Report simulation time, rate, run state, aircraft count and tick statistics, "
            "the write errors of the trace and the pcap recording (trace_errors, "
            "record_errors); with --start-at the offset from the shared clock (clock_offset, "
            "docs/multi-host.md); with the control socket also its sessions (open/max, refused "
            "busy, closed idle, closed by the write deadline, failed AUTHs). Answered within a few "
            "tens of ms at any pace, as every command is.",
    .example = "STATUS"}),
  // --- session -------------------------------------------------------------------------------
  declare<&commands::help>({
    .verb = "HELP", .aliases = {"?"}, .group = "Session",
    .args = {arg<&Help::verb>("verb", A::verb, kOptional)},
    .help = "List the commands, or show one command's usage, aliases and help.",
    .example = "HELP ALT"}),
  declare<&commands::format>({
    .verb = "FORMAT", .group = "Session",
    .args = {arg<&SetFormat::format>("TEXT|JSON", A::format)},
    .help = "Choose this session's reply format: text lines (OK ... / ERR code message) or one "
            "JSON object per line.",
    .example = "FORMAT JSON"}),
  declare<&commands::authenticate>({
    .verb = "AUTH", .group = "Session",
    .args = {arg<&Authenticate::token>("token", A::token)},
    .help = "Authenticate with the server's shared token; required before any other command "
            "when the server has one. A wrong token closes the session and is logged; after it "
            "every AUTH from that address waits 100 ms, doubling per failure up to 30 s.",
    .example = "AUTH 3f9c1a7e5b2d8c4a"}),
  declare<&commands::quit>({
    .verb = "QUIT", .aliases = {"BYE", "EXIT"}, .group = "Session",
    .help = "Close this session, after the replies still due have been sent.",
    .example = "QUIT"}),
};
// clang-format on

// Every Command alternative has exactly one entry: a struct added to Command without an entry
// (so without a handler) is a compile error here.
consteval std::array<std::size_t, std::variant_size_v<Command>> entry_of_alternative() {
  std::array<std::size_t, std::variant_size_v<Command>> at{};
  std::array<int, std::variant_size_v<Command>> seen{};
  for (std::size_t i = 0; i < kTable.size(); ++i) {
    if (seen[kTable[i].alternative]++) throw "two table entries for one Command alternative";
    at[kTable[i].alternative] = i;
  }
  for (int n : seen)
    if (n != 1) throw "a Command alternative has no table entry";
  return at;
}
constexpr auto kEntryOf = entry_of_alternative();
static_assert(kTable.size() == std::variant_size_v<Command>);

bool iequal(std::string_view a, std::string_view b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](char x, char y) {
    return std::toupper(static_cast<unsigned char>(x)) ==
           std::toupper(static_cast<unsigned char>(y));
  });
}

template <class List>
std::string join(const List& v, std::string_view sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i) out += sep;
    out += v[i];
  }
  return out;
}

std::string make_usage(const CommandSpec& c) {
  std::string u(c.verb);
  for (const ArgSpec& a : c.args) {
    u += ' ';
    u += a.optional ? fmt::format("[{}]", a.name) : std::string(a.name);
    if (a.repeats) u += "...";
  }
  return u;
}

}  // namespace

std::string_view CommandSpec::usage() const {
  static const auto usages = [] {
    std::array<std::string, kTable.size()> u;
    for (std::size_t i = 0; i < kTable.size(); ++i) u[i] = make_usage(kTable[i]);
    return u;
  }();
  return usages[kEntryOf[alternative]];
}

std::size_t CommandSpec::min_args() const {
  return static_cast<std::size_t>(
      std::count_if(args.begin(), args.end(), [](const ArgSpec& a) { return !a.optional; }));
}

std::size_t CommandSpec::max_args() const {
  if (!args.empty() && args.back().repeats) return std::numeric_limits<std::size_t>::max();
  return args.size();
}

Command CommandSpec::build(std::span<const ArgValue> values) const {
  Command c = make();
  for (std::size_t i = 0; i < values.size() && !args.empty(); ++i)
    args[std::min(i, args.size() - 1)].assign(c, values[i]);
  return c;
}

std::span<const CommandSpec> command_table() {
  return kTable;
}

const CommandSpec* find_command_form(std::string_view name, std::size_t given) {
  const CommandSpec* first = nullptr;
  for (const CommandSpec& c : kTable) {
    bool named = iequal(c.verb, name);
    for (std::string_view alias : c.aliases) named = named || iequal(alias, name);
    if (!named) continue;
    if (given >= c.min_args() && given <= c.max_args()) return &c;
    if (!first) first = &c;
  }
  return first;
}

const CommandSpec* find_command(std::string_view name) {
  for (const CommandSpec& c : kTable) {
    if (iequal(c.verb, name)) return &c;
    for (std::string_view alias : c.aliases) {
      if (iequal(alias, name)) return &c;
    }
  }
  return nullptr;
}

const CommandSpec& spec_of(const Command& command) {
  return kTable[kEntryOf[command.index()]];
}

bool is_session_command(const Command& c) {
  return spec_of(c).scope == Scope::session;
}

Reply help_reply(std::string_view verb) {
  if (verb.empty()) {
    std::vector<std::string_view> verbs;
    nlohmann::json list = nlohmann::json::array();
    for (const CommandSpec& c : kTable) {
      if (!verbs.empty() && verbs.back() == c.verb) continue;  // another form of the verb
      verbs.push_back(c.verb);
      list.push_back(c.verb);
    }
    return Reply::success(fmt::format("commands: {} (HELP verb for one)", join(verbs, " ")),
                          {{"commands", list}});
  }
  const CommandSpec* c = find_command(verb);
  if (c == nullptr) {
    return Reply::error(ErrorCode::unknown_verb, fmt::format("no command '{}'", verb));
  }
  const std::string aliases =
      c->aliases.empty() ? std::string{} : fmt::format(" (aliases {})", join(c->aliases, ", "));
  std::string text = fmt::format("{}{} -- {}", c->usage(), aliases, c->help);
  for (const CommandSpec& other : kTable)  // a verb's other forms (CRE on a runway)
    if (&other != c && other.verb == c->verb)
      text += fmt::format(" | {} -- {}", other.usage(), other.help);
  return Reply::success(text,
                        {{"verb", c->verb},
                         {"aliases", std::vector<std::string_view>(c->aliases.begin(),
                                                                   c->aliases.end())},
                         {"usage", c->usage()},
                         {"help", c->help},
                         {"example", c->example}});
}

std::string commands_markdown() {
  std::string md =
      "# tgf control commands\n\n"
      "<!-- Generated from server/command_spec.cpp by commands_markdown(); "
      "tests/server/command_spec_test.cpp checks this file. Do not edit by hand. -->\n\n"
      "One command per line over TCP (default 127.0.0.1), one reply line each: "
      "`OK <details>` or `ERR <code> <message>` (`FORMAT JSON` for one JSON object per line). "
      "Verbs are case-insensitive; arguments are separated by spaces or commas (an empty "
      "argument between two commas omits an optional one). BlueSky's `callsign VERB args` order "
      "is accepted too.\n\n"
      "Units: altitudes in ft or `FL240`; speeds in kt CAS or Mach (`M0.78`, `M78`, or a bare "
      "number below 1); headings and directions in degrees, 0-360 (true; the headings of "
      "HDG, HOLD and route CF/HM courses magnetic where the nav data give a variation, unless "
      "the scenario says headings: true); vertical speeds in "
      "ft/min; latitudes and longitudes in decimal degrees (`52.3`, `-4.5`) or with a hemisphere "
      "letter (`N52.3`, `W074.5`, `5218N`, `521830N`, `0743015W`).\n\n"
      "Error codes: `UNKNOWN_VERB`, `BAD_ARG` (with the usage), `ARG_COUNT` (with the usage), "
      "`BAD_LINE` (bytes that are not text), `LINE_TOO_LONG`, `AUTH`, `BUSY` (queue full, "
      "nothing queued), `NOT_ALLOWED`, `UNKNOWN_CALLSIGN`, `UNKNOWN_TYPE`, `UNKNOWN_WAYPOINT`, "
      "`DUPLICATE`, `REJECTED` (well formed but impossible), `WRONG_PARTITION` (the callsign "
      "belongs to another `--partition` process, named in the message), `UNREACHABLE` "
      "(tgf-router: a partition's server did not answer), `INTERNAL`. "
      "A command answered with ERR changed nothing.\n";
  std::string_view group, verb;
  for (const CommandSpec& c : kTable) {
    if (c.verb == verb) {  // another form of the verb above
      md += fmt::format("\nor `{}`\n\n{}\n\nExample: `{}`\n", c.usage(), c.help, c.example);
      continue;
    }
    verb = c.verb;
    if (c.group != group) {
      group = c.group;
      md += fmt::format("\n## {}\n", group);
    }
    std::string aliases;
    for (std::size_t i = 0; i < c.aliases.size(); ++i) {
      aliases += fmt::format("{}`{}`", i ? ", " : " (aliases: ", c.aliases[i]);
    }
    if (!aliases.empty()) aliases += ")";
    md += fmt::format("\n### {}\n\n`{}`{}\n\n{}\n\nExample: `{}`\n", c.verb, c.usage(), aliases,
                      c.help, c.example);
  }
  return md;
}

}  // namespace tgf::server

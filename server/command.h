#pragma once
/// Command: one validated pseudo-pilot or simulation-control request, in SI units.
/// Each struct below is one verb; its table entry (command_spec.cpp) declares the verb's name,
/// arguments, help and handler (docs/adding-a-command.md).
///
/// The control socket and the scenario timeline both produce these (command_parser.h turns a text
/// line into one); the simulation applies them between ticks (command_handler.h). Every value
/// has already been checked for syntax and plausible range; the checks that need the simulation
/// (does the callsign exist, is the altitude above this type's ceiling) are the handler's.
///
/// Units: latitudes, longitudes and headings [rad] (headings true, wrapped to [0, 2 pi));
/// altitudes [m] (pressure altitude, as typed in ft or FL); speeds CAS [m/s] or Mach [-];
/// vertical speeds [m/s], positive up. Callsigns, types and waypoint names are upper case.

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/enum_names.h"

namespace tgf::server {

/// A speed target: calibrated airspeed or Mach number, as the pilot gave it; SPD also takes a
/// CAS/Mach pair (280/M.78) and the type's schedule (SCHED).
struct SpeedTarget {
  enum class Kind : std::uint8_t { cas, mach, cas_mach, schedule };
  Kind kind = Kind::cas;
  double value = 0.0;  ///< CAS [m/s] when kind == cas or cas_mach, Mach [-] when kind == mach
  double pair_mach = 0.0;  ///< cas_mach: the Mach of the pair

  static SpeedTarget cas_mps(double v) { return {Kind::cas, v, 0.0}; }
  static SpeedTarget mach(double m) { return {Kind::mach, m, 0.0}; }
  static SpeedTarget cas_mach(double cas, double m) { return {Kind::cas_mach, cas, m}; }
  static SpeedTarget schedule() { return {Kind::schedule, 0.0, 0.0}; }
  bool is_mach() const { return kind == Kind::mach; }
  bool operator==(const SpeedTarget&) const = default;
};

/// A crossing altitude restriction as typed (ADDWPT, CROSS): at (5000), at or above (A5000,
/// 5000+), at or below (B5000, 5000-) or a window (FL100/FL140). Seed 10.3.
struct AltitudeRestrictionArg {
  enum class Kind : std::uint8_t { at, at_or_above, at_or_below, window };
  Kind kind = Kind::at;
  double lo_m = 0.0;  ///< at, at or above, window: the altitude / lower limit
  double hi_m = 0.0;  ///< at, at or below, window: the altitude / upper limit
  bool flight_level = false;  ///< typed as flight levels
  bool operator==(const AltitudeRestrictionArg&) const = default;
};

/// Which way to turn onto a new heading.
enum class TurnDirection : std::uint8_t { shortest, left, right };
/// As typed (any case); the first name of each value is the canonical one. `shortest` is the
/// turn when none is given, so it has no name.
inline constexpr EnumNames<TurnDirection, 4> kTurnDirectionNames{
    {{{TurnDirection::left, "L"}, {TurnDirection::right, "R"}, {TurnDirection::left, "LEFT"},
      {TurnDirection::right, "RIGHT"}}}};
constexpr const auto& enum_names(TurnDirection) { return kTurnDirectionNames; }

/// Reply format of one control session.
enum class ReplyFormat : std::uint8_t { text, json };
inline constexpr EnumNames<ReplyFormat, 2> kReplyFormatNames{
    {{{ReplyFormat::text, "TEXT"}, {ReplyFormat::json, "JSON"}}}};
constexpr const auto& enum_names(ReplyFormat) { return kReplyFormatNames; }

/// ON/OFF of a BlueSky FMS switch (LNAV, VNAV, AREA OFF); BlueSky's onoff argument also takes
/// TRUE/FALSE and 1/0.
enum class Switch : std::uint8_t { on, off };
inline constexpr EnumNames<Switch, 6> kSwitchNames{{{{Switch::on, "ON"}, {Switch::off, "OFF"},
                                                    {Switch::on, "TRUE"}, {Switch::off, "FALSE"},
                                                    {Switch::on, "1"}, {Switch::off, "0"}}}};
constexpr const auto& enum_names(Switch) { return kSwitchNames; }

// --- traffic ---------------------------------------------------------------------------------
/// CRE: create an aircraft.
struct CreateAircraft {
  std::string callsign;
  std::string type;  ///< ICAO designator or BADA code, looked up by the handler
  double lat_rad = 0.0, lon_rad = 0.0, hdg_rad = 0.0, alt_m = 0.0;
  SpeedTarget speed;
};
/// CRE callsign type AIRPORT/RWY: create an aircraft parked at a runway threshold of the nav
/// data, on the runway course at the runway elevation, ready for TAKEOFF (seed 5.2.2).
struct CreateOnRunway {
  std::string callsign;
  std::string type;
  std::string runway;  ///< "KJFK/22R"
};
/// CRE callsign type POINT alt spd [hdg]: create an aircraft at a named point (a fix, navaid,
/// airport, AIRPORT/RWY threshold or another aircraft), BlueSky's CRE at a position name. The
/// heading defaults to the runway's course at a runway threshold, else 0 (BlueSky's
/// reference heading).
struct CreateAtPoint {
  std::string callsign;
  std::string type;
  std::string point;
  double alt_m = 0.0;
  SpeedTarget speed;
  std::optional<double> hdg_rad;
};
/// TAKEOFF / CTO: take-off clearance of an aircraft parked on a runway, optionally with the
/// initial cleared altitude (default 6,000 ft above the runway, seed 5.2.2).
struct TakeOff {
  std::string callsign;
  std::optional<double> alt_m;
};
/// DEL: delete an aircraft (it gets a final, deactivated PDU).
struct DeleteAircraft {
  std::string callsign;
};
/// POS: report one aircraft's state.
struct QueryPosition {
  std::string callsign;
};

// --- autopilot -------------------------------------------------------------------------------
/// HDG: fly a heading (leaves route guidance).
struct SetHeading {
  std::string callsign;
  double hdg_rad = 0.0;
  TurnDirection turn = TurnDirection::shortest;
};
/// ALT: climb or descend to an altitude, optionally at a given rate.
struct SetAltitude {
  std::string callsign;
  double alt_m = 0.0;
  std::optional<double> rate_mps;  ///< magnitude of the vertical speed [m/s] (> 0); sign follows
};
/// SPD: fly a speed.
struct SetSpeed {
  std::string callsign;
  SpeedTarget speed;
};
/// VS: fly a vertical speed (0 holds the present altitude).
struct SetVerticalSpeed {
  std::string callsign;
  double vs_mps = 0.0;  ///< positive up [m/s]
};
/// SQUAWK: set the Mode 3/A code.
struct SetSquawk {
  std::string callsign;
  std::uint16_t code = 0;  ///< the four octal digits as a 12-bit value (7700 -> 07700 == 4032)
};
/// IDENT: press the transponder IDENT button (special position identification).
struct Ident {
  std::string callsign;
};

// --- navigation ------------------------------------------------------------------------------
/// DEFWPT: define (or redefine) a named waypoint.
struct DefineWaypoint {
  std::string name;
  double lat_rad = 0.0, lon_rad = 0.0;
};
/// ADDWPT: append a waypoint to an aircraft's route, with optional crossing altitude and speed.
struct AddWaypoint {
  std::string callsign, waypoint;
  std::optional<AltitudeRestrictionArg> alt;
  std::optional<SpeedTarget> speed;  ///< CAS or Mach at the waypoint
};
/// CROSS: a crossing restriction at a fix of the present route, ahead of the aircraft (ATC's
/// "cross X at or above 5,000"); replaces that fix's restriction.
struct CrossFix {
  std::string callsign, fix;
  AltitudeRestrictionArg alt;
  std::optional<SpeedTarget> speed;  ///< CAS or Mach at the fix
};
/// ROUTE: replace an aircraft's route with these waypoints, in order; each token may carry
/// restrictions (JFK090020/A5000/210, route_text.h).
struct AssignRoute {
  std::string callsign;
  std::vector<std::string> waypoints;
};
/// DIRECT / DCT: direct route capture onto a waypoint of the route (seed 8.3.2.2).
struct DirectTo {
  std::string callsign, waypoint;
};
/// CAPTURE: automatic route capture (seed 8.3.2.1: guidance picks the segment and the dynamic fix).
struct CaptureRoute {
  std::string callsign;
};
/// INTERCEPT: heading-intercept ("vectored") route capture: keep the present heading and merge
/// when the geometry allows (seed 8.3.2.3).
struct InterceptRoute {
  std::string callsign;
};
/// ILS / APP: cleared for the ILS approach and landing on a runway ("KJFK/04L"): keep the
/// present heading (the intercept vector), capture the localizer, then the glide slope, fly
/// the approach, flare, land and roll out; removed at the end of the roll (seed 5.2.3, 9.3,
/// 10.2.2.2).
struct FlyIls {
  std::string callsign, runway;
};
/// GOAROUND: missed approach: go-around thrust, climb on the runway course to the
/// missed-approach altitude (3,000 ft above the runway unless given), flaps and gear up.
struct GoAround {
  std::string callsign;
  std::optional<double> alt_m;
};

/// HOLD callsign fix [inbound_course] [L|R] [leg]: an ATC holding pattern at a fix or a
/// fix-radial-distance (seed 8.3.3; the entry, racetrack and speed are adm's holding_pattern.h).
struct HoldAtFix {
  std::string callsign, fix;
  std::optional<double> inbound_rad;  ///< the inbound course as typed (deg, 0-360); none: as flown
  std::optional<TurnDirection> turn;  ///< none: right turns
  std::optional<std::string> leg;     ///< minutes ("1.5") or a distance ("5NM"); none: ICAO time
};

// --- flight management (BlueSky's FMS verbs) -------------------------------------------------
/// DEST: the destination, an airport (flown to one of its ILS runways and landed) or a waypoint
/// (appended to the route); the only waypoint of a route is flown to at once (LNAV and VNAV on).
struct SetDestination {
  std::string callsign, destination;
};
/// ORIG: the origin airport or waypoint (recorded; reported by POS).
struct SetOrigin {
  std::string callsign, origin;
};
/// LNAV: lateral navigation on the route (on: capture it; off: hold the present heading);
/// without a switch the state is reported.
struct SetLnav {
  std::string callsign;
  std::optional<Switch> state;
};
/// VNAV: the route's crossing altitudes and speeds flown (on) or not (off); without a switch
/// the state is reported.
struct SetVnav {
  std::string callsign;
  std::optional<Switch> state;
};
/// AREA lat lon lat lon [top] [bottom]: the deletion area, a lat/lon box (BlueSky's area
/// plugin): an aircraft that was inside and leaves it is deleted as DEL deletes it.
struct SetAreaBox {
  double lat1_rad = 0.0, lon1_rad = 0.0, lat2_rad = 0.0, lon2_rad = 0.0;
  std::optional<double> top_m, bottom_m;
};
/// AREA lat lon radius: a circular deletion area (BlueSky's CIRCLE shape made the AREA).
struct SetAreaCircle {
  double lat_rad = 0.0, lon_rad = 0.0, radius_m = 0.0;
};
/// ATALT / ATSPD / ATDIST: BlueSky's conditional commands (bluesky/traffic/conditional.py):
/// `command` (a command line in BlueSky's form, its words as given) runs once, when the
/// aircraft's altitude, calibrated airspeed (or Mach) or distance to a point crosses the value.
struct AtAltitude {
  std::string callsign;
  double alt_m = 0.0;
  std::vector<std::string> command;
};
struct AtSpeed {
  std::string callsign;
  SpeedTarget speed;
  std::vector<std::string> command;
};
struct AtDistance {
  std::string callsign;
  double lat_rad = 0.0, lon_rad = 0.0, dist_m = 0.0;
  std::vector<std::string> command;
};
/// ATWPT: BlueSky's `AT acid wp DO/STACK command` (route.py at, the waypoint's stack): the
/// command runs once, when the aircraft's route moves past that waypoint ahead of it.
struct AtWaypoint {
  std::string callsign, waypoint;
  std::vector<std::string> command;
};
/// RESET: BlueSky's reset as far as traffic goes: every aircraft deleted (deactivated PDUs), the
/// wind calm, no deletion area; the clock runs on. In a .scn the script's later lines are
/// dropped too (scenario_script.h).
struct ResetSimulation {};
/// AREA OFF: no deletion area.
struct SwitchArea {
  Switch state = Switch::off;
};

// --- environment and simulation control ------------------------------------------------------
/// WIND: define wind at a point, at one altitude or at all altitudes.
struct SetWind {
  double lat_rad = 0.0, lon_rad = 0.0;
  std::optional<double> alt_m;  ///< nullopt: the same wind at every altitude ("*")
  double from_rad = 0.0;        ///< direction the wind blows FROM, true [rad]
  double speed_mps = 0.0;
};
/// PAUSE / FREEZE: freeze the simulation (a .scn file's bare HOLD, BlueSky's pause, maps here).
struct Pause {};
/// OP / RESUME: run the simulation.
struct Resume {};
/// RATE: run at a multiple of real time.
struct SetRate {
  double factor = 1.0;
};
/// LIST: list the aircraft.
struct ListAircraft {};
/// STATUS: simulation time, rate, run state, counts.
struct QueryStatus {};

// --- session (answered by the control session itself, never queued) --------------------------
/// HELP [verb].
struct Help {
  std::string verb;  ///< empty: list every verb
};
/// FORMAT TEXT|JSON: this session's reply format.
struct SetFormat {
  ReplyFormat format = ReplyFormat::text;
};
/// AUTH token: authenticate this session (required first when the server has a token).
struct Authenticate {
  std::string token;
};
/// QUIT / BYE: close this session.
struct Quit {};

using Command =
    std::variant<CreateAircraft, DeleteAircraft, QueryPosition, SetHeading, SetAltitude, SetSpeed,
                 CreateOnRunway, CreateAtPoint, TakeOff, SetVerticalSpeed, SetSquawk, Ident, DefineWaypoint,
                 AddWaypoint, AssignRoute, DirectTo, CrossFix, CaptureRoute, InterceptRoute,
                 FlyIls, GoAround, HoldAtFix, SetWind, Pause, Resume, SetRate,
                 ListAircraft, QueryStatus, Help, SetFormat, Authenticate, Quit, SetDestination,
                 SetOrigin, SetLnav, SetVnav, SetAreaBox, SetAreaCircle, SwitchArea,
                 ResetSimulation, AtAltitude, AtSpeed, AtDistance, AtWaypoint>;

/// True for the commands a control session answers itself (HELP, FORMAT, AUTH, QUIT: scope
/// session in the command table, command_spec.cpp); they never reach the simulation and are
/// refused in scenario files.
bool is_session_command(const Command& c);

}  // namespace tgf::server

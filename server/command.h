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

namespace tgf::server {

/// A speed target: calibrated airspeed or Mach number, as the pilot gave it.
struct SpeedTarget {
  enum class Kind : std::uint8_t { cas, mach };
  Kind kind = Kind::cas;
  double value = 0.0;  ///< CAS [m/s] when kind == cas, Mach [-] when kind == mach

  static SpeedTarget cas_mps(double v) { return {Kind::cas, v}; }
  static SpeedTarget mach(double m) { return {Kind::mach, m}; }
  bool is_mach() const { return kind == Kind::mach; }
  bool operator==(const SpeedTarget&) const = default;
};

/// Which way to turn onto a new heading.
enum class TurnDirection : std::uint8_t { shortest, left, right };

/// Reply format of one control session.
enum class ReplyFormat : std::uint8_t { text, json };

// --- traffic ---------------------------------------------------------------------------------
/// CRE: create an aircraft.
struct CreateAircraft {
  std::string callsign;
  std::string type;  ///< ICAO designator or BADA code, looked up by the handler
  double lat_rad = 0.0, lon_rad = 0.0, hdg_rad = 0.0, alt_m = 0.0;
  SpeedTarget speed;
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
  std::optional<double> alt_m;
  std::optional<SpeedTarget> speed;
};
/// ROUTE: replace an aircraft's route with these waypoints, in order.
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
/// ILS / APP: cleared for the ILS localizer of a runway ("KJFK/04L"): keep the present heading
/// (the intercept vector), capture the localizer and track it to the threshold
/// (seed 9.3, 10.2.2.2).
struct FlyIls {
  std::string callsign, runway;
};

/// HOLD callsign fix [inbound_course] [L|R] [leg]: an ATC holding pattern at a fix or a
/// fix-radial-distance (seed 8.3.3; the entry, racetrack and speed are adm's holding_pattern.h).
struct HoldAtFix {
  std::string callsign, fix;
  std::optional<double> inbound_rad;  ///< the inbound course as typed (deg, 0-360); none: as flown
  std::optional<TurnDirection> turn;  ///< none: right turns
  std::optional<std::string> leg;     ///< minutes ("1.5") or a distance ("5NM"); none: ICAO time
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
                 SetVerticalSpeed, SetSquawk, Ident, DefineWaypoint, AddWaypoint, AssignRoute,
                 DirectTo, CaptureRoute, InterceptRoute, FlyIls, HoldAtFix, SetWind, Pause, Resume, SetRate,
                 ListAircraft, QueryStatus, Help, SetFormat, Authenticate, Quit>;

/// True for the commands a control session answers itself (HELP, FORMAT, AUTH, QUIT: scope
/// session in the command table, command_spec.cpp); they never reach the simulation and are
/// refused in scenario files.
bool is_session_command(const Command& c);

}  // namespace tgf::server

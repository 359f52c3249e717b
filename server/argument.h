#pragma once
/// Argument types of the control protocol and their pure parsers: text at the edge -> SI value.
///
/// After BlueSky's `argparsers` table (STYLE.md anchor 4): `alt` takes FL240 or feet, `spd`
/// takes knots CAS or Mach, but unlike BlueSky no parser reads or writes shared state (no
/// reference position, no aircraft lookup): each is a function of its text alone.
///
/// Accepted forms (case-insensitive):
///   latitude   52.3  -33.95  N52.3  52.3N  S33.95  5218N (DDMM)  521830N  521830.5N (DDMMSS)
///   longitude  4.76  -74.5   E4.76  W074.5  07430W (DDDMM)  0743015W  0743015.2W (DDDMMSS)
///              (with a hemisphere letter, the digits before the point choose the form:
///               latitude 1-3 degrees, 4 DDMM, 6 DDMMSS; longitude 1-3, 5 DDDMM, 7 DDDMMSS)
///   heading    0..360 degrees true (360 is north)
///   altitude   FL240 / F240 (flight level) or feet (12000)
///   speed      knots CAS (250), Mach as M0.78, M.78, M78 (hundredths) or a bare number < 1
///   vs         ft/min, signed (-1500); climb rate: ft/min, magnitude (sign ignored)
///   squawk     exactly four octal digits (0-7)
///   crossing altitude  5000 / FL100 (at), A5000 / 5000+ (at or above), B5000 / 5000- (at or
///              below), FL100/FL140 (window, lower first): adm route_text.h's grammar
///   SPD speed  a speed as above, a CAS/Mach pair 280/M.78 (the CAS below the crossover, the
///              Mach above), or SCHED (the type's BADA schedule)
///   route token  a waypoint with its restrictions and options, JFK090020/A5000/210, DPK:FO
///              (checked here for its characters; route_text.h parses it against the nav data)
/// Ranges are plausibility limits (kLimits below); the aircraft type's own envelope is checked
/// by the simulation's handler. Tested in tests/server/argument_test.cpp.

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "server/command.h"
#include "server/pacer.h"

namespace tgf::server {

enum class ArgType {
  callsign,        ///< aircraft identification: a letter then letters/digits
  aircraft_type,   ///< ICAO designator or BADA code (letters, digits, '_')
  waypoint,        ///< waypoint name (letters, digits, '_'), or AIRPORT/RWY (a runway threshold)
  latitude,        ///< -> [rad]
  longitude,       ///< -> [rad]
  heading,         ///< degrees true -> [rad] in [0, 2 pi)
  altitude,        ///< ft or FLnnn -> [m]
  wind_altitude,   ///< as altitude, or '*' for every altitude
  speed,           ///< kt CAS or Mach -> SpeedTarget (CAS [m/s] or Mach)
  vertical_speed,  ///< signed ft/min -> [m/s]
  climb_rate,      ///< ft/min magnitude -> [m/s] (> 0)
  turn,            ///< L / LEFT / R / RIGHT
  squawk,          ///< four octal digits -> 12-bit code
  wind_direction,  ///< degrees true the wind blows from -> [rad]
  wind_speed,      ///< kt -> [m/s]
  rate,            ///< real-time multiple [-]
  verb,            ///< a command name (HELP's argument)
  format,          ///< TEXT or JSON
  token,           ///< printable text without spaces (AUTH)
  alt_restriction,  ///< crossing altitude: 5000, A5000/5000+, B5000/5000-, FL100/FL140 (10.3)
  speed_command,    ///< SPD: a speed, a CAS/Mach pair 280/M.78, or SCHED (the type's schedule)
  route_token,      ///< a ROUTE token: fix[/alt[/alt]][/spd]{:option} (route_text.h grammar)
  on_off,           ///< ON/OFF (also TRUE/FALSE, 1/0: BlueSky's onoff) -> Switch
  distance,         ///< nm -> [m] (> 0)
};

/// '*' in a wind altitude: the wind applies at every altitude.
struct AllAltitudes {
  bool operator==(const AllAltitudes&) const = default;
};

/// A parsed argument. monostate: an optional argument that was omitted.
using ArgValue = std::variant<std::monostate, std::string, double, SpeedTarget, TurnDirection,
                              std::uint16_t, ReplyFormat, AllAltitudes, AltitudeRestrictionArg,
                              Switch>;

/// Plausibility limits of the parsers, in the units the user types. [PROPOSED] engineering
/// choices (the seed has no command language); the type's envelope is the handler's check.
struct ArgLimits {
  std::size_t max_callsign_chars = 8;  ///< ICAO Doc 4444 allows 7; one spare; fits DIS marking
  std::size_t max_type_chars = 8;      ///< ICAO designators are 2-4, BADA codes 6
  std::size_t max_waypoint_chars = 12;
  std::size_t max_token_chars = 128;
  std::size_t max_route_token_chars = 48;  ///< a fix, two altitudes, a speed and options
  double min_alt_ft = -2000.0;  ///< below the Dead Sea shore (-1410 ft)
  double max_alt_ft = 65000.0;  ///< below the top of the modelled ISA, 20 km (65617 ft)
  double min_cas_kt = 30.0;     ///< below any aeroplane's stall speed
  double max_cas_kt = 600.0;    ///< above any civil VMO
  double min_mach = 0.1;        ///< below any aeroplane's stall speed
  double max_mach = 1.0;        ///< the ADM is subsonic
  double max_vs_fpm = 10000.0;  ///< above any civil climb or descent rate
  double min_climb_fpm = 1.0;   ///< smallest climb or descent rate (ALT's vs_fpm)
  double max_wind_kt = 300.0;   ///< above the strongest jet streams (~250 kt)
  double max_distance_nm = 10800.0;  ///< half the Earth's circumference
  double min_rate = kMinPace;   ///< slow-time multiple (RATE; the same as --speed)
  double max_rate = kMaxPace;   ///< fast-time multiple
};
inline constexpr ArgLimits kLimits{};

/// The name of a type as documents show it ("lat", "alt", ...).
std::string_view to_string(ArgType type);

/// Parses one argument. On failure returns false and sets `why` (no trailing period), e.g.
/// "'91' is out of range [-90, 90] degrees". `text` is one token, not empty.
bool parse_argument(ArgType type, std::string_view text, ArgValue& out, std::string& why);

}  // namespace tgf::server

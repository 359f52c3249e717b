#pragma once
/// BlueSky dialect: one BlueSky stack command -> the tgf command lines that mean the same, or
/// the reason it is skipped. Pure (no nav data, no traffic). Reference: BlueSky's
/// bluesky/stack/argparser.py and bluesky/tools/misc.py (txt2lat, txt2hdg), read, not copied.
///
/// Rewrites (each keeps BlueSky's meaning):
///   numbers with exponents (1.5e3) -> plain decimals, in numeric argument positions only
///   headings: a trailing 'T' (326.8T) dropped, values < 0 or > 360 wrapped into [0, 360)
///   latitude/longitude in DMS (N52'35'06.44", E004'23'10) -> decimal degrees
///   ADDWPT acid lat,lon ...  -> DEFWPT of a generated name, then ADDWPT of that name
///   ADDWPT acid LEMD RW18R   -> ADDWPT acid LEMD/18R (airport and runway as two words)
///   CRE acid type KJFK RW22R [*] [0 0] -> CRE acid type KJFK/22R (parked on the runway)
///   CRE acid type FIX|APT/RWY hdg|* alt spd -> tgf's CRE at a named point (hdg * omitted: the
///     runway's course, else 0, as BlueSky's reference heading); speed 0 (<= 0.1: BlueSky's
///     CAS) -> the lowest speed tgf reads, created at the nearest flyable speed
///   callsigns -> bluesky_callsign()
///   DEFWPT name lat lon type -> the optional type dropped (tgf waypoints have no type)
///   WIND lat lon alt dir spd [alt dir spd ...] -> one WIND per layer; an empty altitude is '*'
///   HOLD -> PAUSE (tgf's alias); QUIT/EXIT -> end of the script (`quit`)
/// The callsign-first order (`KL204 DEST EHAM`) is swapped only when the first word is not a
/// BlueSky verb, so `RMETHH SPD` stays the verb RMETHH. Tested in
/// tests/server/bluesky_dialect_test.cpp.

#include <string>
#include <string_view>
#include <vector>

namespace tgf::server {

/// Why a BlueSky command is not run.
enum class SkipKind {
  none,
  display,              ///< only changes BlueSky's screen (PAN, ZOOM, TRAIL, shapes, ...)
  conflict_resolution,  ///< ASAS, RESO, ...: not a traffic generator's job
  traffic,              ///< changes traffic in BlueSky, not (yet) mapped onto tgf guidance
  unknown,              ///< neither a tgf nor a known BlueSky verb
};

std::string_view to_string(SkipKind kind);

struct DialectResult {
  std::vector<std::string> lines;  ///< tgf command lines to parse, in order
  std::vector<std::string> notes;  ///< where tgf's meaning differs (warnings, the line runs)
  SkipKind skip = SkipKind::none;
  std::string verb;  ///< the BlueSky verb (upper case), also when skipped
  bool quit = false; ///< QUIT/EXIT: the script ends here
};

/// Translates one command (no time stamp, no ';'). `waypoint_counter` numbers the generated
/// waypoint names (BSK1, BSK2, ...) across a script.
DialectResult translate_bluesky(std::string_view command, int& waypoint_counter);

/// A BlueSky callsign as a tgf callsign (a letter first, letters and digits, at most
/// kLimits.max_callsign_chars: the Mode S flight id's 8 characters): characters other than
/// letters and digits dropped (PH-OPN -> PHOPN), an 'X' before a leading digit (1AB -> X1AB),
/// and a longer name cut to its first 5 characters plus 3 base-36 digits of a hash of the
/// whole name (B738H18RARTIP -> B738Hxyz), so names that share a prefix stay apart. The same
/// name always maps to the same callsign, so every later line finds the aircraft.
std::string bluesky_callsign(std::string_view callsign);

/// The class of a BlueSky verb tgf has no command for; SkipKind::none when tgf has it or it is
/// not a BlueSky verb.
SkipKind bluesky_verb_kind(std::string_view verb_upper);

}  // namespace tgf::server

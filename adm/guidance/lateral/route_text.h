#pragma once
/// A whole route in one line of text (the control socket's ROUTE verb, scenario files), and the
/// altitude / speed restriction forms that ADDWPT, ROUTE and YAML route entries share (issue 11,
/// Interfaces). Every leg type of route.h can be written.              Seed 8.1, 8.3.2, 12.7.
///
/// Grammar (tokens separated by blanks; case-sensitive ids; "DCT" between fixes is ignored):
///   route   := token { token }
///   token   := fix [ "/" alt [ "/" alt ] ] [ "/" speed ] { ":" option }
///   fix     := an id of lookup_waypoint() (a fix, navaid, AIRPORT/RWY or a fix-radial-distance
///              such as JFK090020); the longest "/"-joined prefix that names one is the fix
///   alt     := ft                  at            e.g. 5000
///            | "A" ft | ft "+"      at or above   A5000, 5000+
///            | "B" ft | ft "-"      at or below   B5000, 5000-
///            | "FL" nnn  (with the same prefixes / suffixes: AFL100, FL100+, ...)
///            | empty                none (to give a speed alone: JFK//210)
///   two alts := a window, lower first, both plain (at) and both feet or both FL: FL100/FL140.
///            A second part is an altitude when it is FL or >= 1000 (ft), else it is the speed.
///   speed   := kt                  CAS in [50, 450] kt, e.g. 210
///            | "M" [ "0" ] "." dd   Mach in (0.1, 0.99), e.g. M.78, M0.78
///   option  := "FO"                 fly-over (default fly-by; runway thresholds: fly-over)
///            | "IF"                 initial-fix capture of the route (first token only, 12.7)
///            | "DF"                 a direct-to-fix leg (from wherever the aircraft is)
///            | "CF" ddd             course to fix on course ddd deg (true, or magnetic: see
///                                   parse_route's CourseReference), e.g. DPK:CF270
///            | "RF" ("L"|"R") "@" centre    radius to fix round the centre fix, turning left or
///                                   right, e.g. DPK:RFR@CCC
///            | "HM" [ "=" [course] [ sep ("L"|"R") [ sep leg ] ] ]   sep: "," or ";" (the
///                                   control socket and scenario files split arguments at
///                                   ",": write ";" there)
///                                   hold to manual termination at the fix: inbound
///                                   course as CF's (empty: as flown), turn (default R), leg minutes
///                                   (1.5) or distance (5NM); e.g. DPK:HM=270,L,1.5
///            | "A" ft ["+"|"-"] | "FL" nnn ["+"|"-"] | "S" kt   (the older option forms of
///                                   the altitude and the CAS, kept for compatibility)
/// e.g. "KJFK/04L JFK090010/A3000 DPK:FO CCC/FL100/FL140/M.78 COL:CF090 VVV:HM=270,L".
/// The first waypoint becomes an IF leg (DF/HM/CF when given), the others TF legs (or as given).
/// Errors throw tgf::Error naming the token (1-based), its text and the field; nothing is
/// returned on error. Units: SI out, angles true [rad].
/// Tests: tests/adm/route_text_test.cpp.

#include <cstdint>
#include <optional>
#include <string_view>

#include "adm/guidance/lateral/route.h"
#include "adm/navigation/nav_database.h"

namespace tgf::guidance {

/// Which north the CF and HM courses of the text are given from.
enum class CourseReference : std::uint8_t { true_north, magnetic };
/// With CourseReference::magnetic the CF and HM courses are magnetic, turned true with the
/// variation at their fix (nav::variation_at(); none near: as true).
Route parse_route(std::string_view text, const nav::NavDatabase& db,
                  CourseReference courses = CourseReference::true_north);

/// A waypoint by id: the nav database's (fix, navaid, airport, AIRPORT/RWY), else a
/// fix-radial-distance "BASErrrddd" (ICAO FRD form, e.g. JFK090020: radial 090, 20 nm): from a
/// navaid the radial is MAGNETIC, turned true with the navaid's mag_var (nav/magnetic.h); from a
/// fix (no variation in the data) it is true; the distance in nm along the WGS-84 geodesic.
/// The result is named by the whole id. nullopt when neither.
std::optional<Waypoint> lookup_waypoint(std::string_view id, const nav::NavDatabase& db);

/// One altitude form of the grammar above ("5000", "A5000", "5000-", "FL100/FL140", ...) into
/// c (altitude fields only). Throws tgf::Error naming the text on a malformed form. For ADDWPT's
/// [alt] argument and YAML route entries' alt:.
void parse_altitude_restriction(std::string_view text, Constraints& c);
/// One speed form ("210", "M.78", "M0.78") into c (speed fields only). Throws tgf::Error.
void parse_speed_restriction(std::string_view text, Constraints& c);

}  // namespace tgf::guidance

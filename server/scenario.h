#pragma once
/// Scenario: what a run starts with and what happens when. Two forms:
///  - YAML (`.yaml`/`.yml`): name, environment (ISA offset, wind layers), waypoints, aircraft
///    (callsign, type, position, altitude, speed, heading, squawk, route, cleared altitude and
///    speed; or a `runway` to park on, a `takeoff` time and a `heading_after_takeoff`) and timed
///    commands; format in config/scenarios/README.md.
///  - BlueSky's command script (`.scn`): lines `HH:MM:SS.ss>COMMAND` (scenario_script.h).
/// Both become the same thing: environment + a time-sorted list of commands in the control
/// language. YAML aircraft are written as the CRE/SQUAWK/ROUTE/ALT/SPD lines a pilot would
/// type, so a scenario and the socket are validated by the same parser.
/// Errors throw tgf::Error naming the file, the line and the field.
/// Tested in tests/server/scenario_test.cpp.

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "adm/dynamics/wind_field.h"
#include "adm/guidance/route_guidance.h"
#include "core/enum_names.h"
#include "server/scenario_script.h"

namespace tgf::server {

/// One aircraft's navigation models (the scenario's `navigation` block).
struct NavChoice {
  guidance::NavSource source = guidance::NavSource::perfect;
  nav::FteKind fte = nav::FteKind::none;
  bool ils_error = false;  ///< ILS localizer beam bends + receiver bias on the localizer
};

/// What a CRE's speed means after the aircraft is created: `initial` (the speed it starts at;
/// it then flies its type's schedule until a SPD, as a pilot flies "normal speed" until ATC
/// assigns one) or `selected` (held as if a SPD gave it: BlueSky's CRE, tgf before issue 11).
enum class CreSpeed : std::uint8_t { initial, selected };
inline constexpr EnumNames<CreSpeed, 2> kCreSpeedNames{
    {{{CreSpeed::initial, "initial"}, {CreSpeed::selected, "selected"}}}};

/// environment.headings: the reference of every heading and course a scenario gives.
enum class HeadingReference : std::uint8_t { magnetic, true_north };
inline constexpr EnumNames<HeadingReference, 2> kHeadingReferenceNames{
    {{{HeadingReference::magnetic, "magnetic"}, {HeadingReference::true_north, "true"}}}};

struct Scenario {
  std::string name;
  /// The file it was read from (its name), which errors and warnings name; empty when parsed
  /// from text, where `name` stands in.
  std::string source;
  double isa_dev_K = 0.0;                  ///< ISA temperature offset [K]
  std::vector<dynamics::WindLayer> winds;  ///< wind profile (empty: calm)
  /// Navigation source, flight technical error and ILS error for every aircraft (seed 9, 11),
  /// and the per-aircraft overrides by callsign.
  NavChoice nav;
  std::map<std::string, NavChoice> nav_overrides;
  /// The 250 kt below 10,000 ft rule on the speed schedules (environment.speed_limit_250kt;
  /// vertical/speed_limit.h); a commanded speed is flown as given either way.
  bool speed_limit_250kt = true;
  /// environment.cre_speed (YAML; default initial); a .scn keeps BlueSky's meaning (selected).
  CreSpeed cre_speed = CreSpeed::initial;
  /// environment.headings: magnetic (the default of YAML scenarios and of the control socket)
  /// or true (every heading and course true; a .scn file's, as in BlueSky).
  bool headings_magnetic = true;
  std::vector<ScenarioEntry> entries;  ///< sorted by time (stable)
  std::vector<std::string> warnings;   ///< skipped lines of a .scn
  std::string summary;                 ///< a .scn's summary line (lines read, run, skipped)
  /// BlueSky's load (a .scn without --strict): a command refused at t = 0 is a warning, not
  /// the end of the load.
  bool lenient = false;
};

/// Parses a YAML scenario; `source` names it in errors.
Scenario parse_yaml_scenario(std::string_view text, std::string_view source);
/// Reads a scenario file, YAML or .scn by its extension. A .scn loads as BlueSky loads it
/// (a line tgf cannot honour is a warning) unless `strict`, where any such line is an error.
/// YAML scenarios are always strict.
/// `seed`: a .scn's random traffic (MCRE, SYN SIMPLED), tgf-server's --seed.
/// `pace`: the server's --speed, the rate a .scn's FF goes back to when the script set none.
Scenario load_scenario_file(const std::filesystem::path& path, bool strict = false,
                            std::uint64_t seed = 1, double pace = 1.0);

}  // namespace tgf::server
